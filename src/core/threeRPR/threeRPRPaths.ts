// 3-RPR path tracking (issue 13 §2 for the third robot): inverse mode has one solution (no working modes); forward mode follows one forward root by continuation (the shared joint-segment follower, pathFollow.ts), ρ3 moving too. Samples and events as for the other robots (pathTracking.ts).
//
// What the events mean for a prismatic leg: `exit` / `entry` where the posture stops / starts being reachable, which
// for this robot is where a leg reaches an end of its stroke (rmin or rmax: the workspace boundary, a range limit of
// the actuator) or, in forward mode, where the followed root meets another and turns complex; `type2` where det A
// changes sign (the leg lines concurrent). The only kinematic type-1 of a prismatic leg is ρi = 0 (Bi on Ai): its
// measure type1[i] = ρi/L touches 0 there but never changes sign, so paths report no `type1` events for this robot.
import { followJointSegment, startFollowState, type JointForward, type PathFollowState } from '../pathFollow';
import { jointPathFunction, pathParameters, taskPathFunction, type JointPath, type PathFunction, type TaskPath } from '../paths';
import { trackedPath, type PathMeasures, type PathSample, type PathSolver, type TrackedPath } from '../pathTracking';
import { ADJUGATE_LENGTH, kappaOfAdjugate } from '../planarJacobian3';
import { assertFinite } from '../validate';
import { wrapAngle } from '../vec';
import { assertLengths, assertThreeRPRGeometry, assertThreeRPRPose, threeRPRDesignSize, threeRPRInStroke, threeRPRShape, type ThreeRPRGeometry } from './threeRPR';
import { threeRPRForwardInto } from './threeRPRForward';
import { THREE_RPR_ROWS_LENGTH, threeRPRAdjugateOfRows, threeRPRRowsInto } from './threeRPRJacobian';
import type { Pose } from '../legsTriangleForward';

const rows = new Float64Array(THREE_RPR_ROWS_LENGTH);
const adjugate = new Float64Array(ADJUGATE_LENGTH);

/** Measures of a posture from its pose (the legs' directions), not validated: type1 = ρi/L, type2 = det A/L, 1/κ. */
function measuresOf(g: ThreeRPRGeometry, cb: number, sb: number, L: number, pose: Pose): PathMeasures {
  threeRPRRowsInto(g, cb, sb, pose.x, pose.y, pose.phi, rows);
  threeRPRAdjugateOfRows(rows, adjugate);
  return {
    type1: [(rows[9] as number) / L, (rows[10] as number) / L, (rows[11] as number) / L],
    type2: (adjugate[9] as number) / L,
    inverseKappa: 1 / kappaOfAdjugate(adjugate, L),
  };
}

/**
 * The type1 and type2 measures of threeRPRJacobians and 1/threeRPRConditionNumber (L the circumradius) of a posture, in
 * one pass: type1[i] = ρi/L (0 only with a leg of length 0), type2 = det A with unit leg directions over L.
 */
export function threeRPRPathMeasures(g: ThreeRPRGeometry, rho: readonly [number, number, number], pose: Pose): PathMeasures {
  assertThreeRPRGeometry(g);
  assertLengths(rho);
  assertThreeRPRPose(pose);
  const shape = threeRPRShape(g);
  return measuresOf(g, shape.at1.x, shape.at1.y, shape.circumradius, pose);
}

/**
 * Inverse mode: pose = path(s) (x, y, φ of B1); the legs are its one inverse solution. The posture is reachable when
 * every leg is within the stroke; out of it the sample keeps the (out-of-stroke) lengths, for the drawing.
 */
export function threeRPRInverseSolver(g: ThreeRPRGeometry, path: PathFunction): PathSolver {
  assertThreeRPRGeometry(g);
  const shape = threeRPRShape(g);
  const cb = shape.at1.x, sb = shape.at1.y, L = shape.circumradius;
  return (s) => {
    const [x = 0, y = 0, phi = 0] = path(s);
    assertFinite(x, 'x');
    assertFinite(y, 'y');
    assertFinite(phi, 'phi');
    const pose = { x, y, phi };
    const m = measuresOf(g, cb, sb, L, pose);
    const rho: [number, number, number] = [rows[9] as number, rows[10] as number, rows[11] as number];
    const reachable = threeRPRInStroke(g, rho);
    return { s, pose, theta: rho, reachable, assemblyMode: null, workingModes: null, phiIm: 0, measures: reachable ? m : null };
  };
}

