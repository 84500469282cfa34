// 3-RPR geometry (base A1 A2 A3, platform triangle B1 B2 B3, the shared stroke), its input checks and its one inverse solution (DESIGN.md §1–2, issue 22).
//
// Pose (x, y, φ): B1 = (x, y), φ the direction of B1→B2, B2 = B1 + d1·e(φ), B3 = B1 + d3·e(φ + β) with β the interior
// angle at B1 (B3 left of the ray B1→B2). Leg i is prismatic: ρi = |Bi − Ai|, within [rmin, rmax] in the lab; the
// kinematics ignores the stroke (forward and inverse), the workspace and the slice are drawn within it.
import type { Pose } from '../legsTriangleForward';
import { assertFinite, assertPositiveLength } from '../validate';
import type { Vec2 } from '../vec';

export type ThreeRPRGeometry = { A2x: number; A3x: number; A3y: number; d1: number; d2: number; d3: number; rmin: number; rmax: number };
/** Leg lengths ρ1, ρ2, ρ3. */
export type ThreeRPRLengths = [number, number, number];

// Module-local handles on the checks: one lookup at load instead of one per field where imports are compiled to
// namespace property reads (test runners, dev servers).
const finite = assertFinite;
const positiveLength = assertPositiveLength;

/**
 * RangeError naming the field: a non-finite value; d1, d2, d3 not > 0, or one of them not shorter than the other two
 * together (no triangle); rmin < 0 or rmax ≤ rmin. A2x, A3x, A3y may be any finite values.
 */
export function assertThreeRPRGeometry(g: ThreeRPRGeometry): void {
  finite(g.A2x, 'A2x');
  finite(g.A3x, 'A3x');
  finite(g.A3y, 'A3y');
  positiveLength(g.d1, 'd1');
  positiveLength(g.d2, 'd2');
  positiveLength(g.d3, 'd3');
  if (!(g.d1 < g.d2 + g.d3)) throw new RangeError(`d1 must be shorter than d2 + d3, so the platform is a triangle (got ${g.d1} and ${g.d2} + ${g.d3})`);
  if (!(g.d2 < g.d1 + g.d3)) throw new RangeError(`d2 must be shorter than d1 + d3, so the platform is a triangle (got ${g.d2} and ${g.d1} + ${g.d3})`);
  if (!(g.d3 < g.d1 + g.d2)) throw new RangeError(`d3 must be shorter than d1 + d2, so the platform is a triangle (got ${g.d3} and ${g.d1} + ${g.d2})`);
  finite(g.rmin, 'rmin');
  finite(g.rmax, 'rmax');
  if (!(g.rmin >= 0)) throw new RangeError(`rmin must be ≥ 0 (got ${g.rmin})`);
  if (!(g.rmax > g.rmin)) throw new RangeError(`rmax must be > rmin (got ${g.rmax} and rmin ${g.rmin})`);
}

/** Leg lengths must be finite and ≥ 0 (ρ = 0 puts Bi on Ai, the leg's only kinematic singularity); the stroke is not checked. */
export function assertLengths(rho: readonly [number, number, number]): void {
  for (let i = 0; i < 3; i++) {
    const r = rho[i] as number;
    const field = `rho${i + 1}`;
    finite(r, field);
    if (!(r >= 0)) throw new RangeError(`${field} must be a length ≥ 0 (got ${r})`);
  }
}

export function assertThreeRPRPose(pose: Pose): void {
  finite(pose.x, 'x');
  finite(pose.y, 'y');
  finite(pose.phi, 'phi');
}

/**
 * Twice the area of the triangle with sides a, b, c, by Kahan's stable Heron formula (full relative accuracy for
 * needle-thin triangles, where 1 − cos² would lose it).
 */
function doubleArea(a: number, b: number, c: number): number {
  // Sort descending: x ≥ y ≥ z.
  const x = Math.max(a, b, c), z = Math.min(a, b, c), y = a + b + c - x - z;
  const p = (x + (y + z)) * (z - (x - y)) * (z + (x - y)) * (x + (y - z));
  return 0.5 * Math.sqrt(Math.max(0, p));
}

/** The platform's shape: cos and sin of its interior angles at B1, B2, B3, and its circumradius. */
export type ThreeRPRShape = {
  /** (cos β1, sin β1) with β1 = β, the angle at B1 (between B1→B2 and B1→B3). */
  at1: Vec2;
  at2: Vec2;
  at3: Vec2;
  /** Circumradius d1·d2·d3/(4·area): the characteristic length of κ. */
  circumradius: number;
};

