// 3RRR path tracking (issue 13 §2): inverse mode keeps the working modes; forward mode follows one forward root by continuation, with the step rule of threeRRRFollowRoot, θ3 moving too.
//
// Forward following: each step solves the forward problem afresh and takes the root nearest the prediction (the last
// root plus its last change) in the complex φ plane and in G; a step is taken only when that choice is unambiguous
// (nearest at most a quarter as far as the second nearest) and otherwise halved, as threeRRRFollowRoot does. Where it
// cannot be made unambiguous the followed root has met another at a double root (a singular curve of the slice): the
// path steps JUMP past it and takes, of the two roots that met, the one with Im φ > 0 when they turned complex (the
// tracked posture has left the workspace), or the one nearer the last real posture when they turned real (it comes
// back). Both choices depend on where the double root is, not on the sampling, so a finer path reaches the same root.
import { FORWARD_FIELDS, FORWARD_STRIDE, threeRRRForwardInto } from './threeRRRForward';
import { ADJUGATE_LENGTH, CHAIN_VECTORS_LENGTH, loadChainVector, threeRRRAdjugateColumns, threeRRRKappaOf } from './threeRRRConditioning';
import {
  assertAngles,
  assertPose,
  assertThreeRRRGeometry,
  platformRadius,
  threeRRRInternal,
  threeRRRInverseBranch,
  type Pose,
  type ThreeRRRGeometry,
  type ThreeRRRWorkingModes,
} from './threeRRR';
import { chainAngle } from './fiveBar';
import { jointPathFunction, pathParameters, taskPathFunction, type JointPath, type PathFunction, type TaskPath } from './paths';
import { trackedPath, type PathMeasures, type PathSample, type PathSolver, type TrackedPath } from './pathTracking';
import { assertFinite } from './validate';
import { signOf, wrapAngle } from './vec';

type Angles = readonly [number, number, number];

const chainVectors = new Float64Array(CHAIN_VECTORS_LENGTH);
const adjugate = new Float64Array(ADJUGATE_LENGTH);

/**
 * The type1 and type2 measures of threeRRRJacobians and 1/threeRRRConditionNumber, bit for bit (the same operations on
 * the same chain vectors), from one pass over the chains: a path evaluates them at every sample and bisection step.
 */
export function threeRRRPathMeasures(g: ThreeRRRGeometry, theta: Angles, pose: Pose): PathMeasures {
  assertThreeRRRGeometry(g);
  assertAngles(theta);
  assertPose(pose);
  const r = platformRadius(g);
  const { D, E, F } = threeRRRInternal.elbows(g, theta[0], theta[1], theta[2]);
  const { A, B, C } = threeRRRInternal.vertices(pose.x, pose.y, Math.cos(pose.phi), Math.sin(pose.phi), r);
  loadChainVector(chainVectors, 0, 0, 0, D, A, pose);
  loadChainVector(chainVectors, 1, g.Qx, 0, E, B, pose);
  loadChainVector(chainVectors, 2, g.Rx, g.Ry, F, C, pose);
  threeRRRAdjugateColumns(chainVectors, adjugate);
  const v = chainVectors, adj = adjugate;
  // Rows (wi, cross(ρi, wi)) of A; det A with det3's operations, as threeRRRJacobians computes it (adj[9] is the same
  // value by another sum), written out so no matrix is built per sample.
  const a = v[2] as number, b = v[3] as number, c = adj[13] as number;
  const d = v[8] as number, e = v[9] as number, f = adj[14] as number;
  const gx = v[14] as number, h = v[15] as number, i = adj[15] as number;
  const detA = a * (e * i - f * h) - b * (d * i - f * gx) + c * (d * h - e * gx);
  const n1 = Math.hypot(v[2] as number, v[3] as number), n2 = Math.hypot(v[8] as number, v[9] as number), n3 = Math.hypot(v[14] as number, v[15] as number);
  const scale = n1 * n2 * n3 * r;
  const ratio = (b: number, n: number): number => (n > 0 ? b / n : 0);
  return {
    type1: [ratio(adj[10] as number, g.a1 * n1), ratio(adj[11] as number, g.a2 * n2), ratio(adj[12] as number, g.a3 * n3)],
    type2: scale > 0 ? detA / scale : 0,
    inverseKappa: 1 / threeRRRKappaOf(adj, r),
  };
}

const measures = threeRRRPathMeasures;

