// Random path cases for the path-tracking tests: both robots, both modes, each with its solver, its sampled path and an independent round-trip error.
import fc from 'fast-check';
import {
  FIVE_BAR_WORKING_MODES,
  THREE_RRR_WORKING_MODES,
  angleDiff,
  fiveBarForward,
  fiveBarForwardSolver,
  fiveBarInverseBranch,
  fiveBarInverseSolver,
  jointPathFunction,
  pathParameters,
  taskPathFunction,
  threeRRRForward,
  threeRRRForwardSolver,
  threeRRRInverseBranch,
  threeRRRInverseSolver,
  trackedPath,
  type FiveBarGeometry,
  type PathSample,
  type PathSolver,
  type Pose,
  type ThreeRRRGeometry,
  type TrackedPath,
} from '../../src/core';
import { geometryArb, uniformArb } from './fiveBar/fiveBarArbitraries';
import { reachableGeometryAndPose } from './threeRRR/threeRRRTestUtils';

export type PathCase = {
  label: string;
  /** A fresh solver for the case's path (the 3RRR forward one keeps state per sample). */
  solver: () => PathSolver;
  /** Whether a closed sample's solution is a solution of the other problem, as an error (0 when exact). */
  roundTripError: (sample: PathSample) => number;
  /** The geometry (for the event references). */
  geometry: FiveBarGeometry | ThreeRRRGeometry;
};

export const track = (c: PathCase, count: number): TrackedPath => trackedPath(c.solver(), pathParameters(count));

const maxAngleError = (a: readonly number[], b: readonly number[]): number => Math.max(...a.map((t, i) => Math.abs(angleDiff(t, b[i] as number))));
const poseError = (a: Pose, b: Pose): number => Math.max(Math.hypot(a.x - b.x, a.y - b.y), Math.abs(angleDiff(a.phi, b.phi)));

const point = uniformArb(-3, 3);
const modeIndex = (n: number): fc.Arbitrary<number> => fc.integer({ min: 0, max: n - 1 });

/** Five-bar inverse mode: a segment of P anywhere around the robot (it may leave and enter the workspace). */
export const fiveBarInverseCase: fc.Arbitrary<PathCase> = fc
  .record({ g: geometryArb, x0: point, y0: point, x1: point, y1: point, m: modeIndex(4) })
  .map(({ g, x0, y0, x1, y1, m }) => {
    const wm = FIVE_BAR_WORKING_MODES[m] ?? [1, 1];
    const path = taskPathFunction({ shape: { kind: 'segment', from: { x: x0, y: y0 }, to: { x: x1, y: y1 } } });
    return {
      label: 'five-bar inverse',
      geometry: g,
      solver: () => fiveBarInverseSolver(g, path, wm),
      roundTripError: (s) => {
        const p = s.pose;
        const positions = fiveBarForward(g, s.theta[0] as number, s.theta[1] as number);
        return Math.min(...positions.map((q) => Math.hypot(q.x - p.x, q.y - p.y)));
      },
    };
  });

/** Five-bar forward mode: a straight segment of (θ1, θ2) anywhere in joint space. */
export const fiveBarForwardCase: fc.Arbitrary<PathCase> = fc
  .record({ g: geometryArb, a: uniformArb(-3.2, 3.2), b: uniformArb(-3.2, 3.2), c: uniformArb(-3.2, 3.2), d: uniformArb(-3.2, 3.2), asm: fc.boolean() })
  .map(({ g, a, b, c, d, asm }) => {
    const path = jointPathFunction({ from: [a, b], to: [c, d] }, 2);
    return {
      label: 'five-bar forward',
      geometry: g,
      solver: () => fiveBarForwardSolver(g, path, asm ? 1 : -1),
      roundTripError: (s) => {
        const wm = s.workingModes ?? [1, 1];
        const back = fiveBarInverseBranch(g, s.pose, [wm[0] ?? 1, wm[1] ?? 1]);
        return back ? maxAngleError(back, s.theta) : Infinity;
      },
    };
  });

/** 3RRR inverse mode: G along a segment from a reachable pose, φ turning linearly. */
export const threeRRRInverseCase: fc.Arbitrary<PathCase> = fc
  .record({ start: reachableGeometryAndPose(), dx: uniformArb(-0.4, 0.4), dy: uniformArb(-0.4, 0.4), dphi: uniformArb(-0.8, 0.8), m: modeIndex(8) })
  .map(({ start: { g, pose }, dx, dy, dphi, m }) => {
    const wm = THREE_RRR_WORKING_MODES[m] ?? [1, 1, 1];
    const path = taskPathFunction({ shape: { kind: 'segment', from: pose, to: { x: pose.x + dx, y: pose.y + dy } }, phi: [pose.phi, pose.phi + dphi] });
    return {
      label: '3RRR inverse',
      geometry: g,
      solver: () => threeRRRInverseSolver(g, path, wm),
      roundTripError: (s) => {
        const theta = s.theta as [number, number, number];
        const pose = s.pose as Pose;
        return Math.min(...threeRRRForward(g, theta).filter((r) => r.real).map((r) => poseError(r.pose, pose)));
      },
    };
  });

/** 3RRR forward mode: the cranks along a segment from a real posture, θ3 moving too. */
export const threeRRRForwardCase: fc.Arbitrary<PathCase> = fc
  .record({ start: reachableGeometryAndPose(), d1: uniformArb(-0.6, 0.6), d2: uniformArb(-0.6, 0.6), d3: uniformArb(-0.6, 0.6), m: modeIndex(8) })
  .map(({ start: { g, pose }, d1, d2, d3, m }) => {
    const theta0 = threeRRRInverseBranch(g, pose, THREE_RRR_WORKING_MODES[m] ?? [1, 1, 1]) ?? [0, 0, 0];
    const path = jointPathFunction({ from: theta0, to: [theta0[0] + d1, theta0[1] + d2, theta0[2] + d3] }, 3);
    return {
      label: '3RRR forward',
      geometry: g,
      solver: () => threeRRRForwardSolver(g, path, pose.phi),
      roundTripError: (s) => {
        const wm = s.workingModes ?? [1, 1, 1];
        const back = threeRRRInverseBranch(g, s.pose as Pose, [wm[0] ?? 1, wm[1] ?? 1, wm[2] ?? 1]);
        return back ? maxAngleError(back, s.theta) : Infinity;
      },
    };
  });

export const ALL_CASES = [
  ['five-bar inverse', fiveBarInverseCase],
  ['five-bar forward', fiveBarForwardCase],
  ['3RRR inverse', threeRRRInverseCase],
  ['3RRR forward', threeRRRForwardCase],
] as const;
