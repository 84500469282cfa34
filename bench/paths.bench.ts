// Vitest benchmarks for path tracking (issue 13): a 1000-sample path solved and tracked, events included, for both robots and both modes (target ≤ 5 ms each).
import { bench, describe } from 'vitest';
import { FORWARD_STRIDE, fiveBarForwardPath, fiveBarInverse, fiveBarInversePath, threeRRRForwardInto, threeRRRForwardPath, threeRRRInverse, threeRRRInverseBranch, threeRRRInversePath } from '../src/core';

const fiveBar = { b: 1, L1: 1, L2: 1.2, L3: 1.2, L4: 1 };
const threeRRR = { Qx: 2, Rx: 1, Ry: 1.75, h: 0.7, a1: 0.8, b1: 0.8, a2: 0.8, b2: 0.8, a3: 0.8, b3: 0.8 };
const start = threeRRRInverseBranch(threeRRR, { x: 1, y: 0.6, phi: 0.17 }, [1, 1, 1]) ?? [0, 0, 0];
let sink = 0;

describe('1000-sample paths, tracked with their events (target ≤ 5 ms per path)', () => {
  bench('five-bar inverse: a segment leaving and entering the workspace', () => {
    sink += fiveBarInversePath(fiveBar, { shape: { kind: 'segment', from: { x: -1, y: 1 }, to: { x: 2.5, y: 1.2 } } }, [1, -1], 1000).events.length;
  });
  bench('five-bar forward: a joint segment', () => {
    sink += fiveBarForwardPath(fiveBar, { from: [1, 2], to: [-1, 0.5] }, 1, 1000).events.length;
  });
  bench('3RRR inverse: a circle of G with φ turning', () => {
    sink += threeRRRInversePath(threeRRR, { shape: { kind: 'circle', centre: { x: 1, y: 0.6 }, start: { x: 1.3, y: 0.6 }, direction: 1 }, phi: [0.17, 0.5] }, [1, 1, 1], 1000).events.length;
  });
  bench('3RRR forward: a joint segment, θ3 moving too, the root followed', () => {
    sink += threeRRRForwardPath(threeRRR, { from: start, to: [start[0] + 0.6, start[1] - 0.4, start[2] + 0.3] }, 0.17, 1000).events.length;
  });
});

// The bare solves the paths are made of, in the same run: on this shared machine the ratio to them says more than a time.
const out = new Float64Array(6 * FORWARD_STRIDE);
describe('reference: the bare solves of 1000 samples, no tracking, measures or events', () => {
  bench('1000 five-bar inverse solves (all four branches)', () => {
    for (let k = 0; k < 1000; k++) sink += fiveBarInverse(fiveBar, { x: -1 + 3.5e-3 * k, y: 1 + 2e-4 * k }).length;
  });
  bench('1000 3RRR inverse solves (all eight branches)', () => {
    for (let k = 0; k < 1000; k++) sink += threeRRRInverse(threeRRR, { x: 1 + 0.3 * Math.cos(k * 6.283e-3), y: 0.6 + 0.3 * Math.sin(k * 6.283e-3), phi: 0.17 + 3.3e-4 * k }).length;
  });
  bench('1000 3RRR forward solves (all six roots)', () => {
    for (let k = 0; k < 1000; k++) sink += threeRRRForwardInto(threeRRR, start[0] + 6e-4 * k, start[1] - 4e-4 * k, start[2] + 3e-4 * k, out);
  });
});

export { sink };
