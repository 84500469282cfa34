// The forward closure f(φ) = X² + Y² − l1²·Δ² of three legs to a rigid triangle and its derivatives, analytically, over a two-parameter family: what the joint-space slices of the 3RRR and the 3-RPR are traced on.
//
// The forward problem (legsTriangleForward.ts): relative to the first leg's base P1, with u = P2 − P1, v = P3 − P1,
// the loop differences give (s·e(φ) − u)·a = k2 and (t·e(φ + β) − v)·a = k3 with ki = κi + (side)·e·(u or v) and
// κ2 = −(s² + |u|² − l2² + l1²)/2, κ3 = −(t² + |v|² − l3² + l1²)/2; Cramer gives a = (X, Y)/Δ and loop 1 becomes
// f = X² + Y² − l1²Δ² = 0. f is a trigonometric polynomial of degree 3 in φ: its real roots are the real assemblies,
// a double root is where two of them meet (a singular curve of the slice), a triple root a cusp (DESIGN.md §3).
// A slice varies two parameters p1, p2: the 3RRR moves the base points (θ1, θ2 move D and E), the 3-RPR the leg
// lengths (ρ1, ρ2). The adapter writes u, v, l1², l2², l3² and their first derivatives in p1, p2 into
// `closureProblem`; the derivatives are carried as jets (φ-orders 0–3, each with its first derivatives in p1 and p2)
// through the products, so every Newton step of the tracer has an exact Jacobian.

/** Length of a closure jet: JET[4·d + p] = ∂ᵖ/∂φᵖ of f (d = 0), of ∂f/∂p1 (d = 1), of ∂f/∂p2 (d = 2), p = 0…3. */
export const CLOSURE_JET_LENGTH = 12;

/**
 * The family of the next closure evaluation, written by a robot's adapter: the triangle's sides s = |V1V2|, t = |V1V3|
 * and its angle β at V1 as (cb, sb); u = P2 − P1 and v = P3 − P1 with their derivatives (u1 = ∂u/∂p1, u2 = ∂u/∂p2, v1,
 * v2); the squared leg lengths L1 = l1², L2, L3 with theirs (L11 = ∂L1/∂p1, L12 = ∂L1/∂p2, …).
 */
export type ClosureProblem = {
  s: number;
  t: number;
  cb: number;
  sb: number;
  ux: number;
  uy: number;
  vx: number;
  vy: number;
  u1x: number;
  u1y: number;
  u2x: number;
  u2y: number;
  v1x: number;
  v1y: number;
  v2x: number;
  v2y: number;
  L1: number;
  L2: number;
  L3: number;
  L11: number;
  L12: number;
  L21: number;
  L22: number;
  L31: number;
  L32: number;
};

/** The one family record the closure functions read; set every field before each evaluation. */
export const closureProblem: ClosureProblem = {
  s: 0,
  t: 0,
  cb: 1,
  sb: 0,
  ux: 0,
  uy: 0,
  vx: 0,
  vy: 0,
  u1x: 0,
  u1y: 0,
  u2x: 0,
  u2y: 0,
  v1x: 0,
  v1y: 0,
  v2x: 0,
  v2y: 0,
  L1: 0,
  L2: 0,
  L3: 0,
  L11: 0,
  L12: 0,
  L21: 0,
  L22: 0,
  L31: 0,
  L32: 0,
};

const problem = closureProblem;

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
const det2 = new Float64Array(12);

/** out += k·(a·b) as jets: Leibniz in φ up to order 3, first order in p1 and p2. */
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
 * κ = −(h² + |w|² − Lw + L1)/2, for ψ with cos ψ = c, sin ψ = s, w = (wx, wy) and its p-derivatives (w1x, w1y),
 * (w2x, w2y); dk1, dk2 are κ's p-derivatives.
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
  dk1: number,
  dk2: number,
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
  // p-derivatives: only the φ-order-0 entries of mx, my depend on p; k through κ and w.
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
  k[4] = dk1 + h * (c * w1x + s * w1y);
  k[5] = h * (-s * w1x + c * w1y);
  k[6] = -h * (c * w1x + s * w1y);
  k[7] = h * (s * w1x - c * w1y);
  k[8] = dk2 + h * (c * w2x + s * w2y);
  k[9] = h * (-s * w2x + c * w2y);
  k[10] = -h * (c * w2x + s * w2y);
  k[11] = h * (s * w2x - c * w2y);
}

/**
 * The closure jet of the family in `closureProblem` at φ into `out` (length ≥ CLOSURE_JET_LENGTH): out[4d + p] is
 * ∂ᵖ/∂φᵖ of f, ∂f/∂p1, ∂f/∂p2 for d = 0, 1, 2. Allocation-free.
 */