function assertModes(workingModes: ThreeRRRWorkingModes): void {
  // Typed ±1, but a caller in plain JavaScript or a cast can pass anything: checked like every other input.
  (workingModes as readonly number[]).forEach((w, i) => {
    if (w !== 1 && w !== -1) throw new RangeError(`workingModes[${i}] must be +1 or -1 (got ${String(w)})`);
  });
}

/** Inverse mode: pose = path(s) (x, y, φ), every chain in `workingModes`; a chain out of reach keeps its last angle. */
export function threeRRRInverseSolver(g: ThreeRRRGeometry, path: PathFunction, workingModes: ThreeRRRWorkingModes): PathSolver {
  assertThreeRRRGeometry(g);
  assertModes(workingModes);
  const base = [{ x: 0, y: 0 }, { x: g.Qx, y: 0 }, { x: g.Rx, y: g.Ry }] as const;
  const cranks = [g.a1, g.a2, g.a3] as const, distals = [g.b1, g.b2, g.b3] as const;
  const r = g.h / Math.sqrt(3);
  // Vertex offsets from G over r at φ = 0: A at 7π/6, B at −π/6, C at π/2 (DESIGN.md §1).
  const offsets = [(7 * Math.PI) / 6, -Math.PI / 6, Math.PI / 2] as const;
  return (s, from) => {
    const [x = 0, y = 0, phi = 0] = path(s);
    assertFinite(x, 'x');
    assertFinite(y, 'y');
    assertFinite(phi, 'phi');
    const pose = { x, y, phi };
    const solved = threeRRRInverseBranch(g, pose, workingModes);
    let theta: Angles;
    if (solved) theta = solved;
    else {
      // Which chains still reach, each alone, so the drawing keeps the others moving (as threeRRRInversePosture).
      const each = [0, 1, 2].map((i) => {
        const v = { x: x + r * Math.cos(phi + (offsets[i] as number)), y: y + r * Math.sin(phi + (offsets[i] as number)) };
        return chainAngle(base[i] as { x: number; y: number }, cranks[i] as number, v, distals[i] as number, workingModes[i] as 1 | -1) ?? from?.theta[i] ?? 0;
      });
      theta = [each[0] ?? 0, each[1] ?? 0, each[2] ?? 0];
    }
    return {
      s,
      pose,
      theta,
      reachable: solved !== null,
      assemblyMode: null,
      workingModes,
      phiIm: 0,
      measures: solved ? measures(g, solved, pose) : null,
    };
  };
}

/** Largest step of any crank angle between forward solves (radians), as threeRRRFollowRoot. */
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
type FollowState = { theta: Angles; re: number; im: number; x: number; y: number; real: boolean; lastReal: Pose | null };

/** The last real pose of a followed root: its own when real. */
const lastRealOf = (state: FollowState): Pose | null => (state.real ? { x: state.x, y: state.y, phi: state.re } : state.lastReal);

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

