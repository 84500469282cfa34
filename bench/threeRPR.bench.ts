// Vitest benchmarks for the 3-RPR core (issue 22 §5): forward (all six roots, against the 3RRR's per call), the slice with cusps after a ρ3 change (≤ 60 ms; also as the lab's slice worker computes it), the no-worker slice task's frame share, type-2 curves after a φ change, inverse and workspace.
//
// Each forward iteration loops over every reference case (0, 2, 4 and 6 real roots, the literature design) and a
// row of the literature slice, so the per-call time is the reported mean divided by the call count.
import { bench, describe } from 'vitest';
import cases from '../tests/fixtures/3rpr-cases.json';
import {
  FORWARD_STRIDE,
  THREE_RPR_PRESETS,
  stepBudget,
  threeRPRCusps,
  threeRPRForward,
  threeRPRForwardInto,
  threeRPRInverse,
  threeRPRJointSingularCurves,
  threeRPRJointSlice,
  threeRPRJointSliceTask,
  threeRPRRealCountGrid,
  threeRPRTaskSingularCurves,
  threeRPRWorkspace,
  type SliceTask,
  type ThreeRPRJointSlice,
} from '../src/core';
import { boxWindow, computeSlice, countWindowNodes } from '../src/lazy/legsTriangleSlice';
import { THREE_RPR_SLICE } from '../src/robots/threeRPR/lazy/threeRPRSliceRobot';

const literature = THREE_RPR_PRESETS.find((p) => p.id === 'literature');
const defaults = THREE_RPR_PRESETS.find((p) => p.id === 'default');
if (!literature || !defaults) throw new Error('presets missing');
const referenceCases = cases.forward.map((c) => ({ g: c.geometry, rho: [c.rho[0] ?? 0, c.rho[1] ?? 0, c.rho[2] ?? 0] as const }));
// Twelve nodes of the literature slice's row ρ2 = 1.5: a mix of 2, 4 and 6 real roots.
const sliceRow = Array.from({ length: 12 }, (_, k) => ({ g: literature.geometry, rho: [0.1 + (3.8 * (k + 0.5)) / 12, 1.5, 1.2] as const }));
const forwardCases = [...referenceCases, ...sliceRow];
const out = new Float64Array(6 * FORWARD_STRIDE);
let sink = 0;

describe(`3-RPR forward kinematics, ${forwardCases.length} calls per iteration (target: within 1.5× the 3RRR's per call)`, () => {
  bench('threeRPRForward: six roots as ForwardRoot objects', () => {
    for (const c of forwardCases) sink += threeRPRForward(c.g, c.rho).length;
  });
  bench('threeRPRForwardInto: six roots into a Float64Array', () => {
    for (const c of forwardCases) sink += threeRPRForwardInto(c.g, c.rho[0], c.rho[1], c.rho[2], out);
  });
});

describe('3-RPR inverse kinematics and workspace', () => {
  const pose = { x: 0.3, y: 0.4, phi: 0.5 };
  bench('threeRPRInverse: one solution', () => {
    sink += threeRPRInverse(defaults.geometry, pose)[0];
  });
  let phi = 0;
  bench('threeRPRWorkspace: boundary arcs after a φ change', () => {
    phi = phi > 3 ? -3 : phi + 0.01;
    sink += threeRPRWorkspace(defaults.geometry, phi).length;
  });
});

for (const p of [defaults, literature]) {
  let phi = p.phi;
  describe(`3-RPR type-2 curves, preset "${p.id}" (target ≤ 2 ms per call)`, () => {
    bench('threeRPRTaskSingularCurves after a φ change', () => {
      phi = phi > p.phi + 0.05 ? p.phi - 0.05 : phi + 1e-3;
      sink += threeRPRTaskSingularCurves(p.geometry, phi).length;
    });
  });
  let rho3 = p.rho[2];
  const next = (): number => (rho3 = rho3 > p.rho[2] + 0.01 ? p.rho[2] - 0.01 : rho3 + 2e-4);
  describe(`3-RPR joint-space slice, preset "${p.id}" (target ≤ 60 ms per slice)`, () => {
    bench(
      'threeRPRJointSlice (128² counts + curves + cusps, one grid solve) after a ρ3 change',
      () => {
        sink += threeRPRJointSlice(p.geometry, next()).cusps.length;
      },
      { iterations: 20, warmupIterations: 3 },
    );
    // What the lab's slice worker does per request (the shared slice part on the 3-RPR's adapter): the coarse 32² picture, then the slice.
    const coarse = new Uint8Array(32 * 32);
    bench(
      'the slice part’s worker job (32² coarse counts, then computeSlice: 128² counts + curves + cusps) after a ρ3 change',
      () => {
        const r = next();
        countWindowNodes(THREE_RPR_SLICE, p.geometry, r, boxWindow(THREE_RPR_SLICE.box(p.geometry), 32), coarse, 0, coarse.length);
        sink += computeSlice(THREE_RPR_SLICE, p.geometry, r).cusps.length + (coarse[0] ?? 0);
      },
      { iterations: 20, warmupIterations: 3 },
    );
    bench(
      'threeRPRRealCountGrid 128² + threeRPRJointSingularCurves + threeRPRCusps after a ρ3 change',
      () => {
        const r = next();
        sink += threeRPRRealCountGrid(p.geometry, r, 128).length;
        sink += threeRPRJointSingularCurves(p.geometry, r).length;
        sink += threeRPRCusps(p.geometry, r).length;
      },
      { iterations: 20, warmupIterations: 3 },
    );
  });
  // Where no worker can run, the page runs the slice a few ms per frame (as the 3RRR's: stepBudget(3.5)); its max is
  // the longest a frame waits for the slice (target ≤ 4 ms).
  let task: SliceTask<ThreeRPRJointSlice> | null = null;
  let budget = stepBudget(3.5, () => performance.now());
  let taskRho3 = p.rho[2];
  describe(`3-RPR joint-space slice without a worker, preset "${p.id}" (target ≤ 4 ms per run)`, () => {
    bench(
      'threeRPRJointSliceTask: one run of stepBudget(3.5)',
      () => {
        if (!task || task.done) {
          taskRho3 = taskRho3 > p.rho[2] + 0.01 ? p.rho[2] - 0.01 : taskRho3 + 2e-4;
          task = threeRPRJointSliceTask(p.geometry, taskRho3);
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
