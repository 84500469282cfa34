// Going around a cusp of the 3RRR slice: the loop's shape, and — by the test's own continuation on the forward solver — that the followed solution comes back as the other outer solution of the horn, real and non-singular all along.
import { describe, expect, test } from 'vitest';
import {
  CUSP_LOOP_MIN_TYPE2,
  threeRRRCuspAxis,
  threeRRRCuspLoop,
  threeRRRCusps,
  threeRRRFollowRoot,
  threeRRRForward,
  threeRRRJacobians,
  type ThreeRRRCuspLoop,
  type ThreeRRRGeometry,
} from '../../../src/core';
import { DEG, singularCases, wrap } from './threeRRRSingularReference';

/** The design of the cusp-loop preset: the symmetric six-real design (equilateral base of side 1), slice θ3 = 2.2807. */
const cuspDesign = singularCases.find((c) => c.name === 'six-real') as (typeof singularCases)[number];

/**
 * The test's own continuation: the forward solver at steps along the path, each step halved until the root nearest
 * the last one — in φ and in G, since with equal distal bars distinct assemblies share φ along whole curves — is at
 * most a fifth as far as any other root (so it cannot swap with a neighbour), recording whether the followed root
 * stayed real and its smallest |type2|.
 */
function follow(g: ThreeRRRGeometry, theta3: number, path: readonly [number, number][], phi0: number): { phi: number; real: boolean; minType2: number } {
  let [t1, t2] = path[0] as [number, number];
  const first = threeRRRForward(g, [t1, t2, theta3]).reduce((a, b) => (Math.abs(wrap(b.phi.re - phi0)) + Math.abs(b.phi.im) < Math.abs(wrap(a.phi.re - phi0)) + Math.abs(a.phi.im) ? b : a));
  let last = first;
  let real = first.real, minType2 = Infinity;
  const scale = Math.max(g.h, g.b1, g.b2, g.b3);
  for (const [e1, e2] of path.slice(1)) {
    const d1 = wrap(e1 - t1), d2 = wrap(e2 - t2);
    let done = 0, h = 1;
    while (done < 1) {
      const next = Math.min(1, done + h);
      const theta: [number, number, number] = [t1 + next * d1, t2 + next * d2, theta3];
      const distance = (r: typeof last): number =>
        Math.hypot(wrap(r.phi.re - last.phi.re), r.phi.im - last.phi.im, (r.pose.x - last.pose.x) / scale, (r.pose.y - last.pose.y) / scale);
      const roots = threeRRRForward(g, theta).map((r) => ({ r, d: distance(r) })).sort((a, b) => a.d - b.d);
      const [best, second] = roots as [(typeof roots)[number], (typeof roots)[number]];
      if (best.d > 0.2 * second.d) {
        h /= 2;
        expect(h, 'the step did not get unambiguous').toBeGreaterThan(1e-7);
        continue;
      }
      last = best.r;
      real &&= best.r.real;
      if (best.r.real) minType2 = Math.min(minType2, Math.abs(threeRRRJacobians(g, theta, best.r.pose).type2));
      done = next;
      h = Math.min(1, 2 * h);
    }
    t1 += d1;
    t2 += d2;
  }
  return { phi: last.phi.re, real, minType2 };
}

const realCount = (g: ThreeRRRGeometry, theta3: number, [t1, t2]: [number, number]): number =>
  threeRRRForward(g, [t1, t2, theta3]).filter((r) => r.real).length;

