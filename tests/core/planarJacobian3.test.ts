// The shared 3×3 Jacobian layout (planarJacobian3.ts) on random rows and diagonals: A·adj(A)·B = det A·B, κ from Jacobi against an exact oracle, 1/κ of the maps against κ, and the efforts against a direct solve.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { ADJUGATE_LENGTH, adjugateOfRows, inverseKappaOfAdjugate, jointEffortsOfAdjugate, kappaOfAdjugate } from '../../src/core';
import { adjugate, dyadic, exactKappa3, matMul, type Dyadic } from './exactConditionNumber';

/** Evenly spread doubles (fast-check's own crowd near 0, where subnormal products underflow). */
const between = (min: number, max: number): fc.Arbitrary<number> => fc.integer({ min: 0, max: 2 ** 30 }).map((k) => min + ((max - min) * k) / 2 ** 30);
const entry = between(-2, 2);
const nonZero = fc.tuple(between(0.2, 2), fc.boolean()).map(([v, negative]) => (negative ? -v : v));
const rowsArb = fc.tuple(fc.tuple(entry, entry, entry), fc.tuple(entry, entry, entry), fc.tuple(entry, entry, entry), fc.tuple(nonZero, nonZero, nonZero));

function layout(rows: readonly (readonly number[])[], b: readonly number[]): Float64Array {
  const out = new Float64Array(ADJUGATE_LENGTH);
  const [r0, r1, r2] = rows as [number[], number[], number[]];
  adjugateOfRows(out, r0[0] as number, r0[1] as number, r0[2] as number, b[0] as number, r1[0] as number, r1[1] as number, r1[2] as number, b[1] as number, r2[0] as number, r2[1] as number, r2[2] as number, b[2] as number);
  return out;
}

describe('planarJacobian3', () => {
  test('A·(adj(A)·B) = det A·B and det A by the rule of Sarrus (property)', () => {
    fc.assert(
      fc.property(rowsArb, ([r0, r1, r2, b]) => {
        const m = layout([r0, r1, r2], b);
        const A = [r0, r1, r2];
        const det = r0[0] * (r1[1] * r2[2] - r1[2] * r2[1]) - r0[1] * (r1[0] * r2[2] - r1[2] * r2[0]) + r0[2] * (r1[0] * r2[1] - r1[1] * r2[0]);
        expect(Math.abs((m[9] as number) - det)).toBeLessThan(1e-12);
        for (let i = 0; i < 3; i++) {
          for (let j = 0; j < 3; j++) {
            // (A·C)[i][j] with C's column j at 3j.
            const v = (A[i] as number[]).reduce((s, a, k) => s + a * (m[3 * j + k] as number), 0);
            expect(Math.abs(v - (i === j ? det * (b[j] as number) : 0))).toBeLessThan(1e-11);
          }
        }
      }),
      { numRuns: 300, seed: 1 },
    );
  });

  test('κ against an exact oracle, 1/κ of the maps against κ (property)', () => {
    fc.assert(
      fc.property(rowsArb, between(0.2, 5), ([r0, r1, r2, b], L) => {
        const m = layout([r0, r1, r2], b);
        const kappa = kappaOfAdjugate(m, L);
        const exactRows: Dyadic[][] = [r0, r1, r2].map((r) => r.map(dyadic));
        const diagonal = (d: readonly number[]): Dyadic[][] => d.map((v, i) => d.map((_, j) => (i === j ? dyadic(v) : { n: 0n, e: 0 })));
        const exact = exactKappa3(matMul(matMul(diagonal([1, 1, L]), adjugate(exactRows)), diagonal(b)));
        if (exact === null || !(exact < 1e6)) return;
        expect(Math.abs(kappa - exact) / exact).toBeLessThan(1e-9);
        const inverse = inverseKappaOfAdjugate(m, r0[0], r0[1], r1[0], r1[1], r2[0], r2[1], L);
        expect(Math.abs(inverse - 1 / exact) * exact).toBeLessThan(1e-7);
      }),
      { numRuns: 200, seed: 2 },
    );
  });

  test('efforts e = −Jᵀ·w with J = A⁻¹B: Aᵀ·(−B⁻¹·e) = w (property)', () => {
    fc.assert(
      fc.property(rowsArb, fc.tuple(entry, entry, entry), ([r0, r1, r2, b], [Fx, Fy, M]) => {
        const m = layout([r0, r1, r2], b);
        const det = m[9] as number;
        if (Math.abs(det) < 1e-3) return;
        const e = jointEffortsOfAdjugate(m, Fx, Fy, M);
        // Σ_i A[i][k]·(−e_i/b_i) = w_k.
        const w = [Fx, Fy, M];
        for (let k = 0; k < 3; k++) {
          const v = [r0, r1, r2].reduce((s, r, i) => s + (r[k] as number) * (-(e[i] as number) / (b[i] as number)), 0);
          expect(Math.abs(v - (w[k] as number))).toBeLessThan(1e-9 * (1 + Math.max(...e.map(Math.abs))));
        }
      }),
      { numRuns: 300, seed: 3 },
    );
  });
});
