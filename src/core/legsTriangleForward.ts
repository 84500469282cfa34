// Forward kinematics of three legs of given lengths from fixed base points to a rigid triangle (the 3-RPR forward problem, Gosselin & Sefrioui 1991): all six roots of the sextic and the real poses. One kernel for the 3RRR at fixed cranks and the 3-RPR.
//
// The triangle has vertices V1, V2, V3 with V2 − V1 = s·e(φ) and V3 − V1 = t·e(φ + β); leg i joins the base point Pi
// to Vi and has length li. Work relative to P1 with the unknown a = V1 − P1 and u = P2 − P1, v = P3 − P1:
//   loop 1  |a|² = b1²,   loop 2  |a + s·e(φ) − u|² = b2²,   loop 3  |a + t·e(φ + β) − v|² = b3².
// Loops 2 − 1 and 3 − 1 are linear in a:  (s·e(φ) − u)·a = κ2 + s·e(φ)·u,  (t·e(φ + β) − v)·a = κ3 + t·e(φ + β)·v,
// with κ2 = −(s² + |u|² − b2² + b1²)/2 and κ3 = −(t² + |v|² − b3² + b1²)/2. Cramer gives a = (X, Y)/Δ, and loop 1
// becomes N = X² + Y² − b1²Δ² = 0. Every entry is α·cos ψ + β·sin ψ + γ with φ = φ0 + ψ; with t = tan(ψ/2) it is a
// quadratic in t over (1 + t²), so N is a degree-8 polynomial in t which always has the factor (1 + t²) (at t = ±i
// both rows are parallel to (1, ±i)); dividing it out exactly leaves the sextic (DESIGN.md §3). Traps handled here:
//  1. φ = φ0 + π is t = ∞: when the leading coefficient is small the sextic is rebuilt with another offset φ0.
//  2. Near-double roots: Aberth–Ehrlich in double precision keeps them apart; each real candidate is polished by
//     Newton on N(t) evaluated from the unexpanded loop entries, and is `real` only when its pose closes all three
//     loops to the problem's tolerance, never because |Im φ| is small.
//  3. Δ = 0 at a root (rows of the loop differences parallel): the pose is recovered from pairs of the original loop
//     circles instead (the circleIntersection rule), keeping the candidate that best closes all three loops.
// The solver is synchronous and allocation-free: a robot's adapter writes the problem into `legsTriangle`, calls
// legsTriangleSolve, and reads the roots (legsTriangleInto, legsTriangleRoots). The pose reported for each root is
// a point fixed to the triangle, V1 + r·(rc·e(φ) + rs·e(φ + π/2)): the 3RRR reports its centre G, the 3-RPR V1 itself.
import { circleIntersectionPoints, intersectionPoints } from './circleIntersection';
import { aberthEhrlich, type Complex } from './polynomialRoots';
import { sexticStarts } from './sexticStarts';
import { wrapAngle } from './vec';

/** A platform pose: the reported point (x, y) and the orientation φ (the direction of V1→V2). */
export type Pose = { x: number; y: number; phi: number };

export type ForwardRoot = { phi: Complex; real: boolean; pose: Pose };

/**
 * The problem of the next legsTriangleSolve, written field by field by a robot's adapter (a plain record, so the
 * solver's loads stay monomorphic): base point P1 = (dx, dy) and the other two relative to it, u = P2 − P1 and
 * v = P3 − P1; leg lengths b1, b2, b3; the triangle's sides s = |V1V2| and t = |V1V3| and its angle β at V1 as
 * (cb, sb) = (cos β, sin β); the reported point's offset from V1 in the triangle's frame, r·(rc, rs); and the loop
 * closure tolerance (absolute) that makes a root real. A robot whose φ is another side's direction (a relabelled
 * triangle) shifts the roots afterwards (legsTriangleShift).
 */
export type LegsTriangleProblem = {
  dx: number;
  dy: number;
  ux: number;
  uy: number;
  vx: number;
  vy: number;
  b1: number;
  b2: number;
  b3: number;
  s: number;
  t: number;
  cb: number;
  sb: number;
  r: number;
  rc: number;
  rs: number;
  tol: number;
};

