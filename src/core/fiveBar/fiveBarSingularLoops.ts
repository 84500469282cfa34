// The five-bar joint-space singular set |B1B2| = L2 ± L3 as closed parametrised loops on the (θ1, θ2) torus (DESIGN.md §3).
import type { FiveBarGeometry } from './fiveBar';

export type SingularKind = 'sum' | 'difference';

/**
 * One closed loop of the set |B1 − B2| = distance, parametrised by σ ∈ [0, 2π] (σ = 2π is σ = 0 again).
 * Expanding |B1 − B2|² with B1 = L1·e(θ1), B2 = (b, 0) + L4·e(θ2) gives, for each θ1,
 * α cos θ2 + β sin θ2 = γ with α = 2L4(b − L1 cos θ1), β = −2L1L4 sin θ1,
 * γ = distance² − L1² − L4² − b² + 2bL1 cos θ1, so θ2 = atan2(β, α) ± acos(γ/√(α² + β²)).
 * - `folded`: θ1 sweeps an interval and back, θ1 = center − halfWidth·cos σ, on the + branch for σ ∈ (0, π)
 *   and the − branch for σ ∈ (π, 2π). The branches meet at the folds σ = 0 and σ = π where |γ| = √(α² + β²),
 *   and the cosine spacing makes θ2 change linearly in σ there (θ2 − θ2fold ∝ √(θ1 − θ1fold)).
 * - `turn`: every θ1 has solutions, θ1 = σ − π, on one branch only (`branch`), so each branch is its own loop.
 */
export type FiveBarSingularLoop = {
  kind: SingularKind;
  distance: number;
  shape: 'folded' | 'turn';
  center: number;
  halfWidth: number;
  branch: 1 | -1;
};

/** |B1B2| on each kind of singular curve. */
export function singularDistance(g: FiveBarGeometry, kind: SingularKind): number {
  return kind === 'sum' ? g.L2 + g.L3 : Math.abs(g.L2 - g.L3);
}

/**
 * The loops of one kind. θ1 admits solutions when ρ = |B1 − A2| lies in [|d − L4|, d + L4], and
 * ρ² = L1² + b² − 2bL1 cos θ1, so the admissible cos θ1 form one interval [cLo, cHi]: no guessing from samples.
 * A loop of zero width (d = 0 when L2 = L3, where B1 = B2 at up to two isolated postures, or a tangency) is dropped:
 * it is a point, not a curve, and the forward kinematics is undefined there.
 */
export function fiveBarSingularLoops(g: FiveBarGeometry, kind: SingularKind): FiveBarSingularLoop[] {
  const d = singularDistance(g, kind);
  if (!(d > 0)) return [];
  const base = g.L1 * g.L1 + g.b * g.b;
  const low = base - (d + g.L4) * (d + g.L4); // bounds of 2bL1·cos θ1
  const high = base - (d - g.L4) * (d - g.L4);
  const loop = (shape: 'folded' | 'turn', center: number, halfWidth: number, branch: 1 | -1): FiveBarSingularLoop => ({
    kind,
    distance: d,
    shape,
    center,
    halfWidth,
    branch,
  });
  const turns = [loop('turn', 0, Math.PI, 1), loop('turn', 0, Math.PI, -1)];
  const k = 2 * g.b * g.L1;
  if (k === 0) return low <= 0 && 0 <= high ? turns : [];
  const cLo = Math.min(low / k, high / k);
  const cHi = Math.max(low / k, high / k);
  if (cLo > 1 || cHi < -1) return [];
  if (cLo <= -1 && cHi >= 1) return turns;
  const folded: FiveBarSingularLoop[] = [];
  const addInterval = (from: number, to: number): void => {
    if (to - from > 0) folded.push(loop('folded', (from + to) / 2, (to - from) / 2, 1));
  };
  if (cHi >= 1) addInterval(-Math.acos(cLo), Math.acos(cLo));
  else if (cLo <= -1) addInterval(Math.acos(cHi), 2 * Math.PI - Math.acos(cHi));
  else {
    addInterval(Math.acos(cHi), Math.acos(cLo));
    addInterval(-Math.acos(cLo), -Math.acos(cHi));
  }
  return folded;
}

/** θ1 of a loop at parameter σ (not wrapped: folded loops around θ1 = π run past it). */
export function loopTheta1(loop: FiveBarSingularLoop, sigma: number): number {
  return loop.shape === 'turn' ? sigma - Math.PI : loop.center - loop.halfWidth * Math.cos(sigma);
}

/**
 * θ2 of a loop at θ1 = loopTheta1(σ), in (−2π, 2π] (callers unwrap it), or NaN where it is undefined
 * (B1 = A2 exactly, so α = β = 0). `atFold` snaps acos to exactly 0 or π at σ = 0 and σ = π so the two branches
 * meet exactly instead of √ε apart.
 */
