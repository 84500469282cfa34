// Aberth starting points for the 3RRR sextic: next to every root (bracketed real roots, the deflated rest, or Bairstow's pair), so Aberth needs about one sweep.
import { describe, expect, test } from 'vitest';
import { aberthEhrlich, type Complex } from '../../src/core';
import { sexticStarts } from '../../src/core/sexticStarts';
import { dist, fromRoots, pair, real } from './polynomialTestUtils';
import { unmatched } from './threeRRR/threeRRRTestUtils';

const startsOf = (c: Float64Array): Complex[] | undefined => {
  const re = new Float64Array(6);
  const im = new Float64Array(6);
  return sexticStarts(c, re, im) ? Array.from(re, (r, k) => ({ re: r, im: im[k] as number })) : undefined;
};

describe('sexticStarts', () => {
  test.each([
    ['two real roots and two conjugate pairs (the deflated quartic)', [...real(0.3, -1.2), ...pair(0.5, 0.8), ...pair(-0.4, 1.5)]],
    ['four real roots and a pair (Vieta)', [...real(0.3, -1.2, 2.5, -0.05), ...pair(0.5, 0.8)]],
    ['six real roots', real(-3, -1, -0.2, 0.25, 0.9, 4)],
    ['a real root beyond ψ = ±172.5° (the cell through t = ∞)', [...real(30, 0.2), ...pair(0.1, 0.7), ...pair(-1, 0.5)]],
    ['a tiny and a large real root', [...real(1e-3, 12), ...pair(0.1, 0.7), ...pair(-1, 0.5)]],
    ['two real roots sharing a cell come from the quartic', [...real(0.3, 0.31, -1, 2), ...pair(0.2, 0.9)]],
    ['no real root: three conjugate pairs (Bairstow from the deepest minimum of |P|)', [...pair(0.5, 0.8), ...pair(-0.4, 1.5), ...pair(2, 0.3)]],
    ['only a real pair sharing a cell (1e-4 apart) and two conjugate pairs', [...real(0.3, 0.3001), ...pair(0.5, 0.8), ...pair(-0.4, 1.5)]],
    ['a conjugate pair near ψ = π (Bairstow in u = 1/t)', [...pair(-40, 3), ...pair(0.5, 0.8), ...pair(-0.4, 1.5)]],
  ])('%s', (_name, roots) => {
    const c = new Float64Array(fromRoots(roots, -2.3));
    const starts = startsOf(c);
    expect(starts).toBeDefined();
    expect(unmatched(roots, starts ?? [], (r, s) => dist(r, s) / Math.max(1, Math.hypot(r.re, r.im)), 1e-7)).toEqual([]);
    const re = Float64Array.from(starts ?? [], (s) => s.re);
    const im = Float64Array.from(starts ?? [], (s) => s.im);
    expect(aberthEhrlich(c, 6, re, im, 60, true)).toBeLessThanOrEqual(2);
  });
});
