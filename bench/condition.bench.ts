// Vitest benchmarks for the dexterity core (issue 12): κ per call for both robots, the per-frame ellipses + torques (target ≤ 0.05 ms), 256×256 maps after a geometry change (target ≤ 30 ms).
//
// Per-call groups loop over every reference case, so the per-call time is the reported mean divided by the case count.
// The map benches change the design a little on every iteration, as a magenta-handle drag does.
import { bench, describe } from 'vitest';
import fixtures from '../tests/fixtures/condition-cases.json';
import {
  arcsBounds,
  fiveBarConditionNumber,
  fiveBarDexterityMap,
  fiveBarEllipses,
  fiveBarJointDexterityMap,
  fiveBarJointTorques,
  fiveBarWorkspace,
  globalConditioningIndex,
  threeRRRConditionNumber,
  threeRRRDexterityMap,
  threeRRREllipses,
  threeRRRJointTorques,
  threeRRRWorkspace,
  type DexterityGrid,
  type FiveBarGeometry,
  type ThreeRRRGeometry,
} from '../src/core';

const fiveBarCases = fixtures.fiveBar.map((c) => ({ g: c.geometry, t1: c.theta[0] ?? 0, t2: c.theta[1] ?? 0, p: { x: c.P[0] ?? 0, y: c.P[1] ?? 0 } }));
const threeRRRCases = fixtures.threeRRR.map((c) => ({
  g: c.geometry,
  theta: [c.theta[0] ?? 0, c.theta[1] ?? 0, c.theta[2] ?? 0] as const,
  pose: { x: c.pose[0] ?? 0, y: c.pose[1] ?? 0, phi: c.pose[2] ?? 0 },
}));
const force = { Fx: 0.3, Fy: -1 };
const wrench = { Fx: 0.3, Fy: -1, M: 0.05 };
let sink = 0;

describe(`condition number per call (${fiveBarCases.length} five-bar / ${threeRRRCases.length} 3RRR calls per iteration)`, () => {
  bench('fiveBarConditionNumber', () => {
    for (const c of fiveBarCases) sink += fiveBarConditionNumber(c.g, c.t1, c.t2, c.p);
  });
  bench('threeRRRConditionNumber', () => {
    for (const c of threeRRRCases) sink += threeRRRConditionNumber(c.g, c.theta, c.pose);
  });
});

describe('per frame: ellipses + torques (+ κ) per call (target ≤ 0.05 ms per frame)', () => {
  bench(`five-bar: fiveBarEllipses + fiveBarJointTorques + κ, ×${fiveBarCases.length}`, () => {
    for (const c of fiveBarCases) {
      const e = fiveBarEllipses(c.g, c.t1, c.t2, c.p);
      sink += e.velocity.major + fiveBarJointTorques(c.g, c.t1, c.t2, c.p, force).torques[0] + fiveBarConditionNumber(c.g, c.t1, c.t2, c.p);
    }
  });
  bench(`3RRR: threeRRREllipses + threeRRRJointTorques + κ, ×${threeRRRCases.length}`, () => {
    for (const c of threeRRRCases) {
      const e = threeRRREllipses(c.g, c.theta, c.pose);
      sink += e.velocity.major + threeRRRJointTorques(c.g, c.theta, c.pose, wrench).torques[0] + threeRRRConditionNumber(c.g, c.theta, c.pose);
    }
  });
});

const fiveBar: FiveBarGeometry = { b: 1.321223, L1: 1.61268, L2: 1.69279, L3: 1.913675, L4: 1.609848 };
const threeRRR: ThreeRRRGeometry = fixtures.threeRRR[0]?.geometry ?? { Qx: 1, Rx: 0.5, Ry: 1, h: 0.3, a1: 0.5, b1: 0.5, a2: 0.5, b2: 0.5, a3: 0.5, b3: 0.5 };
const SIZE = 256;
const out = new Float32Array(SIZE * SIZE);
/** A SIZE × SIZE grid over a workspace's bounding box (as a view covering the whole workspace would ask for). */
const gridOver = (bounds: ReturnType<typeof arcsBounds>): DexterityGrid => ({
  ...(bounds ?? { xMin: -1, xMax: 1, yMin: -1, yMax: 1 }),
  columns: SIZE,
  rows: SIZE,
});
let k = 0;

describe(`${SIZE}×${SIZE} dexterity maps after a geometry change, + global index (target ≤ 30 ms)`, () => {
  bench('five-bar task map (working modes ++), over the workspace bounding box', () => {
    const g = { ...fiveBar, L2: fiveBar.L2 + 0.001 * (k++ % 100) };
    const grid = gridOver(arcsBounds(fiveBarWorkspace(g)));
    fiveBarDexterityMap(g, [1, 1], grid, out);
    sink += globalConditioningIndex(out, grid).index;
  });
  bench('five-bar joint map (assembly mode +), over [−π, π]²', () => {
    const g = { ...fiveBar, L2: fiveBar.L2 + 0.001 * (k++ % 100) };
    const grid = { xMin: -Math.PI, xMax: Math.PI, yMin: -Math.PI, yMax: Math.PI, columns: SIZE, rows: SIZE };
    fiveBarJointDexterityMap(g, 1, grid, out);
    sink += out[k % out.length] ?? 0;
  });
  bench('3RRR task map at φ = 0.75 (working modes +++), over the workspace bounding box', () => {
    const g = { ...threeRRR, b1: threeRRR.b1 + 0.001 * (k++ % 100) };
    const grid = gridOver(arcsBounds(threeRRRWorkspace(g, 0.75)));
    threeRRRDexterityMap(g, 0.75, [1, 1, 1], grid, out);
    sink += globalConditioningIndex(out, grid).index;
  });
});

export { sink };