/**
 * The kernel's state: the problem of the next solve (set every field of LegsTriangleProblem before each solve) and the
 * offset φ0 of the current sextic with e(φ0) = (c0, s0), in one record (one object fewer in the first load).
 */
const state = {
  dx: 0,
  dy: 0,
  ux: 0,
  uy: 0,
  vx: 0,
  vy: 0,
  b1: 0,
  b2: 0,
  b3: 0,
  s: 0,
  t: 0,
  cb: 1,
  sb: 0,
  r: 0,
  rc: 1,
  rs: 0,
  tol: 0,
  phi0: 0,
  c0: 1,
  s0: 0,
};

/** The one problem record the kernel reads. */
export const legsTriangle: LegsTriangleProblem = state;

/** Loop-closure tolerance relative to max(1, largest length): what both robots call a real assembly (DESIGN.md §2). */
export const LOOP_TOLERANCE = 1e-9;

// Module-local handles on imported functions: one namespace lookup at load instead of one per call where imports are
// compiled to namespace property reads (test runners, dev servers); a bundler makes them plain references anyway.
const solveRoots = aberthEhrlich;
const wrap = wrapAngle;
const starts = sexticStarts;
/** Offsets φ0 tried in turn; the first whose sextic has a healthy leading coefficient is used (trap 1). */
const OFFSETS = [0, 1.9, -1.3] as const;
/** |s6| / max|s_k| below this means a root with |t| ≳ 1e3, i.e. φ within ~2e-3 of φ0 + π: try another state. */
const LEADING_RATIO = 1e-3;
/** Roots with |Im φ| up to this are polished on the real axis and tested for loop closure. */
const REAL_CANDIDATE_IM = 1e-6;
/** The sextic is "identically zero" (a continuum of assemblies, e.g. all legs from one point) below this fraction of its terms' size. */
const DEGENERATE_RATIO = 1e-12;
/**
 * Sweeps allowed from sexticStarts' starts (two suffice when every start is next to its root, up to ~8 on clustered
 * roots); a solve that needs more was started wrong and is redone from cold starts.
 */
const WARM_SWEEPS = 16;

/** Stride of one root in the raw output of legsTriangleInto (and threeRRRForwardInto, threeRPRForwardInto). */
export const FORWARD_STRIDE = 6;
/** Field offsets within one root of the raw output: Re φ, Im φ, 1 if real, x, y, loop residual. */
export const FORWARD_FIELDS = { phiRe: 0, phiIm: 1, real: 2, x: 3, y: 4, residual: 5 } as const;

// Work buffers of the (synchronous, non-re-entrant) solver: the hot path allocates nothing but its result.
/** Six quadratics in t (ascending) for the entries m21, m22, k2, m31, m32, k3. */
const quad = new Float64Array(18);
const det = new Float64Array(5);
const detX = new Float64Array(5);
const detY = new Float64Array(5);
const octic = new Float64Array(9);
const sextic = new Float64Array(7);
const rootRe = new Float64Array(6);
const rootIm = new Float64Array(6);
const raw = new Float64Array(6 * FORWARD_STRIDE);
const order = [0, 1, 2, 3, 4, 5];
/** Directions of the initial Aberth guesses: e(πk/3 + 0.4), off the real axis so no guess starts on a real root. */
const UNIT_RE = Float64Array.from([0, 1, 2, 3, 4, 5], (k) => Math.cos((Math.PI * k) / 3 + 0.4));
const UNIT_IM = Float64Array.from([0, 1, 2, 3, 4, 5], (k) => Math.sin((Math.PI * k) / 3 + 0.4));
/** Size of the octic's terms at the last build: the sextic vanishes identically below DEGENERATE_RATIO of it. */
let termSize = 0;

/** Entry e as α·cos ψ + β·sin ψ + γ → its quadratic numerator (γ + α) + 2β·t + (γ − α)·t² over 1 + t². */
function setEntry(e: number, alpha: number, beta: number, gamma: number): void {
  quad[3 * e] = gamma + alpha;
  quad[3 * e + 1] = 2 * beta;
  quad[3 * e + 2] = gamma - alpha;
}