/** Interior angles (as cos, sin) and circumradius of the platform (not validated). */
export function threeRPRShape(g: ThreeRPRGeometry): ThreeRPRShape {
  const { d1, d2, d3 } = g;
  const twice = doubleArea(d1, d2, d3);
  // cos from the law of cosines, sin = 2·area/(product of the adjacent sides): both accurate.
  const angle = (adjacent1: number, adjacent2: number, opposite: number): Vec2 => {
    const c = (adjacent1 * adjacent1 + adjacent2 * adjacent2 - opposite * opposite) / (2 * adjacent1 * adjacent2);
    return { x: Math.min(1, Math.max(-1, c)), y: twice / (adjacent1 * adjacent2) };
  };
  return { at1: angle(d1, d3, d2), at2: angle(d1, d2, d3), at3: angle(d2, d3, d1), circumradius: (d1 * d2 * d3) / (2 * twice) };
}

/** Circumradius of the platform triangle, the default length of threeRPRConditionNumber. */
export function threeRPRCircumradius(g: ThreeRPRGeometry): number {
  assertThreeRPRGeometry(g);
  return threeRPRShape(g).circumradius;
}

/** The largest distance between base points or platform vertices: what "relative to the design size" means for this robot. */
export function threeRPRDesignSize(g: ThreeRPRGeometry): number {
  return Math.max(g.d1, g.d2, g.d3, Math.abs(g.A2x), Math.hypot(g.A3x, g.A3y), Math.hypot(g.A3x - g.A2x, g.A3y));
}

/** Base joints A1 = (0, 0), A2 = (A2x, 0), A3 = (A3x, A3y). */
export function threeRPRBase(g: ThreeRPRGeometry): { A1: Vec2; A2: Vec2; A3: Vec2 } {
  assertThreeRPRGeometry(g);
  return { A1: { x: 0, y: 0 }, A2: { x: g.A2x, y: 0 }, A3: { x: g.A3x, y: g.A3y } };
}

/** Platform vertices for B1 = (x, y) at orientation φ, with the shape's angle at B1 (not validated). */
function vertices(g: ThreeRPRGeometry, shape: ThreeRPRShape, x: number, y: number, phi: number): { B1: Vec2; B2: Vec2; B3: Vec2 } {
  const c = Math.cos(phi), s = Math.sin(phi);
  const cb = shape.at1.x, sb = shape.at1.y;
  // e(φ + β) = (c·cos β − s·sin β, s·cos β + c·sin β).
  return {
    B1: { x, y },
    B2: { x: x + g.d1 * c, y: y + g.d1 * s },
    B3: { x: x + g.d3 * (c * cb - s * sb), y: y + g.d3 * (s * cb + c * sb) },
  };
}

/** B1 = (x, y), B2 = B1 + d1·e(φ), B3 = B1 + d3·e(φ + β). */
export function threeRPRPlatform(g: ThreeRPRGeometry, pose: Pose): { B1: Vec2; B2: Vec2; B3: Vec2 } {
  assertThreeRPRGeometry(g);
  assertThreeRPRPose(pose);
  return vertices(g, threeRPRShape(g), pose.x, pose.y, pose.phi);
}

/**
 * The leg lengths ρi = |Bi − Ai| of a pose: the one inverse solution (a prismatic leg has no working mode). The stroke
 * is not applied: a pose outside the workspace gets lengths outside [rmin, rmax] (threeRPRInStroke says so).
 */
export function threeRPRInverse(g: ThreeRPRGeometry, pose: Pose): ThreeRPRLengths {
  assertThreeRPRGeometry(g);
  assertThreeRPRPose(pose);
  const { B1, B2, B3 } = vertices(g, threeRPRShape(g), pose.x, pose.y, pose.phi);
  return [Math.hypot(B1.x, B1.y), Math.hypot(B2.x - g.A2x, B2.y), Math.hypot(B3.x - g.A3x, B3.y - g.A3y)];
}

/** True when every leg length lies within the stroke [rmin, rmax] (to 1e-12 of rmax, so a leg at its end counts). */
export function threeRPRInStroke(g: ThreeRPRGeometry, rho: readonly [number, number, number]): boolean {
  const tol = 1e-12 * Math.max(1, g.rmax);
  return rho.every((r) => r >= g.rmin - tol && r <= g.rmax + tol);
}

/** Largest loop error | |Bi − Ai| − ρi | of a posture: 0 when it is assembled. */
export function threeRPRLoopResidual(g: ThreeRPRGeometry, rho: readonly [number, number, number], pose: Pose): number {
  assertThreeRPRGeometry(g);
  assertLengths(rho);
  assertThreeRPRPose(pose);
  const r = threeRPRInverse(g, pose);
  return Math.max(Math.abs(r[0] - rho[0]), Math.abs(r[1] - rho[1]), Math.abs(r[2] - rho[2]));
}

/** Internal helpers shared by the 3-RPR solvers (not re-validated). */
export const threeRPRInternal = { vertices };
