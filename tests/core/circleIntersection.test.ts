// Circle–circle intersection: both points lie on both circles, on the requested side, and misses give null.
import { describe, expect, test } from 'vitest';
import { circleIntersection, cross, distance, sub } from '../../src/core';

describe('circleIntersection', () => {
  test.each([
    [{ x: 0, y: 0 }, 1, { x: 1, y: 0 }, 1],
    [{ x: -2, y: 1 }, 3, { x: 1.5, y: -0.5 }, 2],
    [{ x: 0.3, y: 0.2 }, 0.5, { x: 0.3, y: 0.9 }, 0.4],
  ])('points lie on both circles on the requested side (%o, %f, %o, %f)', (c1, r1, c2, r2) => {
    for (const side of [1, -1] as const) {
      const p = circleIntersection(c1, r1, c2, r2, side);
      expect(p).not.toBeNull();
      if (!p) continue;
      expect(distance(p, c1)).toBeCloseTo(r1, 12);
      expect(distance(p, c2)).toBeCloseTo(r2, 12);
      expect(Math.sign(cross(sub(c2, c1), sub(p, c1)))).toBe(side);
    }
  });

  test('disjoint, nested and concentric circles do not meet', () => {
    expect(circleIntersection({ x: 0, y: 0 }, 1, { x: 3, y: 0 }, 1, 1)).toBeNull();
    expect(circleIntersection({ x: 0, y: 0 }, 3, { x: 0.5, y: 0 }, 1, 1)).toBeNull();
    expect(circleIntersection({ x: 0, y: 0 }, 1, { x: 0, y: 0 }, 1, 1)).toBeNull();
  });

  test('tangent circles give the double point', () => {
    const p = circleIntersection({ x: 0, y: 0 }, 1, { x: 2, y: 0 }, 1, 1);
    expect(p?.x).toBeCloseTo(1, 12);
    expect(p?.y).toBeCloseTo(0, 6);
  });
});
