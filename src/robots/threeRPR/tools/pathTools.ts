// The 3-RPR's capabilities for the path tool (issue 22): its leg lengths as joint columns (lengths, not angles), orientation and link example, its posture, its tracked paths from the core, and how a sample is shown (set as a drag would set it).
import { tablePathFunction, threeRPRForwardPath, threeRPRForwardSolver, threeRPRInversePath, threeRPRInverseSolver, trackedPath } from '../../../core';
import type { PathRobotSpec } from '../../../model/pathRobot';
import { pathRobotBase } from '../../../view/paths/pathRobotBase';
import type { PathRobot } from '../../../view/paths/types';
import type { ThreeRPRModel } from '../model/ThreeRPRModel';

export const THREE_RPR_PATH_SPEC: PathRobotSpec = {
  joints: [1, 2, 3].map((i) => ({ key: `rho${String(i)}`, label: `ρ${String(i)}`, column: `rho${String(i)}`, unit: 'length' as const })),
  orientation: true,
  // One inverse solution per pose: no branch to label.
  labels: [],
  example: 'seg_0.9_0.6_1.1_0.8~phi_70_80, circ_0.9_0.6_1_0.7_-1~phi_70_70 or joint_1.5_1_0.76_1.6_0.9_0.8',
  // A new forward path lengthens and shortens the legs by this much (model units: a tenth of the default stroke).
  jointDelta: 0.15,
};

/** The adapter over the lab's model (the part's export every robot names alike: src/view/robotTools.ts). */
export function pathRobot(model: ThreeRPRModel): PathRobot {
  return {
    ...pathRobotBase('3rpr', THREE_RPR_PATH_SPEC, model),
    gripper: () => (model.state.mode === 'ik' ? model.state.target : (model.posture.pose ?? model.posture.B1)),
    phi: () => (model.state.mode === 'ik' ? model.state.target.phi : (model.chosenRoot?.phi.re ?? model.posture.phi)),
    theta: () => [...model.posture.rho],
    size: () => {
      const g = model.state.geometry;
      return (g.d1 + g.d2 + g.d3) / 6;
    },
    key: () => [model.state.geometry, model.state.mode],
    track: (def, count, phi0) => {
      const g = model.state.geometry;
      return def.mode === 'ik' ? threeRPRInversePath(g, def.path, count) : threeRPRForwardPath(g, def.path, phi0, count);
    },
    trackTable: (table, kind, phi0) => {
      const g = model.state.geometry;
      if (kind === 'pose') {
        const rows = (table.poses ?? []).map((p) => [p.x, p.y, p.phi]);
        return trackedPath(threeRPRInverseSolver(g, tablePathFunction(table.s, rows)), table.s);
      }
      return trackedPath(threeRPRForwardSolver(g, tablePathFunction(table.s, table.angles ?? []), phi0), table.s);
    },
    show: (p) => {
      if (model.state.mode === 'ik') model.setTarget({ x: p.pose.x, y: p.pose.y, phi: p.pose.phi ?? 0 });
      else model.showPathSample([p.theta[0] as number, p.theta[1] as number, p.theta[2] as number], { re: p.pose.phi ?? 0, im: p.phiIm });
    },
  };
}
