// The five-bar's capabilities for the path tool (issue 13; issue 21: supplied from the robot's folder, a lazy part loaded with the tool): its joint columns and link example, its posture and branches, its tracked paths from the core, and how a sample is shown (set as a drag would set it).
import {
  fiveBarForwardPath,
  fiveBarForwardSolver,
  fiveBarInversePath,
  fiveBarInverseSolver,
  tablePathFunction,
  trackedPath,
} from '../../../core';
import { crankPathSpec, type PathRobotSpec } from '../../../model/pathRobot';
import { pathRobotBase } from '../../../view/paths/pathRobotBase';
import type { PathRobot } from '../../../view/paths/types';
import type { FiveBarModel } from '../model/FiveBarModel';

export const FIVE_BAR_PATH_SPEC: PathRobotSpec = crankPathSpec(2, false, ['assembly_mode', 'working_modes'], 'seg_0_1_1_1.5, circ_0.5_1_1_1_1, poly_0_1_0.5_1.2_1_1 or joint_30_120_60_90');

/** The adapter over the lab's model (the part's export every robot names alike: src/view/robotTools.ts). */
export function pathRobot(model: FiveBarModel): PathRobot {
  return {
    ...pathRobotBase('five-bar', FIVE_BAR_PATH_SPEC, model),
    gripper: () => (model.state.mode === 'ik' ? model.state.target : (model.posture.P ?? model.state.target)),
    phi: () => 0,
    theta: () => [...model.posture.theta],
    size: () => {
      const g = model.state.geometry;
      return (g.L1 + g.L2 + g.L3 + g.L4) / 8;
    },
    key: () => [model.state.geometry, model.state.mode, model.state.workingModes.join(), model.state.assemblyMode],
    track: (def, count) => {
      const s = model.state;
      return def.mode === 'ik' ? fiveBarInversePath(s.geometry, def.path, s.workingModes, count) : fiveBarForwardPath(s.geometry, def.path, s.assemblyMode, count);
    },
    trackTable: (table, kind) => {
      const s = model.state;
      if (kind === 'pose') {
        const rows = (table.poses ?? []).map((p) => [p.x, p.y]);
        return trackedPath(fiveBarInverseSolver(s.geometry, tablePathFunction(table.s, rows), s.workingModes), table.s);
      }
      return trackedPath(fiveBarForwardSolver(s.geometry, tablePathFunction(table.s, table.angles ?? []), s.assemblyMode), table.s);
    },
    show: (p) => {
      if (model.state.mode === 'ik') model.setTarget(p.pose);
      else model.setTheta(p.theta[0] as number, p.theta[1] as number);
    },
  };
}
