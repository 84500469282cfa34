// The 3RRR forward closure f(φ; θ) = X² + Y² − b1²·Δ² and its derivatives in φ, θ1 and θ2: the shared legs-to-a-triangle closure (legsTriangleClosure.ts) over the family of elbows D, E as θ1, θ2 move at fixed θ3.
//
// With θ fixed the forward problem is the 3-RPR one (threeRRRForward.ts): relative to D, with u = E − D, v = F − D, legs
// b1, b2, b3 and the equilateral triangle (s = t = h, β = 60°). θ1 moves D (so u and v, by −∂D/∂θ1), θ2 moves E (u
// only); the bars' lengths do not move. f is a trigonometric polynomial of degree 3 in φ (the sextic over (1 + t²)³, so
// it does not depend on the offset the sextic is built at).
import { closureProblem, legsTriangleClosureDegeneracy, legsTriangleClosureJet, legsTriangleClosureScale } from '../legsTriangleClosure';
import type { ThreeRRRGeometry } from './threeRRR';

export { CLOSURE_JET_LENGTH } from '../legsTriangleClosure';

const SIN_60 = Math.sqrt(3) / 2;
// Module-local handles (one namespace lookup at load instead of one per call where imports are property reads).
const problem = closureProblem;
const jetOf = legsTriangleClosureJet;
const scaleOf = legsTriangleClosureScale;
const degeneracyOf = legsTriangleClosureDegeneracy;

/** Writes the closure family at (θ1, θ2, θ3): u, v and their θ-derivatives, the bars' squared lengths (fixed). */
function setFamily(g: ThreeRRRGeometry, theta1: number, theta2: number, theta3: number): void {
  const c1 = Math.cos(theta1), s1 = Math.sin(theta1);
  const c2 = Math.cos(theta2), s2 = Math.sin(theta2);
  const dx = g.a1 * c1, dy = g.a1 * s1;
  problem.s = g.h;
  problem.t = g.h;
  problem.cb = 0.5;
  problem.sb = SIN_60;
  problem.ux = g.Qx + g.a2 * c2 - dx;
  problem.uy = g.a2 * s2 - dy;
  problem.vx = g.Rx + g.a3 * Math.cos(theta3) - dx;
  problem.vy = g.Ry + g.a3 * Math.sin(theta3) - dy;
  // ∂/∂θ1 of u and v is −∂D/∂θ1 = a1·(sin θ1, −cos θ1); only u depends on θ2.
  problem.u1x = g.a1 * s1;
  problem.u1y = -g.a1 * c1;
  problem.v1x = g.a1 * s1;
  problem.v1y = -g.a1 * c1;
  problem.u2x = -g.a2 * s2;
  problem.u2y = g.a2 * c2;
  problem.v2x = 0;
  problem.v2y = 0;
  problem.L1 = g.b1 * g.b1;
  problem.L2 = g.b2 * g.b2;
  problem.L3 = g.b3 * g.b3;
  problem.L11 = 0;
  problem.L12 = 0;
  problem.L21 = 0;
  problem.L22 = 0;
  problem.L31 = 0;
  problem.L32 = 0;
}

/**
 * The closure jet at (θ1, θ2, θ3, φ) into `out` (length ≥ CLOSURE_JET_LENGTH): out[4d + p] is ∂ᵖ/∂φᵖ of f, ∂f/∂θ1,
 * ∂f/∂θ2 for d = 0, 1, 2. Allocation-free; inputs are not validated (callers do).
 */
export function threeRRRClosureJet(g: ThreeRRRGeometry, theta1: number, theta2: number, theta3: number, phi: number, out: Float64Array): void {
  setFamily(g, theta1, theta2, theta3);
  jetOf(phi, out);
}

/**
 * A lower bound on max over φ of |f(φ; θ)|, the scale the singular-curve tolerances are relative to: the largest |f|
 * over eight equally spaced φ (f has degree 3 in φ, so the true maximum is at most 1/cos(3π/8) ≈ 2.6 times this).
 * Judging |f| against a lower bound makes every accept test conservative.
 */
export function threeRRRClosureScale(g: ThreeRRRGeometry, theta1: number, theta2: number, theta3: number): number {
  setFamily(g, theta1, theta2, theta3);
  return scaleOf();
}

/**
 * How far the loop-difference system at (θ, φ) is from rank one: √(Δ² + (X/L)² + (Y/L)²)/L² with L the longest length,
 * dimensionless. Where it vanishes, f has a double root at φ without two solutions meeting: the two linear equations
 * for A − D are dependent (e.g. |E − D| = h at φ along E − D with b1 = b2, a parallelogram DABE), so loop 1 cuts their
 * common line in two distinct assemblies with the same φ. Their φ cross; nothing is singular, the real count does not
 * change. Those double roots form curves of their own in the slice; they are not singular curves.
 */
export function threeRRRClosureDegeneracy(g: ThreeRRRGeometry, theta1: number, theta2: number, theta3: number, phi: number): number {
  setFamily(g, theta1, theta2, theta3);
  return degeneracyOf(phi, Math.max(g.h, g.a1, g.b1, g.a2, g.b2, g.a3, g.b3));
}