/** out = (entry i)·(entry j) − (entry k)·(entry l), all quadratics, out a quartic. */
function crossQuadratics(i: number, j: number, k: number, l: number, out: Float64Array): void {
  const i0 = quad[3 * i] as number, i1 = quad[3 * i + 1] as number, i2 = quad[3 * i + 2] as number;
  const j0 = quad[3 * j] as number, j1 = quad[3 * j + 1] as number, j2 = quad[3 * j + 2] as number;
  const k0 = quad[3 * k] as number, k1 = quad[3 * k + 1] as number, k2 = quad[3 * k + 2] as number;
  const l0 = quad[3 * l] as number, b1 = quad[3 * l + 1] as number, b2 = quad[3 * l + 2] as number;
  out[0] = i0 * j0 - k0 * l0;
  out[1] = i0 * j1 + i1 * j0 - (k0 * b1 + k1 * l0);
  out[2] = i0 * j2 + i1 * j1 + i2 * j0 - (k0 * b2 + k1 * b1 + k2 * l0);
  out[3] = i1 * j2 + i2 * j1 - (k1 * b2 + k2 * b1);
  out[4] = i2 * j2 - k2 * b2;
}

/** octic = X² + Y² − b1²·Δ² (all quartics), one pass over the product terms. */
function combineOctic(w: number): void {
  for (let m = 0; m <= 8; m++) {
    let sum = 0;
    const hi = m < 4 ? m : 4;
    for (let i = m > 4 ? m - 4 : 0; i <= hi; i++) {
      const j = m - i;
      sum += (detX[i] as number) * (detX[j] as number) + (detY[i] as number) * (detY[j] as number) + w * (det[i] as number) * (det[j] as number);
    }
    octic[m] = sum;
  }
}

function maxAbs(p: Float64Array): number {
  let m = 0;
  for (let i = 0; i < p.length; i++) m = Math.max(m, Math.abs(p[i] as number));
  return m;
}

/**
 * Builds the sextic of the current problem at offset φ0 into `sextic` (ascending in t = tan((φ − φ0)/2)), and the
 * size of the octic's terms into `termSize` for the degeneracy test. The octic stays in `octic` (for the remainder of
 * its division by 1 + t², which legsTriangleSextic reports).
 */
function buildSextic(phi0: number): void {
  const { s, t, ux, uy, vx, vy, b1, b2, b3, cb, sb } = state;
  const c0 = phi0 === 0 ? 1 : Math.cos(phi0);
  const s0 = phi0 === 0 ? 0 : Math.sin(phi0);
  // φ + β = (φ0 + β) + ψ for the third loop.
  const c1 = cb * c0 - sb * s0;
  const s1 = sb * c0 + cb * s0;
  state.phi0 = phi0;
  state.c0 = c0;
  state.s0 = s0;
  // cos φ = c0·cos ψ − s0·sin ψ, sin φ = s0·cos ψ + c0·sin ψ.
  setEntry(0, s * c0, -s * s0, -ux);
  setEntry(1, s * s0, s * c0, -uy);
  setEntry(2, s * (ux * c0 + uy * s0), s * (uy * c0 - ux * s0), -0.5 * (s * s + ux * ux + uy * uy - b2 * b2 + b1 * b1));
  setEntry(3, t * c1, -t * s1, -vx);
  setEntry(4, t * s1, t * c1, -vy);
  setEntry(5, t * (vx * c1 + vy * s1), t * (vy * c1 - vx * s1), -0.5 * (t * t + vx * vx + vy * vy - b3 * b3 + b1 * b1));
  crossQuadratics(0, 4, 1, 3, det); // Δ = m21·m32 − m22·m31
  crossQuadratics(2, 4, 1, 5, detX); // X = k2·m32 − m22·k3
  crossQuadratics(0, 5, 2, 3, detY); // Y = m21·k3 − k2·m31
  combineOctic(-b1 * b1);
  // Exact division by t² + 1 from the top; the two leftover coefficients are the remainder.
  sextic[6] = octic[8] as number;
  sextic[5] = octic[7] as number;
  for (let k = 4; k >= 0; k--) sextic[k] = (octic[k + 2] as number) - (sextic[k + 2] as number);
  const mx = maxAbs(detX);
  const my = maxAbs(detY);
  const md = maxAbs(det);
  termSize = mx * mx + my * my + b1 * b1 * md * md;
}