/**
 * Forward mode: ρ = path(s); the followed root starts as the real root nearest φ0 (radians) and is continued from the
 * previous sample. The sample is reachable when the root is real and every leg within the stroke; where the root is
 * complex it holds the real parts. The legs are taken as given (forward kinematics ignores the stroke).
 */
export function threeRPRForwardSolver(g: ThreeRPRGeometry, path: PathFunction, phi0: number): PathSolver {
  assertThreeRPRGeometry(g);
  assertFinite(phi0, 'phi0');
  const shape = threeRPRShape(g);
  const cb = shape.at1.x, sb = shape.at1.y, L = shape.circumradius;
  const scale = threeRPRDesignSize(g);
  // Steps of the follower: its 0.25° of a radian-scaled joint is 0.25° of the stroke over 2π here (threeRPRSliceScale).
  const unit = (g.rmax - g.rmin) / (2 * Math.PI);
  const forward: JointForward = (r1, r2, r3, out) => threeRPRForwardInto(g, r1, r2, r3, out);
  const lengthsAt = (s: number): [number, number, number] => {
    const [a = 0, b = 0, c = 0] = path(s);
    const rho: [number, number, number] = [a, b, c];
    assertLengths(rho);
    return rho;
  };
  // The follower's own state behind each sample it made (the sample's `reachable` also says whether a leg left the stroke).
  const states = new Map<PathSample, PathFollowState>();
  let lastS = Number.NaN, lastLengths: [number, number, number] = [0, 0, 0];
  const cachedLengths = (s: number): [number, number, number] => {
    if (s !== lastS) {
      lastLengths = lengthsAt(s);
      lastS = s;
    }
    return lastLengths;
  };
  return (s, from) => {
    const start = from ? (states.get(from) ?? null) : null;
    const rho = cachedLengths(s);
    const state = start ? followJointSegment(forward, start, rho, scale, unit) : startFollowState(forward, rho, phi0);
    if (!state) {
      return { s, pose: from?.pose ?? { x: 0, y: 0, phi: phi0 }, theta: rho, reachable: false, assemblyMode: null, workingModes: null, phiIm: 0, measures: null };
    }
    const pose = { x: state.x, y: state.y, phi: wrapAngle(state.re) };
    const reachable = state.real && threeRPRInStroke(g, rho);
    const sample: PathSample = {
      s,
      pose,
      theta: rho,
      reachable,
      assemblyMode: null,
      workingModes: null,
      phiIm: state.im,
      measures: reachable ? measuresOf(g, cb, sb, L, pose) : null,
    };
    states.set(sample, state);
    return sample;
  };
}

/** B1, φ along `path`, sampled at `count` evenly spaced s (RangeError for a bad path or count). */
export function threeRPRInversePath(g: ThreeRPRGeometry, path: TaskPath, count: number): TrackedPath {
  return trackedPath(threeRPRInverseSolver(g, taskPathFunction(path)), pathParameters(count));
}

/** The legs along the joint segment `path` (ρ1, ρ2, ρ3), following the real root nearest φ0, at `count` evenly spaced s. */
export function threeRPRForwardPath(g: ThreeRPRGeometry, path: JointPath, phi0: number, count: number): TrackedPath {
  for (const end of ['from', 'to'] as const) {
    if (path[end].length !== 3) throw new RangeError(`path.${end} must hold 3 leg lengths (got ${path[end].length})`);
    path[end].forEach((r, i) => {
      assertFinite(r, `path.${end}[${i}]`);
      if (!(r >= 0)) throw new RangeError(`path.${end}[${i}] must be a length ≥ 0 (got ${r})`);
    });
  }
  return trackedPath(threeRPRForwardSolver(g, jointPathFunction(path, 3), phi0), pathParameters(count));
}
