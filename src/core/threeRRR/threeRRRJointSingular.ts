// 3RRR joint-space singular curves at fixed θ3: where two real forward solutions meet, traced as curves of double roots in (θ1, θ2, φ) by the shared slice tracer (sliceCurves.ts) on the 3RRR's torus of crank angles (DESIGN.md §3).
import { JOINT_SEED_SIDE, runSliceSteps, runSliceToEnd, sliceBranchSteps, sliceBranchesUnchecked, sliceCurveSteps, sliceGridSteps, type SliceBranch, type SliceSteps } from '../sliceCurves';
import type { RealCountGrid } from '../sliceCountGrid';
import { threeRRRSliceProblem } from './threeRRRSliceProblem';
import { assertThreeRRRGeometry, type ThreeRRRGeometry } from './threeRRR';
import { assertFinite } from '../validate';

export { JOINT_SEED_SIDE };

/** One traced curve of double roots: unwrapped vertices (θ1, θ2, φ) interleaved, and ∂²f/∂φ² over max |f| at each. */
export type ThreeRRRJointBranch = SliceBranch;

/** A paused computation of the slice modules: `yield` marks the pauses, the return value is the result. */
export type JointSteps<T> = SliceSteps<T>;

/**
 * Resumes `steps` on the slice (g, θ3) until it returns, or until `stop()` says so (asked after each step): the
 * module's slice is set before every step, so another slice computed during a pause cannot disturb this one. The result
 * when it returned, else undefined.
 */
export function runJointSteps<T>(steps: JointSteps<T>, g: ThreeRRRGeometry, theta3: number, stop: () => boolean = () => false): { done: true; value: T } | { done: false } {
  return runSliceSteps(steps, threeRRRSliceProblem(g, theta3), stop);
}

/** The slice's n² real-count grid (memoised), solved a few nodes a step when it is not known yet. */
export function realCountGridSteps(g: ThreeRRRGeometry, theta3: number, n: number): JointSteps<RealCountGrid> {
  return sliceGridSteps(threeRRRSliceProblem({ ...g }, theta3), n);
}

/**
 * The steps of tracing the slice's curves of double roots (see threeRRRJointBranchesUnchecked): the seed grid a few nodes
 * at a time (unless it is already solved), then every seed and every traced vertex a step. Run with runJointSteps.
 */
export function threeRRRJointBranchSteps(g: ThreeRRRGeometry, theta3: number): JointSteps<ThreeRRRJointBranch[]> {
  return sliceBranchSteps(threeRRRSliceProblem({ ...g }, theta3));
}

/**
 * The traced curves of double roots of the slice (shared, do not modify): every curve of the torus that crosses an
 * edge of the 128² seed grid or comes near enough to a node for its roots to show it. Inputs are not validated here.
 */
export function threeRRRJointBranchesUnchecked(g: ThreeRRRGeometry, theta3: number): ThreeRRRJointBranch[] {
  return sliceBranchesUnchecked(threeRRRSliceProblem(g, theta3));
}

/** The curves of double roots of the slice in (θ1, θ2, φ), unwrapped, for views and tests that need the merged root φ too. */
export function threeRRRJointSingularBranches(g: ThreeRRRGeometry, theta3: number): ThreeRRRJointBranch[] {
  assertThreeRRRGeometry(g);
  assertFinite(theta3, 'theta3');
  return threeRRRJointBranchesUnchecked(g, theta3).map((b) => ({ points: b.points.slice(), curvature: b.curvature.slice(), closed: b.closed }));
}

/**
 * Joint-space singular curves of the 3RRR at fixed θ3: polylines in (θ1, θ2) ∈ [−π, π]² where two real forward
 * solutions meet (a double root φ of the closure), cut where they cross the square's edges (with an on-curve vertex on
 * both edges). Every vertex has some φ with |f|, |∂f/∂φ| ≤ 1e-11·max over φ of |f|; neighbouring vertices are at most
 * 0.75° apart. A closed curve inside the square is returned with its first vertex repeated at its end. [] when no two
 * real solutions meet anywhere in the slice. RangeError for a bad geometry or a non-finite θ3.
 */
export function threeRRRJointSingularCurves(g: ThreeRRRGeometry, theta3: number): [number, number][][] {
  assertThreeRRRGeometry(g);
  assertFinite(theta3, 'theta3');
  const problem = threeRRRSliceProblem(g, theta3);
  return runSliceToEnd(sliceCurveSteps(problem), problem);
}

/** The steps of threeRRRJointSingularCurves (inputs not validated): the branches, then their polylines a branch a step. */
export function threeRRRJointCurveSteps(g: ThreeRRRGeometry, theta3: number): JointSteps<[number, number][][]> {
  return sliceCurveSteps(threeRRRSliceProblem({ ...g }, theta3));
}
