// 3RRR path tracking (issue 13 §2): inverse mode keeps the working modes; forward mode follows one forward root by continuation (the shared joint-segment follower, pathFollow.ts), θ3 moving too.
import { threeRRRForwardInto } from './threeRRRForward';
import { followJointSegment, startFollowState, type JointForward, type PathFollowState } from '../pathFollow';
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
import { chainAngle } from '../chains';
import { jointPathFunction, pathParameters, taskPathFunction, type JointPath, type PathFunction, type TaskPath } from '../paths';
import { trackedPath, type PathMeasures, type PathSample, type PathSolver, type TrackedPath } from '../pathTracking';
import { assertFinite } from '../validate';
import { signOf, wrapAngle } from '../vec';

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

/**
 * Forward mode: θ = path(s); the followed root starts as the real root nearest φ0 (radians) and is continued from the
 * previous sample. Where it is complex, or the problem degenerates, the sample is open and holds the real parts.
 */
export function threeRRRForwardSolver(g: ThreeRRRGeometry, path: PathFunction, phi0: number): PathSolver {
  assertThreeRRRGeometry(g);
  assertFinite(phi0, 'phi0');
  const scale = Math.max(g.h, g.b1, g.b2, g.b3);
  const forward: JointForward = (t1, t2, t3, out) => threeRRRForwardInto(g, t1, t2, t3, out);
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
  const stateFrom = (p: PathSample): PathFollowState => ({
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
    let state: PathFollowState | null;
    if (start) state = followJointSegment(forward, start, theta, scale);
    else state = startFollowState(forward, theta, phi0);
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
