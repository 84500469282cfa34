// Five-bar input rules: non-finite numbers and non-positive lengths throw a RangeError naming the field; unreachable input gives [], never NaN.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import {
  FIVE_BAR_WORKING_MODES,
  fiveBarForward,
  fiveBarInverse,
  fiveBarJacobians,
  fiveBarJointSingularCurves,
  fiveBarTaskSingularCurves,
  fiveBarWorkspace,
  type FiveBarGeometry,
} from '../../../src/core';
import { angleArb, geometryArb, namedGeometries } from './fiveBarArbitraries';

const good: FiveBarGeometry = { b: 1, L1: 1, L2: 1.2, L3: 1.2, L4: 1 };
const P = { x: 0.5, y: 1.5 };

/** Every public five-bar entry point, called with a geometry and otherwise valid inputs. */
const callers: [string, (g: FiveBarGeometry) => unknown][] = [
  ['fiveBarForward', (g) => fiveBarForward(g, 0.3, 1.2)],
  ['fiveBarInverse', (g) => fiveBarInverse(g, P)],
  ['fiveBarJacobians', (g) => fiveBarJacobians(g, 0.3, 1.2, P)],
  ['fiveBarWorkspace', (g) => fiveBarWorkspace(g)],
  ['fiveBarJointSingularCurves', (g) => fiveBarJointSingularCurves(g)],
  ['fiveBarTaskSingularCurves', (g) => fiveBarTaskSingularCurves(g, [1, 1])],
];
const badGeometries: [keyof FiveBarGeometry, number][] = [
  ...(['b', 'L1', 'L2', 'L3', 'L4'] as const).flatMap((field) =>
    [Number.NaN, Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY].map((v): [keyof FiveBarGeometry, number] => [field, v]),
  ),
  ...(['L1', 'L2', 'L3', 'L4'] as const).flatMap((field) => [0, -0, -1].map((v): [keyof FiveBarGeometry, number] => [field, v])),
];

describe('five-bar input rules', () => {
  describe.each(callers)('%s', (_, call) => {
    test.each(badGeometries)('%s = %f throws a RangeError naming it', (field, value) => {
      expect(() => call({ ...good, [field]: value })).toThrow(RangeError);
      expect(() => call({ ...good, [field]: value })).toThrow(new RegExp(`^${field} `));
    });
    test('a valid geometry does not throw', () => {
      expect(() => call(good)).not.toThrow();
    });
  });

  test('a negative or zero base b is allowed', () => {
    expect(() => fiveBarForward({ ...good, b: -1 }, 0, 0)).not.toThrow();
    expect(() => fiveBarForward({ ...good, b: 0 }, 0, 0)).not.toThrow();
  });

  const badNumbers = [Number.NaN, Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY];
  test.each(badNumbers)('non-finite joint angles and positions (%f) throw a RangeError naming the field', (v) => {
    expect(() => fiveBarForward(good, v, 0)).toThrow(/^theta1 /);
    expect(() => fiveBarForward(good, 0, v)).toThrow(/^theta2 /);
    expect(() => fiveBarInverse(good, { x: v, y: 0 })).toThrow(/^x /);
    expect(() => fiveBarInverse(good, { x: 0, y: v })).toThrow(/^y /);
    expect(() => fiveBarJacobians(good, v, 0, P)).toThrow(/^theta1 /);
    expect(() => fiveBarJacobians(good, 0, 0, { x: 0, y: v })).toThrow(/^y /);
    expect(() => fiveBarInverse(good, { x: v, y: 0 })).toThrow(RangeError);
  });

  test('a point beyond either chain\'s reach gives [] and never NaN', () => {
    fc.assert(
      fc.property(geometryArb, angleArb, fc.double({ min: 1.0001, max: 10, noNaN: true }), (g, direction, factor) => {
        const reach = Math.abs(g.b) + g.L1 + g.L2 + g.L3 + g.L4;
        expect(fiveBarInverse(g, { x: factor * reach * Math.cos(direction), y: factor * reach * Math.sin(direction) })).toEqual([]);
      }),
      { numRuns: 500 },
    );
  });

  test('joint angles whose loop cannot close give []', () => {
    // B1 and B2 are 4 apart and the distal bars reach 2.4 together.
    expect(fiveBarForward(good, Math.PI, 0)).toEqual([]);
    // Within 0.2 of A1 lies in the hole of chain 1's annulus (|L1 − L2| = 0.2).
    expect(fiveBarInverse(good, { x: 0.05, y: 0.05 })).toEqual([]);
  });

  test('random inputs never produce NaN: results are [] or finite', () => {
    fc.assert(
      fc.property(geometryArb, angleArb, angleArb, fc.double({ min: -8, max: 8, noNaN: true }), fc.double({ min: -8, max: 8, noNaN: true }), (g, t1, t2, x, y) => {
        for (const p of fiveBarForward(g, t1, t2)) expect(Number.isFinite(p.x) && Number.isFinite(p.y)).toBe(true);
        for (const [a, b] of fiveBarInverse(g, { x, y })) expect(Number.isFinite(a) && Number.isFinite(b)).toBe(true);
      }),
      { numRuns: 1000 },
    );
  });

  test.each(namedGeometries)('curves of the %s design contain no NaN', (_, g) => {
    const points = [
      ...fiveBarWorkspace(g).flatMap((arc) => [arc.start, arc.end, arc.radius]),
      ...fiveBarJointSingularCurves(g).flatMap((c) => c.points.flatMap((p) => [p.x, p.y])),
      ...FIVE_BAR_WORKING_MODES.flatMap((m) => fiveBarTaskSingularCurves(g, m).flatMap((c) => c.points.flatMap((p) => [p.x, p.y]))),
    ];
    expect(points.length).toBeGreaterThan(0);
    expect(points.every(Number.isFinite)).toBe(true);
  });
});
