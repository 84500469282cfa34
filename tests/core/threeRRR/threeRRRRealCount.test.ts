// The real-solution count grid of the 3RRR joint-space slice: laid out as documented, equal to the forward solver's count, and to an independent sign-change count of the closure wherever that one is unambiguous.
import { describe, expect, test } from 'vitest';
import { realCountGridAngle, threeRRRForward, threeRRRRealCountGrid, type ThreeRRRGeometry } from '../../../src/core';
import { referenceRealCount, singularCases, type SingularCase } from './threeRRRSingularReference';

describe.each(singularCases)('reference design "$name"', (c) => {
  const n = 64;
  const counts = threeRRRRealCountGrid(c.geometry, c.joint.theta3, n);
  const at = (i: number): number => -Math.PI + ((i + 0.5) * 2 * Math.PI) / n;

  test('n² entries, each 0, 2, 4 or 6 (complex roots come in pairs)', () => {
    expect(counts.length).toBe(n * n);
    expect([...new Set(counts)].every((v) => [0, 2, 4, 6].includes(v))).toBe(true);
  });

  test('entry j·n + i is the forward solver’s real count at θ1 = angle(i), θ2 = angle(j)', () => {
    expect(realCountGridAngle(n, 5)).toBeCloseTo(at(5), 15);
    for (const [i, j] of [[0, 0], [63, 0], [0, 63], [17, 40], [40, 17], [31, 32]] as const) {
      const real = threeRRRForward(c.geometry, [at(i), at(j), c.joint.theta3]).filter((r) => r.real).length;
      expect(counts[j * n + i]).toBe(real);
    }
  });

  test('agrees with an independent sign-change count of the closure wherever that one is stable', () => {
    let compared = 0;
    for (let j = 0; j < n; j += 3) {
      for (let i = 0; i < n; i += 3) {
        const own = referenceRealCount(c.geometry, at(i), at(j), c.joint.theta3, 720);
        // Near a double root a sign-change count depends on its sampling: compare only where two samplings agree.
        if (own !== referenceRealCount(c.geometry, at(i), at(j), c.joint.theta3, 2880)) continue;
        expect(counts[j * n + i], `node (${i}, ${j})`).toBe(own);
        compared++;
      }
    }
    expect(compared).toBeGreaterThan(400);
  }, 60_000);

  test('a fresh array each call: changing it does not change the next answer', () => {
    const first = threeRRRRealCountGrid(c.geometry, c.joint.theta3, n);
    first.fill(9);
    expect(threeRRRRealCountGrid(c.geometry, c.joint.theta3, n)).toEqual(counts);
  });
});

test('the symmetric design has regions of every count 0, 2, 4 and 6', () => {
  const c = singularCases.find((s) => s.name === 'six-real') as SingularCase;
  expect([...new Set(threeRRRRealCountGrid(c.geometry, c.joint.theta3, 128))].sort()).toEqual([0, 2, 4, 6]);
});

describe('bad input throws a RangeError naming the field', () => {
  const g = singularCases[0]?.geometry as ThreeRRRGeometry;
  test.each([[1], [1.5], [2000], [NaN]])('n = %s', (n) => {
    expect(() => threeRRRRealCountGrid(g, 0, n)).toThrow(/^n\b/);
  });
  test('theta3 and the geometry', () => {
    expect(() => threeRRRRealCountGrid(g, NaN, 8)).toThrow(/^theta3\b/);
    expect(() => threeRRRRealCountGrid({ ...g, b1: 0 }, 0, 8)).toThrow(/^b1\b/);
  });
});