/** Builds at the first offset with a healthy leading coefficient (or the best one); false when degenerate. */
function chooseOffsetAndBuild(): boolean {
  let bestRatio = -1;
  let bestPhi0 = 0;
  for (let i = 0; i < OFFSETS.length; i++) {
    const phi0 = OFFSETS[i] as number;
    buildSextic(phi0);
    const size = maxAbs(sextic);
    if (!(size > DEGENERATE_RATIO * termSize)) return false;
    const ratio = Math.abs(sextic[6] as number) / size;
    if (ratio >= LEADING_RATIO) return true;
    if (ratio > bestRatio) {
      bestRatio = ratio;
      bestPhi0 = phi0;
    }
  }
  if (bestPhi0 !== OFFSETS[OFFSETS.length - 1]) buildSextic(bestPhi0);
  return sextic[6] !== 0;
}

/** Value of entry e's quadratic at real t. */
const entryAt = (e: number, t: number): number =>
  (quad[3 * e] as number) + t * ((quad[3 * e + 1] as number) + t * (quad[3 * e + 2] as number));
const entrySlope = (e: number, t: number): number => (quad[3 * e + 1] as number) + 2 * t * (quad[3 * e + 2] as number);

/** N(t) / N′(t) from the unexpanded entries: Newton's step on loop 1 after the linear solve (trap 2). */
function newtonStep(t: number): number {
  const m21 = entryAt(0, t), m22 = entryAt(1, t), k2 = entryAt(2, t), m31 = entryAt(3, t), m32 = entryAt(4, t), k3 = entryAt(5, t);
  const d21 = entrySlope(0, t), d22 = entrySlope(1, t), dk2 = entrySlope(2, t);
  const d31 = entrySlope(3, t), d32 = entrySlope(4, t), dk3 = entrySlope(5, t);
  const D = m21 * m32 - m22 * m31;
  const X = k2 * m32 - m22 * k3;
  const Y = m21 * k3 - k2 * m31;
  const dD = d21 * m32 + m21 * d32 - d22 * m31 - m22 * d31;
  const dX = dk2 * m32 + k2 * d32 - d22 * k3 - m22 * dk3;
  const dY = d21 * k3 + m21 * dk3 - dk2 * m31 - k2 * d31;
  const b1 = state.b1;
  const n = X * X + Y * Y - b1 * b1 * D * D;
  const dn = 2 * (X * dX + Y * dY - b1 * b1 * D * dD);
  return n / dn;
}

/** Polishes a real root t of the sextic by Newton on N; keeps t when Newton wanders (no real root nearby). */
function polish(t0: number): number {
  let t = t0;
  const limit = 1e-6 * (1 + t0 * t0);
  for (let k = 0; k < 4; k++) {
    const step = newtonStep(t);
    if (!Number.isFinite(step) || Math.abs(t - step - t0) > limit) return t;
    t -= step;
    // Quadratic convergence: after a step this small the next would be rounding noise.
    if (Math.abs(step) <= 1e-10 * (1 + Math.abs(t))) break;
  }
  return t;
}

/** |(x, y)| without Math.hypot's overflow care, which costs more than the whole residual here (lengths are moderate). */
const norm = (x: number, y: number): number => Math.sqrt(x * x + y * y);

/** Largest loop error | |Vi − Pi| − li | for a = V1 − P1 at orientation (c, s) = e(φ). */
function residualAt(ax: number, ay: number, c: number, s: number): number {
  const { s: side2, t: side3, ux, uy, vx, vy, cb, sb } = state;
  const c3 = cb * c - sb * s;
  const s3 = sb * c + cb * s;
  return Math.max(
    Math.abs(norm(ax, ay) - state.b1),
    Math.abs(norm(ax + side2 * c - ux, ay + side2 * s - uy) - state.b2),
    Math.abs(norm(ax + side3 * c3 - vx, ay + side3 * s3 - vy) - state.b3),
  );
}

