// Five-bar Jacobians: A·dP = B·dθ by finite differences along an FK branch, and the normalised measures mean what they say.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { fiveBarB1, fiveBarB2, fiveBarForwardBranch, fiveBarJacobians, type Matrix2 } from '../../../src/core';
import { angleArb, geometryArb } from './fiveBarArbitraries';

const apply = (m: Matrix2, x: number, y: number): [number, number] => [m[0][0] * x + m[0][1] * y, m[1][0] * x + m[1][1] * y];

describe('fiveBarJacobians', () => {
  test('A·dP = B·dθ for a small step along an FK branch (central differences)', () => {
    let checked = 0;
    fc.assert(
      fc.property(geometryArb, angleArb, angleArb, angleArb, fc.constantFrom(1, -1), (g, t1, t2, direction, mode) => {
        const p = fiveBarForwardBranch(g, t1, t2, mode);
        fc.pre(p !== null);
        const j = fiveBarJacobians(g, t1, t2, p);
        // Away from singularities, where P(θ) is smooth enough for a 1e-7 step (truncation ~h²·P‴, rounding ~ε/h).
        fc.pre(Math.abs(j.type2) > 0.1);
        const h = 1e-7;
        const d1 = Math.cos(direction);
        const d2 = Math.sin(direction);
        const ahead = fiveBarForwardBranch(g, t1 + h * d1, t2 + h * d2, mode);
        const behind = fiveBarForwardBranch(g, t1 - h * d1, t2 - h * d2, mode);
        fc.pre(ahead !== null && behind !== null);
        checked++;
        const velocity = { x: (ahead.x - behind.x) / (2 * h), y: (ahead.y - behind.y) / (2 * h) };
        const lhs = apply(j.A, velocity.x, velocity.y);
        const rhs = apply(j.B, d1, d2);
        const size = Math.max(1, Math.abs(rhs[0]), Math.abs(rhs[1]), Math.abs(lhs[0]), Math.abs(lhs[1]));
        expect(Math.abs(lhs[0] - rhs[0]) / size).toBeLessThan(1e-5);
        expect(Math.abs(lhs[1] - rhs[1]) / size).toBeLessThan(1e-5);
      }),
      { numRuns: 1000 },
    );
    expect(checked).toBeGreaterThan(200);
  });

  test('the matrices and measures follow the stated formulas', () => {
    const g = { b: 1, L1: 1, L2: 1.2, L3: 1.2, L4: 1 };
    const p = fiveBarForwardBranch(g, 2, 1, 1);
    expect(p).not.toBeNull();
    if (!p) return;
    const j = fiveBarJacobians(g, 2, 1, p);
    const b1 = fiveBarB1(g, 2);
    const b2 = fiveBarB2(g, 1);
    expect(j.A).toEqual([
      [p.x - b1.x, p.y - b1.y],
      [p.x - b2.x, p.y - b2.y],
    ]);
    expect(j.B[0][1]).toBe(0);
    expect(j.B[1][0]).toBe(0);
    expect(j.detA).toBeCloseTo(j.A[0][0] * j.A[1][1] - j.A[0][1] * j.A[1][0], 14);
    // sin of the angle from B1P to B2P, from the angles themselves.
    const angle = Math.atan2(p.y - b2.y, p.x - b2.x) - Math.atan2(p.y - b1.y, p.x - b1.x);
    expect(j.type2).toBeCloseTo(Math.sin(angle), 12);
    const crankAngle1 = Math.atan2(p.y - b1.y, p.x - b1.x) - 2;
    expect(j.type1[0]).toBeCloseTo(Math.sin(crankAngle1), 12);
  });

  test.each([
    // B1 = (0, 1), B2 = (2, 1): the distal bars are one straight line, P = (1, 1).
    ['distal bars in line (type 2)', { b: 2, L1: 1, L2: 1, L3: 1, L4: 1 }, Math.PI / 2, Math.PI / 2, 'type2'],
    // B1 = (0, 1), B2 = (1, 1), P = (0, 2): chain 1 stretched along the y axis.
    ['chain 1 stretched (type 1)', { b: 1, L1: 1, L2: 1, L3: Math.SQRT2, L4: 1 }, Math.PI / 2, Math.PI / 2, 'type1'],
  ] as const)('the measure vanishes at a singular posture: %s', (_, g, t1, t2, which) => {
    const p = fiveBarForwardBranch(g, t1, t2, 1);
    expect(p).not.toBeNull();
    if (!p) return;
    const j = fiveBarJacobians(g, t1, t2, p);
    const measure = which === 'type2' ? j.type2 : j.type1[0];
    expect(Math.abs(measure)).toBeLessThan(1e-7);
    expect(Math.abs(which === 'type2' ? j.type1[0] : j.type2)).toBeGreaterThan(0.1);
  });
});
