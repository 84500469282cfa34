// The 3RRR forward closure f(φ; θ) = X² + Y² − b1²·Δ² and its derivatives, analytically: what the joint-space singular curves and cusps are traced on.
//
// With θ fixed the forward problem is the 3-RPR one (threeRRRForward.ts): relative to D, with u = E − D, v = F − D,
// the loop differences give (h·e(φ) − u)·a = k2 and (h·e(φ + π/3) − v)·a = k3, Cramer gives a = (X, Y)/Δ and loop 1
// becomes f = X² + Y² − b1²Δ² = 0. f is a trigonometric polynomial of degree 3 in φ (the sextic over (1 + t²)³, so it
// does not depend on the offset the sextic is built at): its real roots are the real assemblies, a double root is where
// two of them meet (a joint-space singular curve), a triple root a cusp (DESIGN.md §3). The derivatives are carried as
// jets (φ-orders 0–3, each with its first derivatives in θ1 and θ2) through the products, so every Newton step below
// has an exact Jacobian.
import type { ThreeRRRGeometry } from './threeRRR';

/** Length of a closure jet: JET[4·d + p] = ∂ᵖ/∂φᵖ of f (d = 0), of ∂f/∂θ1 (d = 1), of ∂f/∂θ2 (d = 2), p = 0…3. */
export const CLOSURE_JET_LENGTH = 12;

const COS_60 = 0.5;
const SIN_60 = Math.sqrt(3) / 2;

// Jets of the six loop-difference entries and of Δ, X, Y, each CLOSURE_JET_LENGTH long.
const m2x = new Float64Array(12);
const m2y = new Float64Array(12);
const k2 = new Float64Array(12);
const m3x = new Float64Array(12);
const m3y = new Float64Array(12);
const k3 = new Float64Array(12);
const det = new Float64Array(12);
const jx = new Float64Array(12);
const jy = new Float64Array(12);

/** out += k·(a·b) as jets: Leibniz in φ up to order 3, first order in θ1 and θ2. */
function mulAdd(a: Float64Array, b: Float64Array, out: Float64Array, k: number): void {
  const a0 = a[0] as number, a1 = a[1] as number, a2 = a[2] as number, a3 = a[3] as number;
  const b0 = b[0] as number, b1 = b[1] as number, b2 = b[2] as number, b3 = b[3] as number;
  out[0] = (out[0] as number) + k * a0 * b0;
  out[1] = (out[1] as number) + k * (a1 * b0 + a0 * b1);
  out[2] = (out[2] as number) + k * (a2 * b0 + 2 * a1 * b1 + a0 * b2);
  out[3] = (out[3] as number) + k * (a3 * b0 + 3 * (a2 * b1 + a1 * b2) + a0 * b3);
  for (let d = 4; d <= 8; d += 4) {
    const c0 = a[d] as number, c1 = a[d + 1] as number, c2 = a[d + 2] as number, c3 = a[d + 3] as number;
    const e0 = b[d] as number, e1 = b[d + 1] as number, e2 = b[d + 2] as number, e3 = b[d + 3] as number;
    out[d] = (out[d] as number) + k * (c0 * b0 + a0 * e0);
    out[d + 1] = (out[d + 1] as number) + k * (c1 * b0 + c0 * b1 + a1 * e0 + a0 * e1);
    out[d + 2] = (out[d + 2] as number) + k * (c2 * b0 + 2 * c1 * b1 + c0 * b2 + a2 * e0 + 2 * a1 * e1 + a0 * e2);
    out[d + 3] = (out[d + 3] as number) + k * (c3 * b0 + 3 * (c2 * b1 + c1 * b2) + c0 * b3 + a3 * e0 + 3 * (a2 * e1 + a1 * e2) + a0 * e3);
  }
}

/**
 * Jets of one loop-difference row: mx = h·cos ψ − wx, my = h·sin ψ − wy, k = κ + h·(cos ψ·wx + sin ψ·wy) with
 * κ = −(h² + |w|² − b² + b1²)/2, for ψ with cos ψ = c, sin ψ = s, w = (wx, wy) and its θ-derivatives (w1x, w1y), (w2x, w2y).
 */
