// Derives what the 3-RPR looks like from the lab state and the chosen forward root: joints, legs within their stroke, and the "broken" drawing.
import { polar, sub, threeRPRInStroke, threeRPRInverse, threeRPRPlatform, type Complex, type Pose, type ThreeRPRGeometry, type Vec2 } from '../../../core';
import type { KinematicsMode } from '../../../model/labTypes';
import type { TrackedRoot, Triple } from '../../../model/legsTriangleModel';

export type ThreeRPRInputs = {
  mode: KinematicsMode;
  geometry: ThreeRPRGeometry;
  /** Forward input (each within [rmin, rmax]), or in inverse mode the last lengths of the legs within their stroke. */
  rho: Triple<number>;
  /** Inverse input, or in forward mode the last pose the legs closed at. */
  target: Pose;
  /** φ of the chosen forward root (complex while it is complex): the next ρ picks the root nearest to it. */
  rootPhi: Complex;
};

export type ThreeRPRPosture = {
  A1: Vec2;
  A2: Vec2;
  A3: Vec2;
  /** Platform vertices as drawn: the real parts of a complex root, or the target outside the workspace. */
  B1: Vec2;
  B2: Vec2;
  B3: Vec2;
  /** The drawn platform's orientation (Re φ for a complex root). */
  phi: number;
  /** The pose, when the three legs close within their stroke. */
  pose: Pose | null;
  /** The leg lengths as drawn: the inputs (forward), or each leg's length within its stroke (inverse). */
  rho: Triple<number>;
  /** Free ends of the legs: the vertices when a leg reaches, else the end of a leg of length `rho` pointing at its vertex. */
  ends: Triple<Vec2>;
  /** Which legs reach their vertex within the stroke. */
  legReaches: Triple<boolean>;
  closed: boolean;
  /** Why the legs are open, for the notice. */
  reason: 'none' | 'fk-complex' | 'fk-degenerate' | 'fk-outside-stroke' | 'ik-outside-stroke';
};

/** A leg of length `length` from `from` pointing at `towards` (or along +x if they coincide). */
function legTowards(from: Vec2, length: number, towards: Vec2): Vec2 {
  const d = sub(towards, from);
  return polar(from, length, d.x === 0 && d.y === 0 ? 0 : Math.atan2(d.y, d.x));
}

function assemble(g: ThreeRPRGeometry, rho: Triple<number>, drawn: Pose, reaches: Triple<boolean>, reason: ThreeRPRPosture['reason']): ThreeRPRPosture {
  const A1 = { x: 0, y: 0 };
  const A2 = { x: g.A2x, y: 0 };
  const A3 = { x: g.A3x, y: g.A3y };
  const { B1, B2, B3 } = threeRPRPlatform(g, drawn);
  const closed = reason === 'none';
  return {
    A1, A2, A3, B1, B2, B3,
    phi: drawn.phi,
    pose: closed ? drawn : null,
    rho,
    ends: [reaches[0] ? B1 : legTowards(A1, rho[0], B1), reaches[1] ? B2 : legTowards(A2, rho[1], B2), reaches[2] ? B3 : legTowards(A3, rho[2], B3)],
    legReaches: reaches,
    closed,
    reason,
  };
}

const NONE: Triple<boolean> = [false, false, false];
const ALL: Triple<boolean> = [true, true, true];

/** Forward mode: the chosen root (null when the problem is degenerate); the last pose is drawn when there is no root at all. */
export function threeRPRForwardPosture(s: ThreeRPRInputs, root: TrackedRoot | null): ThreeRPRPosture {
  const g = s.geometry;
  if (!root) return assemble(g, s.rho, s.target, NONE, 'fk-degenerate');
  if (!root.real) return assemble(g, s.rho, root.pose, NONE, 'fk-complex');
  // A link or a typed stroke may leave a leg's length past its stroke: that leg is drawn broken.
  const within = (r: number): boolean => threeRPRInStroke(g, [r, g.rmin, g.rmin]);
  const reaches: Triple<boolean> = [within(s.rho[0]), within(s.rho[1]), within(s.rho[2])];
  return reaches.every(Boolean) ? assemble(g, s.rho, root.pose, ALL, 'none') : assemble(g, s.rho, root.pose, reaches, 'fk-outside-stroke');
}

/** Inverse mode: the one inverse solution; a leg it would take past its stroke is drawn at the stroke's end, short of or past its vertex. */
export function threeRPRInversePosture(s: ThreeRPRInputs): ThreeRPRPosture {
  const g = s.geometry;
  const need = threeRPRInverse(g, s.target);
  const reaches: Triple<boolean> = [threeRPRInStroke(g, [need[0], g.rmin, g.rmin]), threeRPRInStroke(g, [g.rmin, need[1], g.rmin]), threeRPRInStroke(g, [g.rmin, g.rmin, need[2]])];
  const clamp = (r: number): number => Math.min(g.rmax, Math.max(g.rmin, r));
  const rho: Triple<number> = [clamp(need[0]), clamp(need[1]), clamp(need[2])];
  const closed = reaches[0] && reaches[1] && reaches[2];
  return assemble(g, closed ? need : rho, s.target, reaches, closed ? 'none' : 'ik-outside-stroke');
}
