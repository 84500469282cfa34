// A joint-space slice (real-solution counts, singular curves, cusps) as a task that runs a few milliseconds at a time and keeps its state in between, for pages where no worker can run it (issue 11 §6); one task for every robot's slice.
import { sliceCuspSteps, type SliceCusp } from './sliceCusps';
import { JOINT_SEED_SIDE, runSliceSteps, sliceCurveSteps, sliceGridSteps, type SliceSteps } from './sliceCurves';
import type { SliceProblem } from './sliceProblem';

/** What the slice is made of, in normalised coordinates: counts at the centres of the JOINT_SEED_SIDE² grid, curves in (u, v), cusps. */
export type SliceResult = { n: number; counts: Uint8Array; curves: [number, number][][]; cusps: SliceCusp[] };

/**
 * Works on the slice until it is done or `stop()` returns true; `stop` is asked after every step, and a step is a few
 * nodes of the count grid, one Newton-corrected vertex of a curve, one seed or one cusp solve (well under a
 * millisecond once the code is compiled). Returns the slice once done, else null (call again later).
 */
export type SliceTask<T> = { run: (stop: () => boolean) => T | null; readonly done: boolean };

function* sliceSteps(problem: SliceProblem): SliceSteps<SliceResult> {
  const n = JOINT_SEED_SIDE;
  const grid = yield* sliceGridSteps(problem, n);
  const counts = grid.counts.slice();
  // Both find the grid solved above (or solve it again, a few nodes a step, if another slice replaced it during a pause).
  const curves = yield* sliceCurveSteps(problem);
  const cusps = yield* sliceCuspSteps(problem);
  return { n, counts, curves, cusps };
}

/** The slice as a resumable task, its result mapped by `finish` (a robot's coordinates) once done. */
export function sliceTask<T>(problem: SliceProblem, finish: (slice: SliceResult) => T): SliceTask<T> {
  const steps = sliceSteps(problem);
  let result: T | null = null;
  return {
    run: (stop) => {
      if (result !== null) return result;
      const r = runSliceSteps(steps, problem, stop);
      if (r.done) result = finish(r.value);
      return result;
    },
    get done() {
      return result !== null;
    },
  };
}
