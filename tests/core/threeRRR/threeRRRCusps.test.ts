// 3RRR cusps of the joint-space slice: every reference cusp found to 1e-9, every cusp a genuine triple root of the test's own closure, on a singular curve, with three real solutions inside its horn and one outside.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { threeRRRCuspAxis, threeRRRCusps, threeRRRForward, threeRRRJointSingularCurves, threeRRRNearestCusp, type ThreeRRRGeometry } from '../../../src/core';
import { closureCoefficients, closureMax, DEG, jointLines, polylineDistance, singularCases, trigDerivative, wrap, wrappedMetric } from './threeRRRSingularReference';
import { reachableGeometryAndPose } from './threeRRRTestUtils';

type Cusp = { theta1: number; theta2: number; phi: number };

/** A genuine triple root: f, f′ ≤ 1e-9 and f″ ≤ 1e-6 of max |f|, by the test's own closure (root gaps are not tested: a triple root splits like ∛ of the error). */
function checkTripleRoot(g: ThreeRRRGeometry, theta3: number, c: Cusp): void {
  const coefficients = closureCoefficients(g, c.theta1, c.theta2, theta3);
  const M = closureMax(coefficients);
  expect(Math.abs(trigDerivative(coefficients, c.phi, 0)) / M).toBeLessThanOrEqual(1e-9);
  expect(Math.abs(trigDerivative(coefficients, c.phi, 1)) / M).toBeLessThanOrEqual(1e-9);
  expect(Math.abs(trigDerivative(coefficients, c.phi, 2)) / M).toBeLessThanOrEqual(1e-6);
  expect([c.theta1, c.theta2, c.phi].every((a) => a > -Math.PI && a <= Math.PI)).toBe(true);
}

/** Real forward solutions within 0.06 rad of φ at (θ1, θ2). */
const realNear = (g: ThreeRRRGeometry, theta3: number, t1: number, t2: number, phi: number): number =>
  threeRRRForward(g, [t1, t2, theta3]).filter((r) => r.real && Math.abs(wrap(r.phi.re - phi)) < 0.06).length;

describe.each(singularCases)('reference design "$name"', (c) => {
  const cusps = threeRRRCusps(c.geometry, c.joint.theta3);

  test('every reference cusp is found to 1e-9 rad', () => {
    for (const r of c.joint.cusps) {
      const d = Math.min(...cusps.map((q) => Math.max(Math.abs(wrap(q.theta1 - r.theta1)), Math.abs(wrap(q.theta2 - r.theta2)), Math.abs(wrap(q.phi - r.phi)))));
      expect(d).toBeLessThanOrEqual(1e-9);
    }
  });

  test('every cusp is a triple root of the closure and lies on a singular curve', () => {
    const lines = jointLines(threeRRRJointSingularCurves(c.geometry, c.joint.theta3));
    for (const q of cusps) {
      checkTripleRoot(c.geometry, c.joint.theta3, q);
      expect(polylineDistance({ x: q.theta1, y: q.theta2 }, lines, wrappedMetric).vertex).toBeLessThanOrEqual(1 * DEG);
    }
  });

  test('inside the horn three real solutions meet at the cusp, outside only one of them is near', () => {
    for (const q of cusps) {
      const axis = threeRRRCuspAxis(c.geometry, c.joint.theta3, q);
      expect(axis).not.toBeNull();
      if (!axis) continue;
      const s = 0.005 * DEG;
      expect(realNear(c.geometry, c.joint.theta3, q.theta1 + s * axis[0], q.theta2 + s * axis[1], q.phi)).toBe(3);
      expect(realNear(c.geometry, c.joint.theta3, q.theta1 - s * axis[0], q.theta2 - s * axis[1], q.phi)).toBe(1);
    }
  });

  test('the nearest cusp to a point is one of the cusps, the closest', () => {
    const nearest = threeRRRNearestCusp(c.geometry, c.joint.theta3, 0, 0);
    if (cusps.length === 0) expect(nearest).toBeNull();
    else {
      const d = (q: Cusp): number => Math.hypot(wrap(q.theta1), wrap(q.theta2));
      expect(d(nearest as Cusp)).toBeCloseTo(Math.min(...cusps.map(d)), 12);
    }
  });
});

test('random reachable designs at random θ3: every cusp is a triple root', () => {
  let found = 0;
  fc.assert(
    fc.property(reachableGeometryAndPose(), fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }), ({ g }, theta3) => {
      for (const q of threeRRRCusps(g, theta3)) {
        checkTripleRoot(g, theta3, q);
        found++;
      }
    }),
    { numRuns: 6, seed: 3 },
  );
  // The property is not empty: these designs and slices do have cusps.
  expect(found).toBeGreaterThan(0);
}, 300_000);

test('a slice with no cusps, and a design that never assembles, return []', () => {
  const none = singularCases.find((c) => c.joint.cusps.length === 0);
  if (none) expect(threeRRRCusps(none.geometry, none.joint.theta3)).toEqual([]);
  expect(threeRRRCusps({ Qx: 8, Rx: 4, Ry: 7, h: 0.2, a1: 0.3, b1: 0.3, a2: 0.3, b2: 0.3, a3: 0.3, b3: 0.3 }, 1)).toEqual([]);
});

describe('bad input throws a RangeError naming the field', () => {
  const g = singularCases[0]?.geometry as ThreeRRRGeometry;
  test.each([
    ['h', { ...g, h: -1 }],
    ['Qx', { ...g, Qx: NaN }],
  ])('%s', (field, bad) => {
    expect(() => threeRRRCusps(bad, 0)).toThrow(new RegExp(`^${field}\\b`));
  });
  test('theta3 and the nearest-cusp point', () => {
    expect(() => threeRRRCusps(g, NaN)).toThrow(/^theta3\b/);
    expect(() => threeRRRNearestCusp(g, 0, Infinity, 0)).toThrow(/^theta1\b/);
  });
});
