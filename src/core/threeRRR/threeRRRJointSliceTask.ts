// The 3RRR joint-space slice (real-solution counts, singular curves, cusps) as a task that runs a few milliseconds at a time and keeps its state in between, for pages where no worker can run it (issue 11 §6): the shared slice task (sliceTask.ts) on the 3RRR's slice; run to its end it gives exactly threeRRRRealCountGrid, threeRRRJointSingularCurves and threeRRRCusps.
import { sliceTask } from '../sliceTask';
import { threeRRRCuspOf, type ThreeRRRCusp } from './threeRRRCusps';
import { threeRRRSliceProblem } from './threeRRRSliceProblem';
import { assertThreeRRRGeometry, type ThreeRRRGeometry } from './threeRRR';
import { assertFinite } from '../validate';

/** What the slice is made of: counts at the centres of the JOINT_SEED_SIDE² grid (threeRRRRealCountGrid's layout), curves, cusps. */
export type ThreeRRRJointSlice = { n: number; counts: Uint8Array; curves: [number, number][][]; cusps: ThreeRRRCusp[] };

export type ThreeRRRJointSliceTask = {
  /**
   * Works on the slice until it is done or `stop()` returns true; `stop` is asked after every step, and a step is a
   * few nodes of the count grid, one Newton-corrected vertex of a curve, one seed or one cusp solve (well under a
   * millisecond once the code is compiled). Returns the slice once done, else null (call again later).
   */
  run: (stop: () => boolean) => ThreeRRRJointSlice | null;
  readonly done: boolean;
};

/**
 * The slice of the 3RRR at θ3 (geometry copied now), to be computed by calls of `run` between frames. RangeError for a
 * bad geometry or a non-finite θ3, as the one-shot functions.
 */
export function threeRRRJointSliceTask(geometry: ThreeRRRGeometry, theta3: number): ThreeRRRJointSliceTask {
  assertThreeRRRGeometry(geometry);
  assertFinite(theta3, 'theta3');
  return sliceTask(threeRRRSliceProblem({ ...geometry }, theta3), (s) => ({ n: s.n, counts: s.counts, curves: s.curves, cusps: s.cusps.map(threeRRRCuspOf) }));
}
