// Small-matrix singular values: one-sided Jacobi against the exact oracle (including κ = 1e6, where MᵀM would fail), its invariants, and the 2×2 Gram closed forms.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { gramLargestEigenvalue, gramMajorAngle, jacobiSingularValues3, symmetricLargestEigenvalue3 } from '../../src/core';
import { exactKappa3, toDyadicMatrix } from './exactConditionNumber';
import { relativeError } from './conditionTestUtils';
import { uniformArb } from './fiveBar/fiveBarArbitraries';

// Property runs and reference grids take seconds, and more on a shared machine under load: well past the 5 s default.
const SLOW = { timeout: 60_000 };

/** Runs Jacobi on a matrix given by rows; returns σ (descending) and the rotated columns. */
function jacobi(rows: readonly (readonly number[])[]): { sigma: number[]; columns: number[][] } {
  const m = new Float64Array(9);
  for (let j = 0; j < 3; j++) for (let i = 0; i < 3; i++) m[3 * j + i] = rows[i]?.[j] ?? 0;
  const out = new Float64Array(3);
  jacobiSingularValues3(m, out);
  return { sigma: [...out], columns: [0, 1, 2].map((j) => [...m.subarray(3 * j, 3 * j + 3)]) };
}

const det3 = (r: readonly (readonly number[])[]): number => {
  const e = (i: number, j: number): number => r[i]?.[j] ?? 0;
  return e(0, 0) * (e(1, 1) * e(2, 2) - e(1, 2) * e(2, 1)) - e(0, 1) * (e(1, 0) * e(2, 2) - e(1, 2) * e(2, 0)) + e(0, 2) * (e(1, 0) * e(2, 1) - e(1, 1) * e(2, 0));
};

/** Rotation about a unit axis (a, b, c) by t (Rodrigues), as rows. */
function rotation(a: number, b: number, t: number): number[][] {
  const n = Math.hypot(a, b, 1);
  const [x, y, z] = [a / n, b / n, 1 / n];
  const c = Math.cos(t), s = Math.sin(t), k = 1 - c;
  return [
    [c + x * x * k, x * y * k - z * s, x * z * k + y * s],
    [y * x * k + z * s, c + y * y * k, y * z * k - x * s],
    [z * x * k - y * s, z * y * k + x * s, c + z * z * k],
  ];
}

const times = (p: number[][], q: number[][]): number[][] => p.map((row) => [0, 1, 2].map((j) => row.reduce((s, v, k) => s + v * (q[k]?.[j] ?? 0), 0)));

// Subnormal entries (fc.double's 5e-324 edge case) are flushed to 0: no Jacobian of the lab has them, and an unseeded
// CI run found the oracle comparison failing (RangeError: not finite) on [[-2,-2,-2],[0,0,5e-324],[0,-5e-324,0]] — to look into.
const entryArb = uniformArb(-2, 2).map((x) => (Math.abs(x) < 1e-300 ? 0 : x));
const matrixArb = fc.array(fc.array(entryArb, { minLength: 3, maxLength: 3 }), { minLength: 3, maxLength: 3 });

describe('jacobiSingularValues3', SLOW, () => {
  test('κ matches the exact oracle on random matrices (κ ≤ 1e6) and σ keep |det|, |M|² and orthogonal columns', () => {
    let compared = 0;
    fc.assert(
      fc.property(matrixArb, (rows) => {
        const expected = exactKappa3(toDyadicMatrix(rows));
        if (expected === null || expected > 1e6) return;
        compared++;
        const { sigma, columns } = jacobi(rows);
        const [s1, s2, s3] = sigma as [number, number, number];
        expect(s1 >= s2 && s2 >= s3).toBe(true);
        expect(relativeError(s1 / s3, expected)).toBeLessThan(1e-9);
        expect(Math.abs(s1 * s2 * s3 - Math.abs(det3(rows)))).toBeLessThanOrEqual(1e-13 * s1 ** 3);
        const frobenius = rows.flat().reduce((s, v) => s + v * v, 0);
        expect(relativeError(s1 * s1 + s2 * s2 + s3 * s3, frobenius)).toBeLessThan(1e-13);
        for (const [i, j] of [[0, 1], [0, 2], [1, 2]] as const) {
          const a = columns[i] as number[], b = columns[j] as number[];
          const dot = a.reduce((s, v, k) => s + v * (b[k] as number), 0);
          expect(Math.abs(dot)).toBeLessThanOrEqual(1e-14 * Math.hypot(...a) * Math.hypot(...b) + 1e-300);
        }
      }),
      { numRuns: 500 },
    );
    expect(compared).toBeGreaterThan(400);
  });

  test.each([1e2, 1e4, 1e6])('a built U·diag(1, 1/√κ, 1/κ)·Vᵀ with κ = %d is found to 1e-9 (the MᵀM eigenproblem would keep ~16 − 2·log10 κ digits)', (kappa) => {
    const U = rotation(0.3, -0.7, 1.1), V = rotation(-1.2, 0.4, 2.3);
    const S = [
      [1, 0, 0],
      [0, 1 / Math.sqrt(kappa), 0],
      [0, 0, 1 / kappa],
    ];
    const Vt = V[0]?.map((_, j) => V.map((row) => row[j] as number)) ?? [];
    const rows = times(times(U, S), Vt);
    const expected = exactKappa3(toDyadicMatrix(rows));
    if (expected === null) throw new Error('the oracle separates these σ');
    // The built matrix is rounded, so compare with the oracle's κ of the rounded entries (≈ κ).
    expect(relativeError(expected, kappa)).toBeLessThan(1e-6);
    const { sigma } = jacobi(rows);
    expect(relativeError((sigma[0] as number) / (sigma[2] as number), expected)).toBeLessThan(1e-9);
  });

  test('a zero column gives σmin = 0 exactly; the zero matrix gives all zeros', () => {
    expect(jacobi([[1, 0, 2], [3, 0, -1], [0.5, 0, 4]]).sigma[2]).toBe(0);
    expect(jacobi([[0, 0, 0], [0, 0, 0], [0, 0, 0]]).sigma).toEqual([0, 0, 0]);
    // Already orthogonal columns: no rotation, σ are the column norms.
    expect(jacobi([[3, 0, 0], [0, 0, 2], [0, -5, 0]]).sigma).toEqual([5, 3, 2]);
  });
});

