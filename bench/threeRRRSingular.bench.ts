// Vitest benchmarks for the 3RRR singularities: type-2 curves after a φ change, and the joint-space slice (region counts, curves, cusps) after a θ3 change.
//
// Each iteration moves φ or θ3 a little, so every call misses the one-entry memos and does the whole computation, as
// after a drag step. Targets (issue 11 §6): task curves ≤ 2 ms; the slice with regions and cusps ≤ 60 ms.
import { bench, describe } from 'vitest';
import cases from '../tests/fixtures/singular-cases.json';
import { threeRRRCusps, threeRRRJointSingularCurves, threeRRRRealCountGrid, threeRRRTaskSingularCurves, type Sign } from '../src/core';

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
  });
}

export { sink };