// Module-local handles on the shared intersection: one lookup at load instead of one per use where imports compile to
// namespace property reads (test runners, dev servers); a bundler makes them plain references anyway.
const intersect = circleIntersectionPoints;
const points = intersectionPoints;

/** The best candidate of circlePairs: a = (x, y) and its loop residual. */
const pairBest = { x: 0, y: 0, residual: Infinity };

/** One pair of loop circles in the a-frame: both intersections are tried against all three loops, the better kept. */
function tryCirclePair(x1: number, y1: number, r1: number, x2: number, y2: number, r2: number, c: number, s: number): void {
  if (!intersect(x1, y1, r1, x2, y2, r2)) return;
  for (let o = 0; o < 4; o += 2) {
    const x = points[o] as number;
    const y = points[o + 1] as number;
    const res = residualAt(x, y, c, s);
    if (res < pairBest.residual) {
      pairBest.x = x;
      pairBest.y = y;
      pairBest.residual = res;
    }
  }
}

/**
 * Trap 3: a from pairs of the original loop circles (centres 0, u − s·e(φ), v − t·e(φ + β) in the a-frame), the
 * candidate that best closes all three loops, into pairBest (residual Infinity when no pair of circles meets).
 * Allocation-free: it runs for every real root whose Cramer solve is poor, e.g. all along a φ = 0 drag.
 */
function circlePairs(c: number, s: number): void {
  const { s: side2, t: side3, ux, uy, vx, vy, b1, b2, b3, cb, sb } = state;
  const c3 = cb * c - sb * s;
  const s3 = sb * c + cb * s;
  const x2 = ux - side2 * c, y2 = uy - side2 * s;
  const x3 = vx - side3 * c3, y3 = vy - side3 * s3;
  pairBest.residual = Infinity;
  tryCirclePair(0, 0, b1, x2, y2, b2, c, s);
  tryCirclePair(0, 0, b1, x3, y3, b3, c, s);
  tryCirclePair(x2, y2, b2, x3, y3, b3, c, s);
}

/** Writes root `slot` for a real t: φ, the reported point and the loop residual, recovering a by Cramer or (trap 3) by circle pairs. */
function writeRealRoot(slot: number, t: number): void {
  // cos ψ and sin ψ for t = tan(ψ/2), safe for huge t.
  const q = 1 + t * t;
  const huge = Math.abs(t) > 1e150;
  const cp = huge ? -1 : (1 - t * t) / q;
  const sp = huge ? 2 / t : (2 * t) / q;
  const c = state.c0 * cp - state.s0 * sp;
  const s = state.s0 * cp + state.c0 * sp;
  const m21 = entryAt(0, t), m22 = entryAt(1, t), k2 = entryAt(2, t), m31 = entryAt(3, t), m32 = entryAt(4, t), k3 = entryAt(5, t);
  const D = m21 * m32 - m22 * m31;
  let ax = (k2 * m32 - m22 * k3) / D;
  let ay = (m21 * k3 - k2 * m31) / D;
  let residual = Number.isFinite(ax) && Number.isFinite(ay) ? residualAt(ax, ay, c, s) : Infinity;
  if (Math.abs(D) < 1e-6 * (Math.abs(m21 * m32) + Math.abs(m22 * m31)) || !(residual <= state.tol)) {
    circlePairs(c, s);
    if (!(pairBest.residual >= residual)) {
      ax = pairBest.x;
      ay = pairBest.y;
      residual = pairBest.residual;
    }
  }
  if (!Number.isFinite(ax) || !Number.isFinite(ay)) {
    // No assembly at this φ at all (never NaN): hang V1 on P1.
    ax = 0;
    ay = 0;
    residual = residualAt(0, 0, c, s);
  }
  const o = slot * FORWARD_STRIDE;
  raw[o] = wrap(state.phi0 + 2 * Math.atan(t));
  raw[o + 1] = 0;
  raw[o + 2] = residual <= state.tol ? 1 : 0;
  raw[o + 3] = state.dx + ax + state.r * (state.rc * c - state.rs * s);
  raw[o + 4] = state.dy + ay + state.r * (state.rc * s + state.rs * c);
  raw[o + 5] = residual;
}