function setRow(
  mx: Float64Array,
  my: Float64Array,
  k: Float64Array,
  h: number,
  c: number,
  s: number,
  wx: number,
  wy: number,
  w1x: number,
  w1y: number,
  w2x: number,
  w2y: number,
  kappa: number,
): void {
  // φ-derivatives of cos ψ and sin ψ: (c, −s, −c, s) and (s, c, −s, −c).
  mx[0] = h * c - wx;
  mx[1] = -h * s;
  mx[2] = -h * c;
  mx[3] = h * s;
  my[0] = h * s - wy;
  my[1] = h * c;
  my[2] = -h * s;
  my[3] = -h * c;
  k[0] = kappa + h * (c * wx + s * wy);
  k[1] = h * (-s * wx + c * wy);
  k[2] = -h * (c * wx + s * wy);
  k[3] = h * (s * wx - c * wy);
  // θ-derivatives: only the p = 0 entries of mx, my depend on θ; k through κ and w.
  mx[4] = -w1x;
  mx[5] = 0;
  mx[6] = 0;
  mx[7] = 0;
  mx[8] = -w2x;
  mx[9] = 0;
  mx[10] = 0;
  mx[11] = 0;
  my[4] = -w1y;
  my[5] = 0;
  my[6] = 0;
  my[7] = 0;
  my[8] = -w2y;
  my[9] = 0;
  my[10] = 0;
  my[11] = 0;
  k[4] = -(wx * w1x + wy * w1y) + h * (c * w1x + s * w1y);
  k[5] = h * (-s * w1x + c * w1y);
  k[6] = -h * (c * w1x + s * w1y);
  k[7] = h * (s * w1x - c * w1y);
  k[8] = -(wx * w2x + wy * w2y) + h * (c * w2x + s * w2y);
  k[9] = h * (-s * w2x + c * w2y);
  k[10] = -h * (c * w2x + s * w2y);
  k[11] = h * (s * w2x - c * w2y);
}

/**
 * The closure jet at (θ1, θ2, θ3, φ) into `out` (length ≥ CLOSURE_JET_LENGTH): out[4d + p] is ∂ᵖ/∂φᵖ of f, ∂f/∂θ1,
 * ∂f/∂θ2 for d = 0, 1, 2. Allocation-free; inputs are not validated (callers do).
 */
export function threeRRRClosureJet(g: ThreeRRRGeometry, theta1: number, theta2: number, theta3: number, phi: number, out: Float64Array): void {
  const c1 = Math.cos(theta1), s1 = Math.sin(theta1);
  const c2 = Math.cos(theta2), s2 = Math.sin(theta2);
  const dx = g.a1 * c1, dy = g.a1 * s1;
  // u = E − D and v = F − D; ∂/∂θ1 of both is −∂D/∂θ1 = a1·(sin θ1, −cos θ1); only u depends on θ2.
  const ux = g.Qx + g.a2 * c2 - dx, uy = g.a2 * s2 - dy;
  const vx = g.Rx + g.a3 * Math.cos(theta3) - dx, vy = g.Ry + g.a3 * Math.sin(theta3) - dy;
  const d1x = g.a1 * s1, d1y = -g.a1 * c1;
  const u2x = -g.a2 * s2, u2y = g.a2 * c2;
  const h = g.h, bb1 = g.b1 * g.b1;
  const c = Math.cos(phi), s = Math.sin(phi);
  setRow(m2x, m2y, k2, h, c, s, ux, uy, d1x, d1y, u2x, u2y, -0.5 * (h * h + ux * ux + uy * uy - g.b2 * g.b2 + bb1));
  // φ + π/3 for the third loop.
  const c3 = COS_60 * c - SIN_60 * s, s3 = SIN_60 * c + COS_60 * s;
  setRow(m3x, m3y, k3, h, c3, s3, vx, vy, d1x, d1y, 0, 0, -0.5 * (h * h + vx * vx + vy * vy - g.b3 * g.b3 + bb1));
  det.fill(0);
  jx.fill(0);
  jy.fill(0);
  mulAdd(m2x, m3y, det, 1);
  mulAdd(m2y, m3x, det, -1);
  mulAdd(k2, m3y, jx, 1);
  mulAdd(m2y, k3, jx, -1);
  mulAdd(m2x, k3, jy, 1);
  mulAdd(k2, m3x, jy, -1);
  for (let i = 0; i < CLOSURE_JET_LENGTH; i++) out[i] = 0;
  mulAdd(jx, jx, out, 1);
  mulAdd(jy, jy, out, 1);
  mulAdd(det, det, out, -bb1);
}

