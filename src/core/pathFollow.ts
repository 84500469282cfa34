// Following one forward root along a straight segment of three joint values (a robot's forward-mode path, issue 13 §2): the step rule of the slice's root follower with θ3 (or ρ3) moving too, shared by the 3RRR and the 3-RPR.
//
// Each step solves the forward problem afresh and takes the root nearest the prediction (the last root plus its last
// change) in the complex φ plane and in the platform's position; a step is taken only when that choice is unambiguous
// (nearest at most a quarter as far as the second nearest) and otherwise halved. Where it cannot be made unambiguous
// the followed root has met another at a double root (a singular curve of the slice): the follower steps JUMP past it
// and takes, of the two roots that met, the one with Im φ > 0 when they turned complex (the tracked posture has left
// the workspace), or the one nearer the last real posture when they turned real (it comes back). Both choices depend
// on where the double root is, not on the sampling, so a finer path reaches the same root.
import { FORWARD_FIELDS, FORWARD_STRIDE, type Pose } from './legsTriangleForward';
import { wrapAngle } from './vec';

/** Three joint values: crank angles (3RRR) or leg lengths (3-RPR). */
export type Joints = readonly [number, number, number];

/** A robot's raw forward solver at three joint values: six roots into `out` (FORWARD_STRIDE layout), 6, or 0 when degenerate. */
export type JointForward = (q1: number, q2: number, q3: number, out: Float64Array) => number;

/** Largest step of any joint between forward solves (radians, or `unit`s for a robot whose joints are lengths), as the slice's root follower. */
const MAX_STEP = 0.25 * (Math.PI / 180);
/** Below this step (radians) the nearest root stays ambiguous: two roots have met. */
const MIN_STEP = 1e-9;
/**
 * Largest miss of the prediction a step may have (radians of φ, or lengths over the design's scale): where a root moves
 * fast (near a cusp) the ratio test alone accepted long steps that landed on a neighbour, so the steps shrink there too.
 */
const MAX_MOVE = 0.02;
/** How far past a double root the follower steps before choosing (radians). */
const JUMP = 1e-6;

/**
 * The followed root: crank angles, φ = re + i·im, G = (x, y); `lastReal` is its last real pose while it is complex
 * (null when it is real: then the state itself is; one object fewer per step).
 */
export type PathFollowState = { theta: Joints; re: number; im: number; x: number; y: number; real: boolean; lastReal: Pose | null };

/** The last real pose of a followed root: its own when real. */
export const lastRealOf = (state: PathFollowState): Pose | null => (state.real ? { x: state.x, y: state.y, phi: state.re } : state.lastReal);

const buffer = new Float64Array(6 * FORWARD_STRIDE);
const field = (k: number, f: number): number => buffer[k * FORWARD_STRIDE + f] as number;

/** Squared distance of root k of `buffer` from (re, im, x, y), G over the length `scale` (distinct assemblies may share φ). */
function rootDistance(k: number, re: number, im: number, x: number, y: number, scale: number): number {
  // Plain indexed reads: through a helper per field this was a sixth of the follower's time.
  const o = k * FORWARD_STRIDE;
  let dRe = (buffer[o + FORWARD_FIELDS.phiRe] as number) - re;
  if (dRe > Math.PI || dRe <= -Math.PI) dRe = wrapAngle(dRe);
  const dIm = (buffer[o + FORWARD_FIELDS.phiIm] as number) - im;
  const dx = ((buffer[o + FORWARD_FIELDS.x] as number) - x) / scale, dy = ((buffer[o + FORWARD_FIELDS.y] as number) - y) / scale;
  // Squared: only compared (Math.hypot of four terms cost more than the forward solve it follows).
  return dRe * dRe + dIm * dIm + dx * dx + dy * dy;
}

/** Indices of the nearest and second nearest roots of `buffer` and the ratio of their distances, into one scratch record. */
const nearest = { best: -1, second: -1, ratio: Infinity, distance: Infinity };
function nearestTwo(re: number, im: number, x: number, y: number, scale: number): typeof nearest {
  let best = -1, second = -1, bestD = Infinity, secondD = Infinity;
  for (let k = 0; k < 6; k++) {
    const d = rootDistance(k, re, im, x, y, scale);
    if (d < bestD) {
      second = best;
      secondD = bestD;
      best = k;
      bestD = d;
    } else if (d < secondD) {
      second = k;
      secondD = d;
    }
  }
  nearest.best = best;
  nearest.second = second;
  nearest.ratio = secondD > 0 ? Math.sqrt(bestD / secondD) : Infinity;
  nearest.distance = Math.sqrt(bestD);
  return nearest;
}