/** Real and imaginary part of entry e at t = a + ib, given Re t² = a2 and Im t² = ab2. */
const entryRe = (e: number, a: number, a2: number): number =>
  (quad[3 * e] as number) + (quad[3 * e + 1] as number) * a + (quad[3 * e + 2] as number) * a2;
const entryIm = (e: number, b: number, ab2: number): number => (quad[3 * e + 1] as number) * b + (quad[3 * e + 2] as number) * ab2;

/**
 * Writes a complex root: φ = φ0 + 2·atan(t) (principal branch) and, as the pose, the real parts of the complex
 * assembly: the reported point from a by the complex Cramer solution. Falls back to the real projection when that
 * solution does not exist (Δ = 0 there).
 */
function writeComplexRoot(slot: number, a: number, b: number): void {
  const o = slot * FORWARD_STRIDE;
  const a2 = a * a - b * b;
  const ab2 = 2 * a * b;
  // Entry values at t = a + ib.
  const m21r = entryRe(0, a, a2), m21i = entryIm(0, b, ab2), m22r = entryRe(1, a, a2), m22i = entryIm(1, b, ab2);
  const k2r = entryRe(2, a, a2), k2i = entryIm(2, b, ab2), m31r = entryRe(3, a, a2), m31i = entryIm(3, b, ab2);
  const m32r = entryRe(4, a, a2), m32i = entryIm(4, b, ab2), k3r = entryRe(5, a, a2), k3i = entryIm(5, b, ab2);
  const Dr = m21r * m32r - m21i * m32i - (m22r * m31r - m22i * m31i);
  const Di = m21r * m32i + m21i * m32r - (m22r * m31i + m22i * m31r);
  const Xr = k2r * m32r - k2i * m32i - (m22r * k3r - m22i * k3i);
  const Xi = k2r * m32i + k2i * m32r - (m22r * k3i + m22i * k3r);
  const Yr = m21r * k3r - m21i * k3i - (k2r * m31r - k2i * m31i);
  const Yi = m21r * k3i + m21i * k3r - (k2r * m31i + k2i * m31r);
  const D2 = Dr * Dr + Di * Di;
  const ax = (Xr * Dr + Xi * Di) / D2;
  const ay = (Yr * Dr + Yi * Di) / D2;
  // Re cos ψ and Re sin ψ: (1 − t²)/(1 + t²) and 2t/(1 + t²).
  const qr = 1 + a2;
  const q2 = qr * qr + ab2 * ab2;
  const cp = ((1 - a2) * qr - ab2 * ab2) / q2;
  const sp = (2 * a * qr + 2 * b * ab2) / q2;
  const c = state.c0 * cp - state.s0 * sp;
  const s = state.s0 * cp + state.c0 * sp;
  const x = state.dx + ax + state.r * (state.rc * c - state.rs * s);
  const y = state.dy + ay + state.r * (state.rc * s + state.rs * c);
  const phiIm = 0.5 * Math.log1p((4 * b) / ((1 - b) * (1 - b) + a * a));
  if (Number.isFinite(x) && Number.isFinite(y)) {
    raw[o + 3] = x;
    raw[o + 4] = y;
  } else {
    writeRealRoot(slot, a);
  }
  raw[o] = wrap(state.phi0 + Math.atan2(2 * a, 1 - a * a - b * b));
  raw[o + 1] = Number.isFinite(phiIm) ? phiIm : Math.sign(b) * Number.MAX_VALUE;
  raw[o + 2] = 0;
  raw[o + 5] = Infinity;
}