export function loopTheta2(g: FiveBarGeometry, loop: FiveBarSingularLoop, sigma: number, atFold = false): number {
  const theta1 = loopTheta1(loop, sigma);
  const c1 = Math.cos(theta1);
  const s1 = Math.sin(theta1);
  const alpha = 2 * g.L4 * (g.b - g.L1 * c1);
  const beta = -2 * g.L1 * g.L4 * s1;
  const gamma = loop.distance * loop.distance - g.L1 * g.L1 - g.L4 * g.L4 - g.b * g.b + 2 * g.b * g.L1 * c1;
  // √(α² + β²), not Math.hypot: its overflow care costs more than the rest of a sample, and α, β are ~L1·L4.
  const r = Math.sqrt(alpha * alpha + beta * beta);
  if (r === 0) return Number.NaN;
  let ratio = gamma / r;
  if (atFold) ratio = ratio >= 0 ? 1 : -1;
  const spread = Math.acos(Math.min(1, Math.max(-1, ratio)));
  const branch = loop.shape === 'turn' ? loop.branch : Math.sin(sigma) >= 0 ? 1 : -1;
  const theta2 = Math.atan2(beta, alpha) + branch * spread;
  return atFold ? theta2 : polishTheta2(g, loop.distance, g.L1 * c1, g.L1 * s1, theta2);
}


/**
 * One Newton step on |B1 − B2(θ2)|² = d², evaluated from the coordinates: γ cancels terms of size L1² + L4² + b²,
 * which costs relative accuracy in d when d is short. Skipped near a fold, where the derivative vanishes and the
 * closed form is already accurate in |B1B2| (it is stationary there).
 */
function polishTheta2(g: FiveBarGeometry, d: number, b1x: number, b1y: number, theta2: number): number {
  const c2 = Math.cos(theta2);
  const s2 = Math.sin(theta2);
  const dx = g.b + g.L4 * c2 - b1x;
  const dy = g.L4 * s2 - b1y;
  const residual = dx * dx + dy * dy - d * d;
  const slope = 2 * g.L4 * (dy * c2 - dx * s2);
  if (!(Math.abs(slope) > 1e-3 * g.L4 * d)) return theta2;
  return theta2 - residual / slope;
}

/** Even samples per loop (before refinement): enough for a smooth curve at phone resolution, few enough for the 0.5 ms budget. */
export const LOOP_SAMPLES = 192;

/** Loop samples σ0 = 0 < σ1 < … < σn = 2π, with θ2 unwrapped along the loop (NaN where undefined). */
export type LoopSamples = { sigma: Float64Array; theta1: Float64Array; theta2: Float64Array };

const TWO_PI = 2 * Math.PI;
/** Largest θ2 step between samples: where B1 passes close to A2, θ2 turns fast and even spacing would cut corners. */
const MAX_THETA2_STEP = 0.12;
const MAX_REFINEMENT_DEPTH = 8;

/** Moves angle a by a multiple of 2π to within π of ref. */
export const unwrapNear = (a: number, ref: number): number => a - TWO_PI * Math.round((a - ref) / TWO_PI);

/** True at the parameters where a folded loop's branches meet. */
export const isFoldSigma = (loop: FiveBarSingularLoop, sigma: number): boolean =>
  loop.shape === 'folded' && (sigma === 0 || sigma === Math.PI || sigma === TWO_PI);

/**
 * Samples the loop at n even steps of σ (the folds σ = 0, π among them), halving a step, up to a few times,
 * wherever θ2 changes by more than MAX_THETA2_STEP across it.
 */
export function sampleLoop(g: FiveBarGeometry, loop: FiveBarSingularLoop, n = LOOP_SAMPLES): LoopSamples {
  const sigmas: number[] = [];
  const theta2s: number[] = [];
  let previous = Number.NaN;
  const push = (s: number, t2: number): void => {
    const unwrapped = unwrapNear(t2, Number.isNaN(previous) ? 0 : previous);
    sigmas.push(s);
    theta2s.push(unwrapped);
    if (!Number.isNaN(unwrapped)) previous = unwrapped;
  };
  const theta2At = (s: number): number => loopTheta2(g, loop, s, isFoldSigma(loop, s));
  // Adds samples strictly between a and b (θ2(a) already pushed), then b.
  const refine = (a: number, b: number, t2b: number, depth: number): void => {
    const ta = theta2s[theta2s.length - 1] as number;
    if (depth < MAX_REFINEMENT_DEPTH && Math.abs(unwrapNear(t2b, ta) - ta) > MAX_THETA2_STEP) {
      const mid = (a + b) / 2;
      refine(a, mid, theta2At(mid), depth + 1);
      refine(mid, b, t2b, depth + 1);
      return;
    }
    push(b, t2b);
  };
  push(0, theta2At(0));
  for (let k = 1; k <= n; k++) {
    const s = k === n ? TWO_PI : 2 * k === n ? Math.PI : (TWO_PI * k) / n;
    refine(sigmas[sigmas.length - 1] as number, s, theta2At(s), 0);
  }
  const sigma = Float64Array.from(sigmas);
  return { sigma, theta1: sigma.map((s) => loopTheta1(loop, s)), theta2: Float64Array.from(theta2s) };
}

/**
 * Bisection for the parameter where `inside` stops holding between σ = a (inside) and σ = b (outside);
 * returns the last σ found inside, so a point there still satisfies the caller's condition.
 */
export function bisectBoundary(inside: (sigma: number) => boolean, a: number, b: number): number {
  let lo = a;
  let hi = b;
  for (let i = 0; i < 80; i++) {
    const mid = (lo + hi) / 2;
    if (mid === lo || mid === hi) break;
    if (inside(mid)) lo = mid;
    else hi = mid;
  }
  return lo;
}
