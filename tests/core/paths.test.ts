// Path definitions and sampling (issue 13 §1): ends, arc length, φ interpolation, table paths, and RangeErrors naming the field.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { fiveBarInversePath, fiveBarInverseSolver, trackedPath, jointPathFunction, pathParameters, shapeSampler, tablePathFunction, taskPathFunction, threeRRRForwardPath, type Vec2 } from '../../src/core';
import { uniformArb } from './fiveBar/fiveBarArbitraries';

const pointArb = fc.record({ x: uniformArb(-5, 5), y: uniformArb(-5, 5) });
const dist = (a: Vec2, b: Vec2): number => Math.hypot(a.x - b.x, a.y - b.y);

describe('shapes', () => {
  test('a segment runs from its start to its end at constant speed', () => {
    fc.assert(
      fc.property(pointArb, pointArb, uniformArb(0, 1), (from, to, s) => {
        const at = shapeSampler({ kind: 'segment', from, to });
        expect(at(0)).toEqual(from);
        expect(dist(at(1), to)).toBeLessThan(1e-12);
        expect(Math.abs(dist(at(s), from) - s * dist(from, to))).toBeLessThan(1e-9);
      }),
      { seed: 131, numRuns: 200 },
    );
  });

  test('a circle starts and ends at its start point, stays at its radius and turns the given way', () => {
    fc.assert(
      fc.property(pointArb, pointArb, fc.boolean(), (centre, start, ccw) => {
        fc.pre(dist(centre, start) > 1e-3);
        const at = shapeSampler({ kind: 'circle', centre, start, direction: ccw ? 1 : -1 });
        expect(at(0)).toEqual(start);
        expect(at(1)).toEqual(start);
        const r = dist(centre, start);
        for (const s of [0.1, 0.25, 0.5, 0.9]) expect(Math.abs(dist(at(s), centre) - r)).toBeLessThan(1e-9 * Math.max(1, r));
        // A quarter turn: cross(start − centre, at(¼) − centre) = ±r².
        const a = at(0.25);
        const turn = (start.x - centre.x) * (a.y - centre.y) - (start.y - centre.y) * (a.x - centre.x);
        expect(Math.abs(turn - (ccw ? 1 : -1) * r * r)).toBeLessThan(1e-9 * Math.max(1, r * r));
      }),
      { seed: 132, numRuns: 200 },
    );
  });

  test('a polyline is sampled by arc length: s is the fraction of the length travelled', () => {
    fc.assert(
      fc.property(fc.array(pointArb, { minLength: 2, maxLength: 12 }), uniformArb(0, 1), (points, s) => {
        const total = points.slice(1).reduce((sum, p, i) => sum + dist(points[i] as Vec2, p), 0);
        fc.pre(total > 1e-6);
        const at = shapeSampler({ kind: 'polyline', points });
        expect(dist(at(1), points[points.length - 1] as Vec2)).toBeLessThan(1e-9);
        // Walk the polyline to the arc length s·total independently.
        let left = s * total, expected = points[0] as Vec2;
        for (let i = 1; i < points.length; i++) {
          const a = points[i - 1] as Vec2, b = points[i] as Vec2, piece = dist(a, b);
          if (left <= piece && piece > 0) {
            expected = { x: a.x + (left / piece) * (b.x - a.x), y: a.y + (left / piece) * (b.y - a.y) };
            break;
          }
          left -= piece;
          expected = b;
        }
        expect(dist(at(s), expected)).toBeLessThan(1e-9 * Math.max(1, total));
      }),
      { seed: 133, numRuns: 200 },
    );
  });
});