/** Sort keys of root k: real ones first (0, else 1), then by Re φ, then by Im φ. */
const keyClass = new Float64Array(6);
const keyRe = new Float64Array(6);
const keyIm = new Float64Array(6);

/** Root p sorts before root q. */
function before(p: number, q: number): boolean {
  const cp = keyClass[p] as number, cq = keyClass[q] as number;
  if (cp !== cq) return cp < cq;
  const rp = keyRe[p] as number, rq = keyRe[q] as number;
  return rp !== rq ? rp < rq : (keyIm[p] as number) < (keyIm[q] as number);
}

/** Insertion sort of the six root indices into `order`. */
function sortRoots(): void {
  for (let k = 0; k < 6; k++) {
    const o = k * FORWARD_STRIDE;
    keyClass[k] = raw[o + 2] === 1 ? 0 : 1;
    keyRe[k] = raw[o] as number;
    keyIm[k] = raw[o + 1] as number;
    order[k] = k;
  }
  for (let i = 1; i < 6; i++) {
    const v = order[i] as number;
    let j = i - 1;
    while (j >= 0 && before(v, order[j] as number)) {
      order[j + 1] = order[j] as number;
      j--;
    }
    order[j + 1] = v;
  }
}

/** True when some field of some root is NaN (a defect upstream, never returned: the caller reports no solution). */
function anyNaN(): boolean {
  let sum = 0;
  // No field is −∞ (Im φ is clamped to ±MAX_VALUE, the residual is ≥ 0 or +∞), so the sum is NaN only through a NaN.
  // Six sums of a row, not one loop over the 36 fields: that loop made the whole solve ~10 % slower in V8.
  for (let k = 0; k < 6 * FORWARD_STRIDE; k += FORWARD_STRIDE) {
    sum += (raw[k] as number) + (raw[k + 1] as number) + (raw[k + 2] as number) + (raw[k + 3] as number) + (raw[k + 4] as number) + (raw[k + 5] as number);
  }
  return sum !== sum;
}

/**
 * Cold Aberth starting points into rootRe/rootIm, for when sexticStarts has none or its solve did not settle; false
 * when Aberth should place its own (Bini's circles). One circle of radius |s0/s6|^(1/6) (the geometric mean of the |t|
 * roots) with fixed directions: a dozen fewer logarithms and trig calls than Bini's Newton-polygon circles, and as few
 * sweeps while the root moduli are alike. When the smallest or the largest root is far from that mean (|s0/s1| or
 * |s5/s6|, a lone root's modulus, is off by 10×: e.g. a root at φ ≈ φ0, t ≈ 0), Bini's starts pay for themselves.
 */
function coldStarts(): boolean {
  const s0 = Math.abs(sextic[0] as number), s1 = Math.abs(sextic[1] as number);
  const s5 = Math.abs(sextic[5] as number), s6 = Math.abs(sextic[6] as number);
  const rho = Math.sqrt(Math.cbrt(s0 / s6)) || 1;
  if (s0 < 0.1 * rho * s1 || s5 > 10 * rho * s6) return false;
  for (let k = 0; k < 6; k++) {
    rootRe[k] = rho * (UNIT_RE[k] as number);
    rootIm[k] = rho * (UNIT_IM[k] as number);
  }
  return true;
}

/**
 * Solves the problem in `legsTriangle` into the kernel's root buffer (read it with legsTriangleInto or
 * legsTriangleRoots); false when degenerate (the sextic vanishes identically: a continuum of assemblies, e.g. all
 * three base points at one point with legs equal to the triangle's circumradius), or when a defect upstream gave NaN.
 */
