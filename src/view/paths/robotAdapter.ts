// What the path tool needs of each robot (issue 13): its current posture and branches, its tracked paths from the core, and how a sample is shown (set as a drag would set it).
import {
  fiveBarForwardPath,
  fiveBarForwardSolver,
  fiveBarInversePath,
  fiveBarInverseSolver,
  tablePathFunction,
  threeRRRForwardPath,
  threeRRRForwardSolver,
  threeRRRInversePath,
  threeRRRInverseSolver,
  trackedPath,
  type PathSample,
  type TrackedPath,
  type Vec2,
} from '../../core';
import type { PathCsvTable, PathRobot } from '../../model/pathCsv';
import type { PathDefinition } from '../../model/pathQuery';
import type { PathDeps } from './types';

export type RobotAdapter = {
  robot: PathRobot;
  mode: () => 'ik' | 'fk';
  /** P or G: the inverse input (the target), or where the gripper is in forward mode. */
  gripper: () => Vec2;
  /** The 3RRR platform angle now (the target's in inverse mode, the chosen root's real part in forward mode); 0 for the five-bar. */
  phi: () => number;
  theta: () => number[];
  /** A length that makes a new path visible but not huge: half the mean bar length. */
  size: () => number;
  /** What a tracked path depends on besides the path: the design and the branches (compared by identity and text). */
  key: () => unknown[];
  track: (def: PathDefinition, count: number, phi0: number) => TrackedPath;
  /** A file's table: poses with the current working modes, joint angles with the forward solution tracked from the current one. */
  trackTable: (table: PathCsvTable, kind: 'pose' | 'angles', phi0: number) => TrackedPath;
  show: (sample: PathSample) => void;
  setMode: (mode: 'ik' | 'fk') => void;
};

export function robotAdapter(m: PathDeps['model']): RobotAdapter {
  if (m.robot === 'five-bar') {
    const model = m.model;
    return {
      robot: 'five-bar',
      mode: () => model.state.mode,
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
      setMode: (mode) => {
        model.setMode(mode);
      },
    };
  }
  const model = m.model;
  return {
    robot: '3rrr',
    mode: () => model.state.mode,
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
    setMode: (mode) => {
      model.setMode(mode);
    },
  };
}
