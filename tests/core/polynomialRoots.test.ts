// Aberth–Ehrlich root finder: known polynomials (simple, complex, double and 1e-4-close roots, degree drop) and random round trips.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { aberthEhrlich, evaluatePolynomial, polynomialRoots, type Complex } from '../../src/core';
import { dist, fromRoots, pair, real } from './polynomialTestUtils';
import { unmatched } from './threeRRR/threeRRRTestUtils';

describe('polynomialRoots (Aberth–Ehrlich)', () => {
  test.each([
    ['three real roots', real(1, 2, 3), 1e-13],
    ['a conjugate pair', pair(0, 1), 1e-14],
    ['mixed, wide magnitudes', [...real(1e-3, -50), ...pair(2, 7), ...real(0.5)], 1e-11],
    ['degree 10 (Wilkinson-like)', real(1, 2, 3, 4, 5, 6, 7, 8, 9, 10), 1e-7],
    ['two real roots 1e-4 apart', real(1, 1 + 1e-4, -0.5, 3), 1e-10],
    ['a complex pair 1e-4 off the axis', [...pair(0.7, 1e-4), ...real(-1, 2)], 1e-10],
    ['a double root (error ~√ε)', real(1, 1, -2), 1e-7],
    ['a triple root', real(-0.5, -0.5, -0.5, 4), 2e-5],
  ])('%s', (_name, roots, tol) => {
    const found = polynomialRoots(fromRoots(roots, 1.7));
    expect(found).toHaveLength(roots.length);
    expect(unmatched(roots, found, dist, tol)).toEqual([]);
  });

  test('two real roots 1e-4 apart stay two real roots (no merging)', () => {
    const found = polynomialRoots(fromRoots(real(0.3, 0.3 + 1e-4, 2, -1, 0.1, 5)));
    const near = found.filter((r) => Math.abs(r.re - 0.30005) < 1e-3);
    expect(near).toHaveLength(2);
    for (const r of near) expect(Math.abs(r.im)).toBeLessThan(1e-10);
    expect(Math.abs((near[0] as Complex).re - (near[1] as Complex).re)).toBeCloseTo(1e-4, 10);
  });

  test('an exactly-zero leading coefficient drops the degree; trailing zeros are roots at 0', () => {
    expect(polynomialRoots([2, -3, 1, 0, 0])).toHaveLength(2);
    expect(unmatched(real(1, 2), polynomialRoots([2, -3, 1, 0]), dist, 1e-14)).toEqual([]);
    expect(unmatched(real(0, 0, 1, 2), polynomialRoots([0, 0, 2, -3, 1]), dist, 1e-14)).toEqual([]);
  });

  test('a tiny leading coefficient gives one huge root and keeps the others accurate', () => {
    // (1e-12·z + 1)(z − 1)(z − 2): roots −1e12, 1, 2.
    const c = [2, -3 + 2e-12, 1 - 3e-12, 1e-12];
    const found = polynomialRoots(c);
    expect(unmatched(real(1, 2), found, dist, 1e-12)).toEqual([]);
    expect(found.some((r) => Math.abs(r.re + 1e12) < 1e-2 * 1e12)).toBe(true);
  });

  test('constants and the zero polynomial have no roots; non-finite coefficients throw', () => {
    expect(polynomialRoots([3])).toEqual([]);
    expect(polynomialRoots([0, 0])).toEqual([]);
    expect(polynomialRoots([])).toEqual([]);
    expect(() => polynomialRoots([1, Number.NaN, 1])).toThrow(RangeError);
    expect(() => polynomialRoots([1, Number.NaN, 1])).toThrow(/coefficients\[1\]/);
  });

  test('linear polynomials are solved directly', () => {
    expect(polynomialRoots([3, -2])).toEqual([{ re: 1.5, im: 0 }]);
  });

  test('every returned root is a root: |p(z)| is at rounding level (random real and complex roots)', () => {
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: -3, max: 3, noNaN: true }), { minLength: 1, maxLength: 4 }),
        fc.array(fc.tuple(fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: 0.01, max: 3, noNaN: true })), { maxLength: 2 }),
        (reals, pairs) => {
          const roots = [...real(...reals), ...pairs.flatMap(([re, im]) => pair(re, im))];
          const c = fromRoots(roots);
          const found = polynomialRoots(c);
          expect(found).toHaveLength(roots.length);
          const scale = c.reduce((s, v) => s + Math.abs(v), 0) * Math.max(1, ...found.map((z) => Math.hypot(z.re, z.im))) ** c.length;
          for (const z of found) {
            const p = evaluatePolynomial(c, z);
            expect(Math.hypot(p.re, p.im)).toBeLessThan(1e-12 * scale);
          }
        },
      ),
      { numRuns: 300 },
    );
  });

  test('distinct random roots are recovered to their condition number: error ≤ 64·ε·κ (mostly far below 1e-9; clustered sextics reach ~1e-5)', () => {
    // κ = Σ|c_k||r|^k / |p′(r)| is the root's condition number: no double-precision method does better than ~ε·κ.
    // Roots 0.1 apart among six in [−4, 4] can reach ε·κ ≈ 1.3e-10 (found: −2.8, −3.4, −3.7, −3.8, −1.4, −1.7).
    fc.assert(
      fc.property(fc.uniqueArray(fc.integer({ min: -40, max: 40 }), { minLength: 2, maxLength: 6 }), (ints) => {
        const roots = ints.map((k) => k / 10);
        const found = polynomialRoots(fromRoots(real(...roots)));
        for (const r of roots) {
          const kappa = roots.reduce((m, q) => m * (Math.abs(r) + Math.abs(q)), 1) / Math.abs(roots.reduce((m, q) => (q === r ? m : m * (r - q)), 1));
          const tol = Math.max(1e-13, 64 * Number.EPSILON * kappa);
          expect(Math.min(...found.map((z) => dist(z, { re: r, im: 0 })))).toBeLessThanOrEqual(tol);
        }
      }),
      { numRuns: 300 },
    );
  });

  test('aberthEhrlich reports the sweeps it used, and warm starts converge at once', () => {
    const c = new Float64Array(fromRoots(real(1, 2, 3, -1, -2, 0.5)));
    const re = new Float64Array(6);
    const im = new Float64Array(6);
    const cold = aberthEhrlich(c, 6, re, im);
    expect(cold).toBeGreaterThan(1);
    expect(cold).toBeLessThan(30);
    expect(aberthEhrlich(c, 6, re, im, 60, true)).toBeLessThanOrEqual(2);
  });
});

test('a root a denormal distance from 0 next to ordinary ones (found by the property test above)', () => {
  const c = fromRoots([...real(2.9999999990430632, 5e-324), ...pair(0, 2.9999999990430624)]);
  const found = polynomialRoots(c);
  const scale = c.reduce((s, v) => s + Math.abs(v), 0) * Math.max(1, ...found.map((z) => Math.hypot(z.re, z.im))) ** c.length;
  for (const z of found) expect(Math.hypot(evaluatePolynomial(c, z).re, evaluatePolynomial(c, z).im)).toBeLessThan(1e-12 * scale);
});