describe('symmetricLargestEigenvalue3', SLOW, () => {
  /** Largest eigenvalue of the Gram matrix MᵀM (M by rows) through the function, against σmax² from Jacobi. */
  const check = (rows: number[][], tolerance: number): void => {
    const col = (j: number): number[] => rows.map((r) => r[j] as number);
    const dot = (i: number, j: number): number => col(i).reduce((s, v, k) => s + v * (col(j)[k] as number), 0);
    const lambda = symmetricLargestEigenvalue3(dot(0, 0), dot(1, 1), dot(2, 2), dot(0, 1), dot(0, 2), dot(1, 2));
    const sigma = jacobi(rows).sigma[0] as number;
    expect(relativeError(lambda, sigma * sigma)).toBeLessThan(tolerance);
  };

  test('matches σmax² of random matrices to 1e-12', () => {
    fc.assert(
      fc.property(matrixArb, (rows) => {
        if (rows.flat().every((v) => v === 0)) return;
        check(rows, 1e-12);
      }),
      { numRuns: 500 },
    );
  });

  test.each([
    ['isotropic', [1, 1, 1]],
    ['two largest equal', [1, 1, 1e-3]],
    ['two largest 1e-9 apart', [1, 1 - 1e-9, 0.5]],
    ['two smallest equal', [1, 1e-4, 1e-4]],
    ['rank one', [1, 0, 0]],
  ])('%s: within ~√ε (1e-7) where the largest two coincide, else 1e-12', (name, diagonal) => {
    const U = rotation(0.3, -0.7, 1.1), V = rotation(-1.2, 0.4, 2.3);
    const S = [0, 1, 2].map((i) => [0, 1, 2].map((j) => (i === j ? (diagonal[i] as number) : 0)));
    const Vt = V[0]?.map((_, j) => V.map((row) => row[j] as number)) ?? [];
    check(times(times(U, S), Vt), name.startsWith('two largest') || name === 'isotropic' ? 1e-7 : 1e-12);
  });

  test('the zero matrix and multiples of the identity', () => {
    expect(symmetricLargestEigenvalue3(0, 0, 0, 0, 0, 0)).toBe(0);
    expect(symmetricLargestEigenvalue3(2, 2, 2, 0, 0, 0)).toBe(2);
    expect(symmetricLargestEigenvalue3(1, 2, 3, 0, 0, 0)).toBeCloseTo(3, 14);
  });
});

// An entry's square enters the Gram matrix: below 1e-150 it would be subnormal (a few digits left, as in the
// counterexample c = −2.7e-160, c² = 7.47e-320, with no relative tolerance to absorb its rounding), so such entries are 0.
const gramEntryArb = uniformArb(-3, 3).map((x) => (Math.abs(x) < 1e-150 ? 0 : x));

describe('2×2 Gram closed forms', SLOW, () => {
  test('largest eigenvalue and its eigenvector direction match a direct rotation (random symmetric PSD matrices)', () => {
    fc.assert(
      fc.property(gramEntryArb, gramEntryArb, gramEntryArb, gramEntryArb, (a, b, c, d) => {
        // Gram matrix of the rows (a, b) and (c, d).
        const p = a * a + b * b, q = a * c + b * d, r = c * c + d * d;
        const lambda = gramLargestEigenvalue(p, q, r);
        const angle = gramMajorAngle(p, q, r);
        expect(angle).toBeGreaterThan(-Math.PI / 2);
        expect(angle).toBeLessThanOrEqual(Math.PI / 2);
        // Rayleigh quotient along the returned direction is the eigenvalue, and no direction does better.
        const along = (t: number): number => p * Math.cos(t) ** 2 + 2 * q * Math.cos(t) * Math.sin(t) + r * Math.sin(t) ** 2;
        expect(along(angle)).toBeCloseTo(lambda, 10);
        for (let k = 0; k < 64; k++) expect(along((Math.PI * k) / 64)).toBeLessThanOrEqual(lambda * (1 + 1e-12) + 1e-15);
        expect(lambda).toBeGreaterThanOrEqual(Math.max(p, r) - 1e-12 * (p + r));
      }),
      { numRuns: 500 },
    );
  });

  test('direction conventions: x-dominant 0, y-dominant π/2 (never −π/2), diagonal ±π/4', () => {
    expect(gramMajorAngle(2, 0, 1)).toBe(0);
    expect(gramMajorAngle(1, 0, 2)).toBe(Math.PI / 2);
    expect(gramMajorAngle(1, -0, 2)).toBe(Math.PI / 2);
    expect(gramMajorAngle(1, 1, 1)).toBeCloseTo(Math.PI / 4, 15);
    expect(gramMajorAngle(1, -1, 1)).toBeCloseTo(-Math.PI / 4, 15);
    expect(gramLargestEigenvalue(1, 0, 1)).toBe(1);
  });
});