describe('path functions', () => {
  test('φ goes linearly between the ends of a task path (held when they are equal, 0 when absent)', () => {
    const held = taskPathFunction({ shape: { kind: 'segment', from: { x: 0, y: 0 }, to: { x: 1, y: 0 } }, phi: [0.3, 0.3] });
    const turning = taskPathFunction({ shape: { kind: 'segment', from: { x: 0, y: 0 }, to: { x: 1, y: 0 } }, phi: [0.2, 4] });
    const none = taskPathFunction({ shape: { kind: 'segment', from: { x: 0, y: 0 }, to: { x: 1, y: 0 } } });
    for (const s of [0, 0.3, 1]) {
      expect(held(s)[2]).toBe(0.3);
      expect(Math.abs((turning(s)[2] as number) - (0.2 + 3.8 * s))).toBeLessThan(1e-15);
      expect(none(s)[2]).toBe(0);
    }
  });

  test('a joint path is linear in every angle, taken literally (not the short way round)', () => {
    const f = jointPathFunction({ from: [3, -3, 0], to: [-3, 3, 1] }, 3);
    expect(f(0.5)).toEqual([0, 0, 0.5]);
    expect(f(1)).toEqual([-3, 3, 1]);
  });

  test('a table path interpolates its rows linearly in s and holds its end rows outside', () => {
    const f = tablePathFunction([0, 0.5, 2], [[0, 0], [1, 2], [4, 2]]);
    expect(f(-1)).toEqual([0, 0]);
    expect(f(0.25)).toEqual([0.5, 1]);
    expect(f(1.25)).toEqual([2.5, 2]);
    expect(f(3)).toEqual([4, 2]);
  });

  test('evenly spaced parameters from 0 to exactly 1', () => {
    const s = pathParameters(7);
    expect(s).toHaveLength(7);
    expect(s[0]).toBe(0);
    expect(s[6]).toBe(1);
    s.slice(1).forEach((v, i) => {
      expect(Math.abs(v - (s[i] as number) - 1 / 6)).toBeLessThan(1e-15);
    });
  });
});

describe('bad input throws a RangeError naming the field', () => {
  const g = { b: 1, L1: 1, L2: 1.2, L3: 1.2, L4: 1 };
  const segment = (to: Vec2): Parameters<typeof fiveBarInversePath>[1] => ({ shape: { kind: 'segment', from: { x: 0, y: 1 }, to } });
  test.each([
    ['path.to.x', () => fiveBarInversePath(g, segment({ x: Number.NaN, y: 0 }), [1, 1], 10)],
    ['path.points[1].y', () => fiveBarInversePath(g, { shape: { kind: 'polyline', points: [{ x: 0, y: 0 }, { x: 1, y: Infinity }] } }, [1, 1], 10)],
    ['path.points', () => fiveBarInversePath(g, { shape: { kind: 'polyline', points: [{ x: 0, y: 0 }] } }, [1, 1], 10)],
    ['path.start', () => fiveBarInversePath(g, { shape: { kind: 'circle', centre: { x: 1, y: 1 }, start: { x: 1, y: 1 }, direction: 1 } }, [1, 1], 10)],
    ['path.phi[1]', () => fiveBarInversePath(g, { ...segment({ x: 1, y: 1 }), phi: [0, Number.NaN] }, [1, 1], 10)],
    ['count', () => fiveBarInversePath(g, segment({ x: 1, y: 1 }), [1, 1], 1)],
    ['count', () => fiveBarInversePath(g, segment({ x: 1, y: 1 }), [1, 1], 100_001)],
    ['workingModes[1]', () => fiveBarInversePath(g, segment({ x: 1, y: 1 }), [1, 0 as 1], 10)],
    ['L2', () => fiveBarInversePath({ ...g, L2: -1 }, segment({ x: 1, y: 1 }), [1, 1], 10)],
    ['path.from', () => threeRRRForwardPath({ Qx: 2, Rx: 1, Ry: 1.75, h: 0.7, a1: 0.8, b1: 0.8, a2: 0.8, b2: 0.8, a3: 0.8, b3: 0.8 }, { from: [0, 0], to: [0, 0, 0] }, 0, 10)],
    ['path.to[2]', () => threeRRRForwardPath({ Qx: 2, Rx: 1, Ry: 1.75, h: 0.7, a1: 0.8, b1: 0.8, a2: 0.8, b2: 0.8, a3: 0.8, b3: 0.8 }, { from: [0, 0, 0], to: [0, 0, Number.NaN] }, 0, 10)],
    ['s[2]', () => tablePathFunction([0, 1, 0.5], [[0], [1], [2]])],
    ['rows[1][0]', () => tablePathFunction([0, 1], [[0], [Number.NaN]])],
    ['parameters[2]', () => trackedPath(fiveBarInverseSolver(g, () => [0, 1], [1, 1]), [0, 0.5, 0.25])],
    ['parameters[1]', () => trackedPath(fiveBarInverseSolver(g, () => [0, 1], [1, 1]), [0, Number.NaN])],
  ])('%s', (field, call) => {
    expect(call).toThrow(RangeError);
    expect(call).toThrow(field);
  });
});