export function legsTriangleClosureJet(phi: number, out: Float64Array): void {
  const { s: side2, t: side3, cb, sb, ux, uy, vx, vy, L1, L2, L3, L11, L12, L21, L22, L31, L32 } = problem;
  const c = Math.cos(phi), s = Math.sin(phi);
  // κ's derivatives: −(w·∂w) − (∂L1 − ∂Lw)/2; written so that a family whose lengths do not move (∂L = 0) takes exactly −(w·∂w).
  const dk21 = L11 === 0 && L21 === 0 ? -(ux * problem.u1x + uy * problem.u1y) : -(ux * problem.u1x + uy * problem.u1y) - 0.5 * (L11 - L21);
  const dk22 = L12 === 0 && L22 === 0 ? -(ux * problem.u2x + uy * problem.u2y) : -(ux * problem.u2x + uy * problem.u2y) - 0.5 * (L12 - L22);
  const dk31 = L11 === 0 && L31 === 0 ? -(vx * problem.v1x + vy * problem.v1y) : -(vx * problem.v1x + vy * problem.v1y) - 0.5 * (L11 - L31);
  const dk32 = L12 === 0 && L32 === 0 ? -(vx * problem.v2x + vy * problem.v2y) : -(vx * problem.v2x + vy * problem.v2y) - 0.5 * (L12 - L32);
  setRow(m2x, m2y, k2, side2, c, s, ux, uy, problem.u1x, problem.u1y, problem.u2x, problem.u2y, -0.5 * (side2 * side2 + ux * ux + uy * uy - L2 + L1), dk21, dk22);
  // φ + β for the third loop.
  const c3 = cb * c - sb * s, s3 = sb * c + cb * s;
  setRow(m3x, m3y, k3, side3, c3, s3, vx, vy, problem.v1x, problem.v1y, problem.v2x, problem.v2y, -0.5 * (side3 * side3 + vx * vx + vy * vy - L3 + L1), dk31, dk32);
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
  mulAdd(det, det, out, -L1);
  // −L1·Δ² also moves with L1 itself (the 3-RPR's first leg length).
  if (L11 !== 0 || L12 !== 0) {
    det2.fill(0);
    mulAdd(det, det, det2, 1);
    for (let p = 0; p < 4; p++) {
      out[4 + p] = (out[4 + p] as number) - L11 * (det2[p] as number);
      out[8 + p] = (out[8 + p] as number) - L12 * (det2[p] as number);
    }
  }
}

/** Loop-difference entries of the family at e(φ) = (c, s): Δ, X, Y into `cramer`. */
const cramer = { D: 0, X: 0, Y: 0 };
function cramerAt(c: number, s: number): void {
  const { s: side2, t: side3, cb, sb, ux, uy, vx, vy, L1, L2, L3 } = problem;
  const kappa2 = -0.5 * (side2 * side2 + ux * ux + uy * uy - L2 + L1);
  const kappa3 = -0.5 * (side3 * side3 + vx * vx + vy * vy - L3 + L1);
  const c3 = cb * c - sb * s, s3 = sb * c + cb * s;
  const a21 = side2 * c - ux, a22 = side2 * s - uy, r2 = kappa2 + side2 * (c * ux + s * uy);
  const a31 = side3 * c3 - vx, a32 = side3 * s3 - vy, r3 = kappa3 + side3 * (c3 * vx + s3 * vy);
  cramer.D = a21 * a32 - a22 * a31;
  cramer.X = r2 * a32 - a22 * r3;
  cramer.Y = a21 * r3 - r2 * a31;
}

/** cos and sin of kπ/4, k = 0…7: the sample directions of legsTriangleClosureScale. */
const SAMPLE_COS = Float64Array.from({ length: 8 }, (_, k) => Math.cos((k * Math.PI) / 4));
const SAMPLE_SIN = Float64Array.from({ length: 8 }, (_, k) => Math.sin((k * Math.PI) / 4));

/**
 * A lower bound on max over φ of |f| for the family in `closureProblem`, the scale the singular-curve tolerances are
 * relative to: the largest |f| over eight equally spaced φ (f has degree 3 in φ, so the true maximum is at most
 * 1/cos(3π/8) ≈ 2.6 times this). Judging |f| against a lower bound makes every accept test conservative.
 */
export function legsTriangleClosureScale(): number {
  const L1 = problem.L1;
  let best = 0;
  for (let k = 0; k < 8; k++) {
    cramerAt(SAMPLE_COS[k] as number, SAMPLE_SIN[k] as number);
    const { D, X, Y } = cramer;
    best = Math.max(best, Math.abs(X * X + Y * Y - L1 * D * D));
  }
  return best;
}

/**
 * How far the loop-difference system of the family in `closureProblem` at φ is from rank one: √(Δ² + (X/L)² + (Y/L)²)/L²
 * with L the given length scale, dimensionless. Where it vanishes, f has a double root at φ without two solutions
 * meeting: the two linear equations for the first vertex are dependent, so loop 1 cuts their common line in two
 * distinct assemblies with the same φ. Their φ cross; nothing is singular, the real count does not change.
 */
export function legsTriangleClosureDegeneracy(phi: number, L: number): number {
  cramerAt(Math.cos(phi), Math.sin(phi));
  const { D, X, Y } = cramer;
  return Math.sqrt(D * D + (X / L) ** 2 + (Y / L) ** 2) / (L * L);
}