function stateOf(k: number, theta: Joints, previous: PathFollowState | null): PathFollowState {
  const real = buffer[k * FORWARD_STRIDE + FORWARD_FIELDS.real] === 1;
  const re = field(k, FORWARD_FIELDS.phiRe), x = field(k, FORWARD_FIELDS.x), y = field(k, FORWARD_FIELDS.y);
  return { theta, re, im: real ? 0 : field(k, FORWARD_FIELDS.phiIm), x, y, real, lastReal: real || !previous ? null : lastRealOf(previous) };
}

/** Of two roots that just met and parted: Im φ > 0 if they turned complex, else the one nearer the last real pose. */
function choosePast(a: number, b: number, lastReal: Pose | null, scale: number): number {
  const realA = buffer[a * FORWARD_STRIDE + FORWARD_FIELDS.real] === 1, realB = buffer[b * FORWARD_STRIDE + FORWARD_FIELDS.real] === 1;
  if (!(realA && realB) || !lastReal) return field(a, FORWARD_FIELDS.phiIm) >= field(b, FORWARD_FIELDS.phiIm) ? a : b;
  const da = rootDistance(a, lastReal.phi, 0, lastReal.x, lastReal.y, scale);
  const db = rootDistance(b, lastReal.phi, 0, lastReal.x, lastReal.y, scale);
  return da <= db ? a : b;
}

/** Follows `state` along the straight joint segment to `to`; null when the forward problem degenerates on the way. */
export function followJointSegment(forward: JointForward, state: PathFollowState, to: Joints, scale: number, unit = 1): PathFollowState | null {
  const maxStep = MAX_STEP * unit, minStep = MIN_STEP * unit, jump = JUMP * unit;
  const [s1, s2, s3] = state.theta;
  const d1 = to[0] - s1, d2 = to[1] - s2, d3 = to[2] - s3;
  const length = Math.max(Math.abs(d1), Math.abs(d2), Math.abs(d3));
  let current = state;
  let done = 0;
  let h = length > 0 ? Math.min(1, maxStep / length) : 1;
  let rateRe = 0, rateIm = 0, rateX = 0, rateY = 0;
  while (done < 1) {
    const next = Math.min(1, done + h);
    const theta: Joints = next === 1 ? to : [s1 + next * d1, s2 + next * d2, s3 + next * d3];
    if (forward(theta[0], theta[1], theta[2], buffer) === 0) return null;
    const ds = (next - done) * length;
    const { best, ratio } = nearestTwo(current.re + rateRe * ds, current.im + rateIm * ds, current.x + rateX * ds, current.y + rateY * ds, scale);
    let chosen = -1;
    if ((ratio <= 0.25 && nearest.distance <= MAX_MOVE) || length === 0) chosen = best;
    else if (h * length < minStep) {
      // Ambiguous however small the step: step JUMP past the double root (not past `to`) and choose by the rule above.
      const past = Math.min(1, done + jump / length);
      const theta2: Joints = past === 1 ? to : [s1 + past * d1, s2 + past * d2, s3 + past * d3];
      if (forward(theta2[0], theta2[1], theta2[2], buffer) === 0) return null;
      const pair = nearestTwo(current.re, current.im, current.x, current.y, scale);
      current = stateOf(choosePast(pair.best, pair.second, lastRealOf(current), scale), theta2, current);
      done = past;
      rateRe = rateIm = rateX = rateY = 0;
      h = Math.min(1, maxStep / length);
      continue;
    }
    if (chosen < 0) {
      h *= 0.5;
      continue;
    }
    const nextState = stateOf(chosen, theta, current);
    if (ds > 0) {
      rateRe = wrapAngle(nextState.re - current.re) / ds;
      rateIm = (nextState.im - current.im) / ds;
      rateX = (nextState.x - current.x) / ds;
      rateY = (nextState.y - current.y) / ds;
    }
    current = nextState;
    done = next;
    h = Math.min(1, 2 * h, maxStep / Math.max(length, 1e-300));
  }
  return current;
}

/** The real root nearest φ0 at the joints q (by φ alone: its pose is not known yet), or null when the problem is degenerate. */
export function startFollowState(forward: JointForward, theta: Joints, phi0: number): PathFollowState | null {
  if (forward(theta[0], theta[1], theta[2], buffer) === 0) return null;
  let startIndex = -1;
  for (let k = 0, best = Infinity; k < 6; k++) {
    const real = buffer[k * FORWARD_STRIDE + FORWARD_FIELDS.real] === 1;
    // Real roots first: a complex root counts only when there is no real one.
    const d = Math.hypot(wrapAngle(field(k, FORWARD_FIELDS.phiRe) - phi0), field(k, FORWARD_FIELDS.phiIm)) + (real ? 0 : 1e6);
    if (d < best) {
      best = d;
      startIndex = k;
    }
  }
  return startIndex < 0 ? null : stateOf(startIndex, theta, null);
}