export function legsTriangleSolve(): boolean {
  if (!chooseOffsetAndBuild()) return false;
  if (starts(sextic, rootRe, rootIm)) {
    // Starts next to every root make Aberth converge in two sweeps. A start set that misplaced a root (all six real
    // while a complex pair is there: a real-axis iteration cannot leave the axis) shows as a solve that never
    // settles; the cold starts then solve it afresh, off the axis.
    if (solveRoots(sextic, 6, rootRe, rootIm, WARM_SWEEPS, true) >= WARM_SWEEPS) solveRoots(sextic, 6, rootRe, rootIm, 50, coldStarts());
  } else solveRoots(sextic, 6, rootRe, rootIm, 50, coldStarts());
  for (let k = 0; k < 6; k++) {
    const a = rootRe[k] as number;
    const b = rootIm[k] as number;
    // |Im φ| ≈ 2|b|/(1 + a² + b²) for small b (φ = φ0 + 2·atan t): a cheap test, exact enough for a threshold.
    if (Math.abs(b) <= 0.5 * REAL_CANDIDATE_IM * (1 + a * a + b * b)) {
      // Start at a + b, not a: a conjugate pair this close to the axis is usually a pair of nearby real roots that
      // rounding pushed off it (an ill-conditioned root, e.g. where the Cramer determinant nearly vanishes), and
      // a ± |b| puts one Newton start near each of them (a itself is the critical point between them).
      writeRealRoot(k, polish(a + b));
      if (raw[k * FORWARD_STRIDE + 2] === 0) writeComplexRoot(k, a, b);
    } else {
      writeComplexRoot(k, a, b);
    }
  }
  if (anyNaN()) return false;
  sortRoots();
  return true;
}

/**
 * Adds `shift` to the φ of every root of the last solve (wrapped into (−π, π]) and sorts them again: for a robot whose
 * φ is the direction of another side of the triangle than V1→V2 (the 3-RPR with its longest leg first).
 */
export function legsTriangleShift(shift: number): void {
  for (let k = 0; k < 6 * FORWARD_STRIDE; k += FORWARD_STRIDE) raw[k] = wrap((raw[k] as number) + shift);
  sortRoots();
}

/**
 * Copies the last solve's roots into `out` (length ≥ 36, stride FORWARD_STRIDE, fields FORWARD_FIELDS), sorted: real
 * by φ, then complex by Re φ, Im φ. Six stores per row written out, not a loop over fields: a 6-trip inner loop costs
 * twice the copy itself in V8.
 */
export function legsTriangleInto(out: Float64Array): void {
  for (let i = 0; i < 6; i++) {
    const from = (order[i] as number) * FORWARD_STRIDE;
    const to = i * FORWARD_STRIDE;
    out[to] = raw[from] as number;
    out[to + 1] = raw[from + 1] as number;
    out[to + 2] = raw[from + 2] as number;
    out[to + 3] = raw[from + 3] as number;
    out[to + 4] = raw[from + 4] as number;
    out[to + 5] = raw[from + 5] as number;
  }
}

/** The last solve's six roots as ForwardRoot records, in legsTriangleInto's order. */
export function legsTriangleRoots(): ForwardRoot[] {
  // One array literal of the exact length: pushing would grow the backing store twice.
  return [rootAt(0), rootAt(1), rootAt(2), rootAt(3), rootAt(4), rootAt(5)];
}

/** The root of the given rank as a ForwardRoot, every one built by this one literal so all share their hidden classes. */
function rootAt(rank: number): ForwardRoot {
  const o = (order[rank] as number) * FORWARD_STRIDE;
  const re = raw[o] as number;
  return {
    phi: { re, im: raw[o + 1] as number },
    real: raw[o + 2] === 1,
    pose: { x: raw[o + 3] as number, y: raw[o + 4] as number, phi: re },
  };
}

/**
 * The sextic of the problem in `legsTriangle`, for inspection and tests: ascending coefficients in
 * t = tan((φ − φ0)/2) at the given offset, and the remainder of the exact division of the octic by 1 + t² relative
 * to the size of its terms (~1e-16).
 */
export function legsTriangleSextic(phi0: number): { coefficients: number[]; remainder: number } {
  buildSextic(phi0);
  // The two coefficients the exact division by t² + 1 leaves over, relative to the size of the octic's terms.
  const r1 = (octic[1] as number) - (sextic[1] as number);
  const r0 = (octic[0] as number) - (sextic[0] as number);
  return { coefficients: Array.from(sextic), remainder: Math.max(Math.abs(r0), Math.abs(r1)) / Math.max(termSize, Number.MIN_VALUE) };
}

