// Derives what the five-bar looks like from the lab state: joints, whether the loop closes, and how to draw it "broken" when it cannot.
import {
  chainAngle,
  fiveBarA1,
  fiveBarA2,
  fiveBarAssemblyMode,
  fiveBarB1,
  fiveBarB2,
  fiveBarForwardBranch,
  fiveBarWorkingModes,
  polar,
  sub,
  type FiveBarGeometry,
  type Sign,
  type Vec2,
} from '../../../core';
import type { KinematicsMode } from '../../../model/labTypes';

export type FiveBarInputs = {
  mode: KinematicsMode;
  geometry: FiveBarGeometry;
  /** Forward input, or in inverse mode the last angles each chain could reach. */
  theta: readonly [number, number];
  /** Inverse input, or in forward mode the last position the loop closed at. */
  target: Vec2;
  assemblyMode: Sign;
  workingModes: readonly [Sign, Sign];
};

export type FiveBarPosture = {
  A1: Vec2;
  A2: Vec2;
  B1: Vec2;
  B2: Vec2;
  /** The gripper, when the loop closes. */
  P: Vec2 | null;
  /** Free ends of the distal bars B1→ and B2→: both equal P when the loop closes, apart when "broken". */
  ends: readonly [Vec2, Vec2];
  theta: readonly [number, number];
  /** Which chains reach (inverse mode); both true in forward mode when the loop closes. */
  chainReaches: readonly [boolean, boolean];
  closed: boolean;
  /** Branch labels of the drawn posture (null where the loop is open). */
  assemblyMode: Sign | null;
  workingModes: readonly [Sign, Sign] | null;
  /** Why the loop is open, for the notice. */
  reason: 'none' | 'fk-unreachable' | 'ik-outside-workspace';
};

/** A bar of length `length` from `from` pointing at `towards` (or along +x if they coincide). */
function barTowards(from: Vec2, length: number, towards: Vec2): Vec2 {
  const d = sub(towards, from);
  const angle = d.x === 0 && d.y === 0 ? 0 : Math.atan2(d.y, d.x);
  return polar(from, length, angle);
}

export function fiveBarPosture(s: FiveBarInputs): FiveBarPosture {
  const g = s.geometry;
  const A1 = fiveBarA1();
  const A2 = fiveBarA2(g);
  if (s.mode === 'fk') {
    const B1 = fiveBarB1(g, s.theta[0]);
    const B2 = fiveBarB2(g, s.theta[1]);
    const P = fiveBarForwardBranch(g, s.theta[0], s.theta[1], s.assemblyMode);
    if (P) {
      return {
        A1, A2, B1, B2, P, ends: [P, P], theta: s.theta, chainReaches: [true, true], closed: true,
        assemblyMode: s.assemblyMode,
        workingModes: fiveBarWorkingModes(g, s.theta[0], s.theta[1], P),
        reason: 'none',
      };
    }
    // The distal bars point at each other and visibly fail to meet.
    return {
      A1, A2, B1, B2, P: null, ends: [barTowards(B1, g.L2, B2), barTowards(B2, g.L3, B1)], theta: s.theta,
      chainReaches: [false, false], closed: false, assemblyMode: null, workingModes: null, reason: 'fk-unreachable',
    };
  }
  const p = s.target;
  const t1 = chainAngle(A1, g.L1, p, g.L2, s.workingModes[0]);
  const t2 = chainAngle(A2, g.L4, p, g.L3, s.workingModes[1]);
  const theta: [number, number] = [t1 ?? s.theta[0], t2 ?? s.theta[1]];
  const B1 = fiveBarB1(g, theta[0]);
  const B2 = fiveBarB2(g, theta[1]);
  const closed = t1 !== null && t2 !== null;
  return {
    A1, A2, B1, B2,
    P: closed ? p : null,
    // A chain that cannot reach keeps its last angles and its distal bar points at P without touching it.
    ends: [t1 !== null ? p : barTowards(B1, g.L2, p), t2 !== null ? p : barTowards(B2, g.L3, p)],
    theta,
    chainReaches: [t1 !== null, t2 !== null],
    closed,
    assemblyMode: closed ? fiveBarAssemblyMode(g, theta[0], theta[1], p) : null,
    workingModes: closed ? [s.workingModes[0], s.workingModes[1]] : null,
    reason: closed ? 'none' : 'ik-outside-workspace',
  };
}
