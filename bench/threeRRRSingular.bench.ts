// Vitest benchmarks for the 3RRR singularities: type-2 curves after a φ change, and the joint-space slice (region counts, curves, cusps) after a θ3 change, also as the lab's slice worker computes it.
//
// Each iteration moves φ or θ3 a little, so every call misses the one-entry memos and does the whole computation, as
// after a drag step. Targets (issue 11 §6): task curves ≤ 2 ms; the slice with regions and cusps ≤ 60 ms.
import { bench, describe } from 'vitest';
import cases from '../tests/fixtures/singular-cases.json';
import { threeRRRCusps, threeRRRJointSingularCurves, threeRRRJointSliceTask, threeRRRRealCountGrid, stepBudget, threeRRRTaskSingularCurves, type Sign, type ThreeRRRJointSliceTask } from '../src/core';
import { boxWindow, computeSlice, countWindowNodes } from '../src/lazy/legsTriangleSlice';
import { THREE_RRR_SLICE } from '../src/robots/threeRRR/lazy/threeRRRSliceRobot';

let sink = 0;

for (const c of cases) {
  const wm = c.task.workingModes as [Sign, Sign, Sign];
  let phi = c.task.phi;
  describe(`3RRR type-2 curves, design "${c.name}" (target ≤ 2 ms per call)`, () => {
    bench('threeRRRTaskSingularCurves after a φ change', () => {
      phi = phi > c.task.phi + 0.05 ? c.task.phi - 0.05 : phi + 1e-3;
      sink += threeRRRTaskSingularCurves(c.geometry, phi, wm).length;
    });
  });
  let theta3 = c.joint.theta3;
  describe(`3RRR joint-space slice, design "${c.name}" (target ≤ 60 ms per slice)`, () => {
    bench(
      'threeRRRRealCountGrid 128² + threeRRRJointSingularCurves + threeRRRCusps after a θ3 change',
      () => {
        theta3 = theta3 > c.joint.theta3 + 0.05 ? c.joint.theta3 - 0.05 : theta3 + 1e-3;
        sink += threeRRRRealCountGrid(c.geometry, theta3, 128).length;
        sink += threeRRRJointSingularCurves(c.geometry, theta3).length;
        sink += threeRRRCusps(c.geometry, theta3).length;
      },
      { iterations: 20, warmupIterations: 3 },
    );
    // What the lab's slice worker does per request (the shared slice part on the 3RRR's adapter): the coarse 32² picture, then the slice.
    const coarse = new Uint8Array(32 * 32);
    let partTheta3 = c.joint.theta3;
    bench(
      'the slice part’s worker job (32² coarse counts, then computeSlice) after a θ3 change',
      () => {
        partTheta3 = partTheta3 > c.joint.theta3 + 0.05 ? c.joint.theta3 - 0.05 : partTheta3 + 1e-3;
        countWindowNodes(THREE_RRR_SLICE, c.geometry, partTheta3, boxWindow(THREE_RRR_SLICE.box(c.geometry), 32), coarse, 0, coarse.length);
        sink += computeSlice(THREE_RRR_SLICE, c.geometry, partTheta3).cusps.length + (coarse[0] ?? 0);
      },
      { iterations: 20, warmupIterations: 3 },
    );
  });
  // Where no worker can run (a sandboxed frame), the page runs the same slice a few ms per frame: each iteration here is
  // one such run with the page's stop rule (slicePart: stepBudget(3.5), which stops before a step as long as the longest
  // one seen would pass 3.5 ms, 0.5 ms kept for the frame), a new slice started whenever one is done. Its max is the longest a frame waits for the
  // slice (target ≤ 4 ms).
  let task: ThreeRRRJointSliceTask | null = null;
  let budget = stepBudget(3.5, () => performance.now());
  let sliceTheta3 = c.joint.theta3;
  describe(`3RRR joint-space slice without a worker, design "${c.name}" (target ≤ 4 ms per run)`, () => {
    bench(
      'threeRRRJointSliceTask: one run of stepBudget(3.5)',
      () => {
        if (!task || task.done) {
          sliceTheta3 = sliceTheta3 > c.joint.theta3 + 0.05 ? c.joint.theta3 - 0.05 : sliceTheta3 + 1e-3;
          task = threeRRRJointSliceTask(c.geometry, sliceTheta3);
          budget = stepBudget(3.5, () => performance.now());
        }
        budget.begin();
        sink += task.run(budget.stop)?.curves.length ?? 0;
      },
      { iterations: 400, warmupIterations: 20 },
    );
  });
}

export { sink };
