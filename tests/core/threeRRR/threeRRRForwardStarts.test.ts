// Regression cases from a review of the near-root Aberth starts: each lost a complex pair to the real axis.
import { describe, expect, test } from 'vitest';
import { threeRRRForward, type ThreeRRRGeometry } from '../../../src/core';

type Case = { name: string; g: ThreeRRRGeometry; theta: [number, number, number]; real: number; pair: { re: number; im: number } };

// Expected pairs from the solver before the near-root starts (Bini/circle starts only), which the review found right.
const cases: Case[] = [
  {
    name: 'Halley stalled next to a local minimum of the sextic inside a bracket (a false real start)',
    g: { Qx: 1.3605974197387694, Rx: 1.1814511775970458, Ry: 0.7723146438598633, h: 0.31805468797683717, a1: 0.23924043178558352, a2: 0.29577741026878357, a3: 0.7582256674766541, b1: 0.8846530437469482, b2: 0.5104150295257568, b3: 0.5588035106658935 },
    theta: [-1.7278759594743862, 2.8760361671447754, -2.384337902069092],
    real: 4,
    pair: { re: 0.00549464833341, im: 0.384584 },
  },
  {
    name: 'a misplaced real start at offset 0',
    g: { Qx: 0.9058563470840454, Rx: 0.1277049303054809, Ry: 0.6307250261306763, h: 0.26911461353302, a1: 0.4789597868919373, a2: 0.377207362651825, a3: 0.21253589391708375, b1: 0.9453468702733516, b2: 0.35968656539916993, b3: 0.5396792709827423 },
    theta: [2.9849235678091453, 2.6396877765655518, -0.5197255611419678],
    real: 4,
    pair: { re: -0.365367649892, im: 0.843758 },
  },
  {
    name: 'a complex pair 3.5e-6 off the axis just past a singularity (Vieta gave it two real starts)',
    g: { Qx: 1.2130831003189086, Rx: 0.5941231489181518, Ry: 0.6220536231994629, h: 0.40404878705739977, a1: 0.41240241527557375, b1: 0.7068729322882864, a2: 0.7314199209213257, b2: 0.6787716409551918, a3: 0.2333807706832886, b3: 0.5901613952788506 },
    theta: [1.9025263704191961, 1.598173539577127, -2.777096198163656],
    real: 2,
    pair: { re: -0.89165002701, im: 3.4583e-6 },
  },
];

describe('threeRRRForward keeps complex pairs that near-root starts put on the real axis', () => {
  test.each(cases)('$name', ({ g, theta, real, pair }) => {
    const roots = threeRRRForward(g, theta);
    expect(roots).toHaveLength(6);
    expect(roots.filter((r) => r.real)).toHaveLength(real);
    const complex = roots.filter((r) => !r.real);
    // The pair is there with both signs of Im φ, at its place to the digits given.
    for (const sign of [1, -1]) {
      const match = complex.find((r) => Math.abs(r.phi.re - pair.re) < 1e-9 && Math.abs(r.phi.im - sign * pair.im) < 1e-4 * pair.im);
      expect(match, `φ = ${String(pair.re)} ${sign > 0 ? '+' : '−'} ${String(pair.im)}i`).toBeDefined();
    }
    // No complex root sits on the real axis.
    for (const r of complex) expect(Math.abs(r.phi.im)).toBeGreaterThan(0);
  });
});