function stateOf(k: number, theta: Angles, previous: FollowState | null): FollowState {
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
function follow(g: ThreeRRRGeometry, state: FollowState, to: Angles, scale: number): FollowState | null {
  const [s1, s2, s3] = state.theta;
  const d1 = to[0] - s1, d2 = to[1] - s2, d3 = to[2] - s3;
  const length = Math.max(Math.abs(d1), Math.abs(d2), Math.abs(d3));
  let current = state;
  let done = 0;
  let h = length > 0 ? Math.min(1, MAX_STEP / length) : 1;
  let rateRe = 0, rateIm = 0, rateX = 0, rateY = 0;
  while (done < 1) {
    const next = Math.min(1, done + h);
    const theta: Angles = next === 1 ? to : [s1 + next * d1, s2 + next * d2, s3 + next * d3];
    if (threeRRRForwardInto(g, theta[0], theta[1], theta[2], buffer) === 0) return null;
    const ds = (next - done) * length;
    const { best, ratio } = nearestTwo(current.re + rateRe * ds, current.im + rateIm * ds, current.x + rateX * ds, current.y + rateY * ds, scale);
    let chosen = -1;
    if ((ratio <= 0.25 && nearest.distance <= MAX_MOVE) || length === 0) chosen = best;
    else if (h * length < MIN_STEP) {
      // Ambiguous however small the step: step JUMP past the double root (not past `to`) and choose by the rule above.
      const past = Math.min(1, done + JUMP / length);
      const theta2: Angles = past === 1 ? to : [s1 + past * d1, s2 + past * d2, s3 + past * d3];
      if (threeRRRForwardInto(g, theta2[0], theta2[1], theta2[2], buffer) === 0) return null;
      const pair = nearestTwo(current.re, current.im, current.x, current.y, scale);
      current = stateOf(choosePast(pair.best, pair.second, lastRealOf(current), scale), theta2, current);
      done = past;
      rateRe = rateIm = rateX = rateY = 0;
      h = Math.min(1, MAX_STEP / length);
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
    h = Math.min(1, 2 * h, MAX_STEP / Math.max(length, 1e-300));
  }
  return current;
}

/** The real root nearest φ0 at θ (by φ alone: its pose is not known yet), or null when the problem is degenerate. */
function startState(theta: Angles, phi0: number): FollowState | null {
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

/**
 * Forward mode: θ = path(s); the followed root starts as the real root nearest φ0 (radians) and is continued from the
 * previous sample. Where it is complex, or the problem degenerates, the sample is open and holds the real parts.
 */
export function threeRRRForwardSolver(g: ThreeRRRGeometry, path: PathFunction, phi0: number): PathSolver {
  assertThreeRRRGeometry(g);
  assertFinite(phi0, 'phi0');
  const scale = Math.max(g.h, g.b1, g.b2, g.b3);
  const anglesAt = (s: number): Angles => {
    const [a = 0, b = 0, c = 0] = path(s);
    assertFinite(a, 'theta1');
    assertFinite(b, 'theta2');
    assertFinite(c, 'theta3');
    return [a, b, c];
  };
  // The follower restarts from a sample's own record (its path angles, φ, G); only an open sample's last real pose
  // is not in it, so it is kept here (a Map, not a WeakMap: ephemeron tables cost the garbage collector dearly).
  const lastReal = new Map<PathSample, Pose | null>();
  // The last target's angles: the next sample usually continues from it, so the path is not evaluated twice.
  let lastS = Number.NaN, lastAngles: Angles = [0, 0, 0];
  const cachedAngles = (s: number): Angles => {
    if (s !== lastS) {
      lastAngles = anglesAt(s);
      lastS = s;
    }
    return lastAngles;
  };
  const stateFrom = (p: PathSample): FollowState => ({
    theta: cachedAngles(p.s),
    re: p.pose.phi ?? 0,
    im: p.phiIm,
    x: p.pose.x,
    y: p.pose.y,
    real: p.reachable,
    lastReal: p.reachable ? null : lastReal.get(p) ?? null,
  });
  return (s, from) => {
    const start = from ? stateFrom(from) : null;
    const theta = cachedAngles(s);
    let state: FollowState | null;
    if (start) state = follow(g, start, theta, scale);
    else state = threeRRRForwardInto(g, theta[0], theta[1], theta[2], buffer) === 0 ? null : startState(theta, phi0);
    const wrapped: Angles = [wrapAngle(theta[0]), wrapAngle(theta[1]), wrapAngle(theta[2])];
    if (!state) {
      // Degenerate: nothing to follow; the drawing keeps the last pose.
      return { s, pose: from?.pose ?? { x: 0, y: 0, phi: phi0 }, theta: wrapped, reachable: false, assemblyMode: null, workingModes: null, phiIm: 0, measures: null };
    }
    const pose = { x: state.x, y: state.y, phi: wrapAngle(state.re) };
    const m = state.real ? measures(g, wrapped, pose) : null;
    const sample: PathSample = {
      s,
      pose,
      theta: wrapped,
      reachable: state.real,
      assemblyMode: null,
      // type1[i] is cross(Di − Oi, Vi − Di) over a positive length: its sign is chain i's working mode (threeRRRWorkingModes).
      workingModes: m ? [signOf(m.type1[0] as number), signOf(m.type1[1] as number), signOf(m.type1[2] as number)] : null,
      phiIm: state.im,
      measures: m,
    };
    if (!state.real) lastReal.set(sample, state.lastReal);
    return sample;
  };
}

/** G, φ along `path` in `workingModes`, sampled at `count` evenly spaced s (RangeError for a bad path, modes or count). */
export function threeRRRInversePath(g: ThreeRRRGeometry, path: TaskPath, workingModes: ThreeRRRWorkingModes, count: number): TrackedPath {
  return trackedPath(threeRRRInverseSolver(g, taskPathFunction(path), workingModes), pathParameters(count));
}

/** The cranks along the joint segment `path` (θ1, θ2, θ3), following the real root nearest φ0, at `count` evenly spaced s. */
export function threeRRRForwardPath(g: ThreeRRRGeometry, path: JointPath, phi0: number, count: number): TrackedPath {
  return trackedPath(threeRRRForwardSolver(g, jointPathFunction(path, 3), phi0), pathParameters(count));
}