describe('every cusp of the six-real design at θ3 = 2.2807', () => {
  const { geometry: g, joint } = cuspDesign;
  const cusps = threeRRRCusps(g, joint.theta3);
  const loops = cusps.map((c) => threeRRRCuspLoop(g, joint.theta3, c));

  test('has a loop', () => {
    expect(cusps.length).toBeGreaterThanOrEqual(4);
    expect(loops.every((l) => l !== null)).toBe(true);
  });

  test.each(loops.map((l, i) => [i, l as ThreeRRRCuspLoop] as const))('loop %i: a closed circle about the cusp from its horn, ≤ 0.5° steps', (_, loop) => {
    const first = loop.points[0] as [number, number], last = loop.points[loop.points.length - 1] as [number, number];
    expect(last).toEqual(first);
    const axis = threeRRRCuspAxis(g, joint.theta3, loop.cusp) as [number, number];
    expect(wrap(first[0] - loop.cusp.theta1)).toBeCloseTo(loop.radius * axis[0], 12);
    expect(wrap(first[1] - loop.cusp.theta2)).toBeCloseTo(loop.radius * axis[1], 12);
    loop.points.forEach(([t1, t2], k) => {
      expect(Math.hypot(wrap(t1 - loop.cusp.theta1), wrap(t2 - loop.cusp.theta2))).toBeCloseTo(loop.radius, 12);
      const next = loop.points[k + 1];
      if (next) expect(Math.hypot(wrap(next[0] - t1), wrap(next[1] - t2))).toBeLessThanOrEqual(0.5 * DEG + 1e-12);
    });
  });

  test.each(loops.map((l, i) => [i, l as ThreeRRRCuspLoop] as const))('loop %i crosses singular curves exactly twice, leaving the horn and coming back', (_, loop) => {
    const counts = loop.points.map((p) => realCount(g, joint.theta3, p));
    const changes = counts.filter((v, k) => k > 0 && v !== counts[k - 1]).length;
    expect(changes).toBe(2);
    // The start is inside the horn: two more real solutions than on the far side of the loop.
    expect((counts[0] as number) - (counts[Math.floor(counts.length / 2)] as number)).toBe(2);
  });

  test.each(loops.map((l, i) => [i, l as ThreeRRRCuspLoop] as const))('loop %i: the followed solution comes back as the other outer one, real and non-singular all along', (_, loop) => {
    const own = follow(g, joint.theta3, loop.points, loop.startPhi);
    expect(own.real).toBe(true);
    expect(own.minType2).toBeGreaterThanOrEqual(CUSP_LOOP_MIN_TYPE2);
    expect(Math.abs(wrap(own.phi - loop.endPhi))).toBeLessThan(1e-7);
    expect(Math.abs(wrap(loop.endPhi - loop.startPhi))).toBeGreaterThan(0.05);
    // Both are real solutions at the start point (the same cranks): a change of assembly mode.
    const start = loop.points[0] as [number, number];
    const reals = threeRRRForward(g, [start[0], start[1], joint.theta3]).filter((r) => r.real).map((r) => r.phi.re);
    for (const phi of [loop.startPhi, loop.endPhi]) expect(Math.min(...reals.map((r) => Math.abs(wrap(r - phi))))).toBeLessThan(1e-9);
    // The core's own follower agrees with the test's.
    const core = threeRRRFollowRoot(g, joint.theta3, loop.points, loop.startPhi);
    expect(core.tracked && core.real).toBe(true);
    expect(Math.abs(wrap((core.phi[core.phi.length - 1] as number) - loop.endPhi))).toBeLessThan(1e-9);
    expect(core.minType2).toBeCloseTo(loop.minType2, 12);
  }, 60_000);
});

test('following a root out along a path and back returns it to itself', () => {
  const { geometry: g, joint } = cuspDesign;
  const c = threeRRRCusps(g, joint.theta3)[0] as { theta1: number; theta2: number; phi: number };
  const loop = threeRRRCuspLoop(g, joint.theta3, c) as ThreeRRRCuspLoop;
  // A third of the way round: across the first branch, where the other two solutions meet.
  const path = loop.points.slice(0, Math.floor(loop.points.length / 3));
  const out = threeRRRFollowRoot(g, joint.theta3, path, loop.startPhi);
  const back = threeRRRFollowRoot(g, joint.theta3, [...path].reverse(), out.phi[out.phi.length - 1] as number);
  expect(out.phi.length).toBe(path.length);
  expect(out.tracked && back.tracked).toBe(true);
  expect(Math.abs(wrap((back.phi[back.phi.length - 1] as number) - loop.startPhi))).toBeLessThan(1e-9);
});

describe('bad input throws a RangeError naming the field', () => {
  const g = cuspDesign.geometry;
  test('follow', () => {
    expect(() => threeRRRFollowRoot(g, 0, [], 0)).toThrow(/^path\b/);
    expect(() => threeRRRFollowRoot(g, 0, [[0, NaN]], 0)).toThrow(/^path\[0\]\[1\]/);
    expect(() => threeRRRFollowRoot(g, 0, [[0, 0]], NaN)).toThrow(/^phi0\b/);
  });
  test('loop', () => {
    expect(() => threeRRRCuspLoop(g, 0, { theta1: 0, theta2: NaN, phi: 0 })).toThrow(/^cusp\.theta2\b/);
    expect(() => threeRRRCuspLoop({ ...g, a3: 0 }, 0, { theta1: 0, theta2: 0, phi: 0 })).toThrow(/^a3\b/);
  });
});