/** cos and sin of kπ/4, k = 0…7: the sample directions of threeRRRClosureScale. */
const SAMPLE_COS = Float64Array.from({ length: 8 }, (_, k) => Math.cos((k * Math.PI) / 4));
const SAMPLE_SIN = Float64Array.from({ length: 8 }, (_, k) => Math.sin((k * Math.PI) / 4));

/**
 * A lower bound on max over φ of |f(φ; θ)|, the scale the singular-curve tolerances are relative to: the largest |f|
 * over eight equally spaced φ (f has degree 3 in φ, so the true maximum is at most 1/cos(3π/8) ≈ 2.6 times this).
 * Judging |f| against a lower bound makes every accept test conservative.
 */
export function threeRRRClosureScale(g: ThreeRRRGeometry, theta1: number, theta2: number, theta3: number): number {
  const dx = g.a1 * Math.cos(theta1), dy = g.a1 * Math.sin(theta1);
  const ux = g.Qx + g.a2 * Math.cos(theta2) - dx, uy = g.a2 * Math.sin(theta2) - dy;
  const vx = g.Rx + g.a3 * Math.cos(theta3) - dx, vy = g.Ry + g.a3 * Math.sin(theta3) - dy;
  const h = g.h, bb1 = g.b1 * g.b1;
  const kappa2 = -0.5 * (h * h + ux * ux + uy * uy - g.b2 * g.b2 + bb1);
  const kappa3 = -0.5 * (h * h + vx * vx + vy * vy - g.b3 * g.b3 + bb1);
  let best = 0;
  for (let k = 0; k < 8; k++) {
    const c = SAMPLE_COS[k] as number, s = SAMPLE_SIN[k] as number;
    const c3 = COS_60 * c - SIN_60 * s, s3 = SIN_60 * c + COS_60 * s;
    const a21 = h * c - ux, a22 = h * s - uy, r2 = kappa2 + h * (c * ux + s * uy);
    const a31 = h * c3 - vx, a32 = h * s3 - vy, r3 = kappa3 + h * (c3 * vx + s3 * vy);
    const D = a21 * a32 - a22 * a31;
    const X = r2 * a32 - a22 * r3;
    const Y = a21 * r3 - r2 * a31;
    best = Math.max(best, Math.abs(X * X + Y * Y - bb1 * D * D));
  }
  return best;
}

/**
 * How far the loop-difference system at (θ, φ) is from rank one: √(Δ² + (X/L)² + (Y/L)²)/L² with L the longest length,
 * dimensionless. Where it vanishes, f has a double root at φ without two solutions meeting: the two linear equations
 * for A − D are dependent (e.g. |E − D| = h at φ along E − D with b1 = b2, a parallelogram DABE), so loop 1 cuts their
 * common line in two distinct assemblies with the same φ. Their φ cross; nothing is singular, the real count does not
 * change. Those double roots form curves of their own in the slice; they are not singular curves.
 */
export function threeRRRClosureDegeneracy(g: ThreeRRRGeometry, theta1: number, theta2: number, theta3: number, phi: number): number {
  const dx = g.a1 * Math.cos(theta1), dy = g.a1 * Math.sin(theta1);
  const ux = g.Qx + g.a2 * Math.cos(theta2) - dx, uy = g.a2 * Math.sin(theta2) - dy;
  const vx = g.Rx + g.a3 * Math.cos(theta3) - dx, vy = g.Ry + g.a3 * Math.sin(theta3) - dy;
  const h = g.h, bb1 = g.b1 * g.b1;
  const c = Math.cos(phi), s = Math.sin(phi);
  const c3 = COS_60 * c - SIN_60 * s, s3 = SIN_60 * c + COS_60 * s;
  const a21 = h * c - ux, a22 = h * s - uy, r2 = -0.5 * (h * h + ux * ux + uy * uy - g.b2 * g.b2 + bb1) + h * (c * ux + s * uy);
  const a31 = h * c3 - vx, a32 = h * s3 - vy, r3 = -0.5 * (h * h + vx * vx + vy * vy - g.b3 * g.b3 + bb1) + h * (c3 * vx + s3 * vy);
  const D = a21 * a32 - a22 * a31;
  const X = r2 * a32 - a22 * r3;
  const Y = a21 * r3 - r2 * a31;
  const L = Math.max(h, g.a1, g.b1, g.a2, g.b2, g.a3, g.b3);
  return Math.sqrt(D * D + (X / L) ** 2 + (Y / L) ** 2) / (L * L);
}
