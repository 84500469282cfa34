// Derives what the 3RRR looks like from the lab state and the chosen forward root: joints, loop closure, and the "broken" drawing.
import {
  chainAngle,
  polar,
  sub,
  threeRRRBase,
  threeRRRElbows,
  threeRRRPlatform,
  threeRRRWorkingModes,
  type Complex,
  type Pose,
  type Sign,
  type ThreeRRRGeometry,
  type Vec2,
} from '../../../core';
import type { KinematicsMode } from '../../../model/labTypes';

export type { Triple, TrackedRoot } from '../../../model/legsTriangleModel';
import type { Triple, TrackedRoot } from '../../../model/legsTriangleModel';

export type ThreeRRRInputs = {
  mode: KinematicsMode;
  geometry: ThreeRRRGeometry;
  /** Forward input, or in inverse mode the last angles each chain could reach. */
  theta: Triple<number>;
  /** Inverse input, or in forward mode the last pose the loops closed at. */
  target: Pose;
  /** φ of the chosen forward root (complex while it is complex): the next θ picks the root nearest to it. */
  rootPhi: Complex;
  workingModes: Triple<Sign>;
};


export type ThreeRRRPosture = {
  P: Vec2;
  Q: Vec2;
  R: Vec2;
  D: Vec2;
  E: Vec2;
  F: Vec2;
  /** Platform vertices and centre as drawn: the real parts of a complex root, or the target outside the workspace. */
  A: Vec2;
  B: Vec2;
  C: Vec2;
  G: Vec2;
  /** The drawn platform's orientation (Re φ for a complex root). */
  phi: number;
  /** The pose, when all three loops close. */
  pose: Pose | null;
  /** Free ends of the distal bars D→, E→, F→: the vertices when closed, short of or past them when "broken". */
  ends: Triple<Vec2>;
  theta: Triple<number>;
  /** Which chains reach their vertex (inverse mode); all true in forward mode when the chosen root is real. */
  chainReaches: Triple<boolean>;
  closed: boolean;
  workingModes: Triple<Sign> | null;
  /** Why the loops are open, for the notice. */
  reason: 'none' | 'fk-complex' | 'fk-degenerate' | 'ik-outside-workspace';
};

/** A bar of length `length` from `from` pointing at `towards` (or along +x if they coincide). */
function barTowards(from: Vec2, length: number, towards: Vec2): Vec2 {
  const d = sub(towards, from);
  return polar(from, length, d.x === 0 && d.y === 0 ? 0 : Math.atan2(d.y, d.x));
}

function assemble(
  g: ThreeRRRGeometry,
  theta: Triple<number>,
  drawn: Pose,
  reaches: Triple<boolean>,
  reason: ThreeRRRPosture['reason'],
  workingModes: Triple<Sign> | null,
): ThreeRRRPosture {
  const { P, Q, R } = threeRRRBase(g);
  const { D, E, F } = threeRRRElbows(g, theta);
  const { A, B, C } = threeRRRPlatform(g, drawn);
  const closed = reason === 'none';
  return {
    P, Q, R, D, E, F, A, B, C,
    G: { x: drawn.x, y: drawn.y },
    phi: drawn.phi,
    pose: closed ? drawn : null,
    // A chain that does not close has a distal bar of its true length pointing at its vertex without touching it.
    ends: [reaches[0] ? A : barTowards(D, g.b1, A), reaches[1] ? B : barTowards(E, g.b2, B), reaches[2] ? C : barTowards(F, g.b3, C)],
    theta,
    chainReaches: reaches,
    closed,
    workingModes,
    reason,
  };
}

const NONE: Triple<boolean> = [false, false, false];
const ALL: Triple<boolean> = [true, true, true];

/** Forward mode: the chosen root (null when the problem is degenerate); `lastPose` is drawn when there is no root at all. */
export function threeRRRForwardPosture(s: ThreeRRRInputs, root: TrackedRoot | null): ThreeRRRPosture {
  const g = s.geometry;
  if (!root) return assemble(g, s.theta, s.target, NONE, 'fk-degenerate', null);
  if (!root.real) return assemble(g, s.theta, root.pose, NONE, 'fk-complex', null);
  return assemble(g, s.theta, root.pose, ALL, 'none', threeRRRWorkingModes(g, s.theta, root.pose));
}

/** Inverse mode: each chain solved for its working mode; a chain that cannot reach keeps its last angle. */
export function threeRRRInversePosture(s: ThreeRRRInputs): ThreeRRRPosture {
  const g = s.geometry;
  const { P, Q, R } = threeRRRBase(g);
  const { A, B, C } = threeRRRPlatform(g, s.target);
  const wm = s.workingModes;
  const t1 = chainAngle(P, g.a1, A, g.b1, wm[0]);
  const t2 = chainAngle(Q, g.a2, B, g.b2, wm[1]);
  const t3 = chainAngle(R, g.a3, C, g.b3, wm[2]);
  const theta: Triple<number> = [t1 ?? s.theta[0], t2 ?? s.theta[1], t3 ?? s.theta[2]];
  const reaches: Triple<boolean> = [t1 !== null, t2 !== null, t3 !== null];
  const closed = reaches[0] && reaches[1] && reaches[2];
  return assemble(g, theta, s.target, reaches, closed ? 'none' : 'ik-outside-workspace', closed ? [wm[0], wm[1], wm[2]] : null);
}
