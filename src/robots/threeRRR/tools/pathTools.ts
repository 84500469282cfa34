// The 3RRR's capabilities for the path tool (issue 13; issue 21: supplied from the robot's folder, a lazy part loaded with the tool): its joint columns, orientation and link example, its posture and branches, its tracked paths from the core, and how a sample is shown (set as a drag would set it).
import {
  tablePathFunction,
  threeRRRForwardPath,
  threeRRRForwardSolver,
  threeRRRInversePath,
  threeRRRInverseSolver,
  trackedPath,
} from '../../../core';
import { crankPathSpec, type PathRobotSpec } from '../../../model/pathRobot';
import { pathRobotBase } from '../../../view/paths/pathRobotBase';
import type { PathRobot } from '../../../view/paths/types';
import type { ThreeRRRModel } from '../model/ThreeRRRModel';

export const THREE_RRR_PATH_SPEC: PathRobotSpec = crankPathSpec(3, true, ['working_modes'], 'seg_1_0.6_1.2_0.8~phi_10_30, circ_1_0.6_1.2_0.6_-1~phi_10_10 or joint_30_120_200_40_100_210');

/** The adapter over the lab's model (the part's export every robot names alike: src/view/robotTools.ts). */
export function pathRobot(model: ThreeRRRModel): PathRobot {
  return {
    ...pathRobotBase('3rrr', THREE_RRR_PATH_SPEC, model),
    gripper: () => (model.state.mode === 'ik' ? model.state.target : (model.posture.pose ?? model.state.target)),
    phi: () => (model.state.mode === 'ik' ? model.state.target.phi : (model.chosenRoot?.phi.re ?? model.posture.phi)),
    theta: () => [...model.posture.theta],
    size: () => {
      const g = model.state.geometry;
      return (g.a1 + g.b1 + g.a2 + g.b2 + g.a3 + g.b3) / 12;
    },
    key: () => [model.state.geometry, model.state.mode, model.state.workingModes.join()],
    track: (def, count, phi0) => {
      const s = model.state;
      return def.mode === 'ik' ? threeRRRInversePath(s.geometry, def.path, s.workingModes, count) : threeRRRForwardPath(s.geometry, def.path, phi0, count);
    },
    trackTable: (table, kind, phi0) => {
      const s = model.state;
      if (kind === 'pose') {
        const rows = (table.poses ?? []).map((p) => [p.x, p.y, p.phi]);
        return trackedPath(threeRRRInverseSolver(s.geometry, tablePathFunction(table.s, rows), s.workingModes), table.s);
      }
      return trackedPath(threeRRRForwardSolver(s.geometry, tablePathFunction(table.s, table.angles ?? []), phi0), table.s);
    },
    show: (p) => {
      if (model.state.mode === 'ik') model.setTarget({ x: p.pose.x, y: p.pose.y, phi: p.pose.phi ?? 0 });
      else model.showPathSample([p.theta[0] as number, p.theta[1] as number, p.theta[2] as number], { re: p.pose.phi ?? 0, im: p.phiIm });
    },
  };
}
