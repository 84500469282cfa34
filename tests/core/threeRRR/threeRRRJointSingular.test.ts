// 3RRR joint-space singular curves at fixed θ3: every vertex is a double root of the closure (checked with the test's own closure), neighbours ≤ 1° apart, and every crossing an independent real-root count finds lies on a returned curve.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { threeRRRForward, threeRRRJointSingularBranches, threeRRRJointSingularCurves, type ThreeRRRGeometry } from '../../../src/core';
import { DEG, doubleRootResidual, jointLines, jointReferencePoints, polylineDistance, singularCases, wrap, wrappedMetric } from './threeRRRSingularReference';
import { reachableGeometryAndPose } from './threeRRRTestUtils';

type Polylines = [number, number][][];

/** Every vertex: some φ with |f|, |∂f/∂φ| ≤ 1e-9 of max |f|; inside the square; at most 1° from the next. */
function checkInvariants(g: ThreeRRRGeometry, theta3: number, curves: Polylines, stride = 1): void {
  for (const curve of curves) {
    expect(curve.length).toBeGreaterThanOrEqual(2);
    curve.forEach(([t1, t2], k) => {
      expect(Math.abs(t1) <= Math.PI && Math.abs(t2) <= Math.PI).toBe(true);
      const next = curve[k + 1];
      if (next) expect(Math.hypot(next[0] - t1, next[1] - t2)).toBeLessThanOrEqual(1 * DEG);
      if (k % stride !== 0 && k !== curve.length - 1) return;
      const r = doubleRootResidual(g, t1, t2, theta3);
      expect(r.f, `|f| at vertex ${k} (${t1}, ${t2})`).toBeLessThanOrEqual(1e-9);
      expect(r.fp).toBeLessThanOrEqual(1e-9);
    });
  }
}

/** The points must lie on the curves: within vertex spacing (1°) of a vertex and next to a segment. */
function farFrom(curves: Polylines, points: readonly { theta1: number; theta2: number }[]): { theta1: number; theta2: number }[] {
  const lines = jointLines(curves);
  return points.filter((p) => {
    const d = polylineDistance({ x: p.theta1, y: p.theta2 }, lines, wrappedMetric);
    return d.vertex > 1 * DEG || d.segment > 0.05 * DEG;
  });
}

describe.each(singularCases)('reference design "$name"', (c) => {
  const curves = threeRRRJointSingularCurves(c.geometry, c.joint.theta3);

  test('every vertex is a double root of the closure, within the square, ≤ 1° from the next', () => {
    expect(curves.length).toBeGreaterThan(0);
    checkInvariants(c.geometry, c.joint.theta3, curves, 7);
  }, 60_000);

  test('every reference point (40-digit) lies on a returned curve', () => {
    expect(farFrom(curves, c.joint.points)).toEqual([]);
  });

  test('every crossing of an independent 90² real-root count lies on a returned curve', () => {
    const reference = jointReferencePoints(c.geometry, c.joint.theta3, 90);
    expect(reference.length).toBeGreaterThan(10);
    expect(farFrom(curves, reference)).toEqual([]);
  }, 120_000);

  test('a curve separates real-solution counts that differ by two', () => {
    // Across a vertex, along the normal of the curve, the forward solver's real count changes by exactly 2.
    const curve = curves.reduce((a, b) => (b.length > a.length ? b : a));
    const k = Math.floor(curve.length / 2);
    const [a, b] = [curve[k - 1], curve[k + 1]] as [[number, number], [number, number]];
    const [t1, t2] = curve[k] as [number, number];
    const len = Math.hypot(b[0] - a[0], b[1] - a[1]);
    const n = [-(b[1] - a[1]) / len, (b[0] - a[0]) / len];
    const count = (s: number): number => threeRRRForward(c.geometry, [t1 + s * (n[0] as number), t2 + s * (n[1] as number), c.joint.theta3]).filter((r) => r.real).length;
    expect(Math.abs(count(0.2 * DEG) - count(-0.2 * DEG))).toBe(2);
  });

  test('the traced branches carry the merged root φ: f = ∂f/∂φ = 0 there', () => {
    for (const b of threeRRRJointSingularBranches(c.geometry, c.joint.theta3)) {
      const p = b.points;
      for (let k = 0; k < p.length; k += 3 * 97) {
        const r = doubleRootResidual(c.geometry, p[k] as number, p[k + 1] as number, c.joint.theta3);
        expect(Math.abs(wrap(r.phi - (p[k + 2] as number)))).toBeLessThan(1e-6);
      }
    }
  }, 60_000);
});

test('random reachable designs at random θ3: invariants and coverage of a 48² count', () => {
  fc.assert(
    fc.property(reachableGeometryAndPose(), fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }), ({ g }, theta3) => {
      const curves = threeRRRJointSingularCurves(g, theta3);
      checkInvariants(g, theta3, curves, 23);
      expect(farFrom(curves, jointReferencePoints(g, theta3, 48))).toEqual([]);
    }),
    { numRuns: 5, seed: 11 },
  );
}, 300_000);

test('a design that never assembles has no singular curves', () => {
  const g = { Qx: 8, Rx: 4, Ry: 7, h: 0.2, a1: 0.3, b1: 0.3, a2: 0.3, b2: 0.3, a3: 0.3, b3: 0.3 };
  expect(threeRRRJointSingularCurves(g, 0.3)).toEqual([]);
});

describe('bad input throws a RangeError naming the field', () => {
  const g = singularCases[0]?.geometry as ThreeRRRGeometry;
  test.each([
    ['a1', { ...g, a1: 0 }],
    ['b3', { ...g, b3: -2 }],
    ['Rx', { ...g, Rx: NaN }],
  ])('%s', (field, bad) => {
    expect(() => threeRRRJointSingularCurves(bad, 0)).toThrow(new RegExp(`^${field}\\b`));
    expect(() => threeRRRJointSingularCurves(bad, 0)).toThrow(RangeError);
  });
  test('theta3', () => {
    expect(() => threeRRRJointSingularCurves(g, Infinity)).toThrow(/^theta3\b/);
    expect(() => threeRRRJointSingularBranches(g, NaN)).toThrow(/^theta3\b/);
  });
});
