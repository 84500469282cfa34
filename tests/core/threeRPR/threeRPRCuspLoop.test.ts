// Following a 3-RPR solution along (ρ1, ρ2) and going round the cusps of a slice: the loop's shape and, by the test's own continuation, that it exchanges the horn's outer solutions without a singularity; the input rules.
import { describe, expect, test } from 'vitest';
import {
  CUSP_LOOP_MIN_TYPE2,
  THREE_RPR_PRESETS,
  threeRPRCuspAxis,
  threeRPRCuspLoop,
  threeRPRCusps,
  threeRPRFollowRoot,
  threeRPRForward,
  type ThreeRPRPreset,
} from '../../../src/core';
import { angleDistance, follow } from './threeRPRTestUtils';

const literature = THREE_RPR_PRESETS.find((p) => p.id === 'literature') as ThreeRPRPreset;
const g = literature.geometry;
const rho3 = literature.rho[2];

describe('threeRPRCuspLoop', () => {
  const cusps = threeRPRCusps(g, rho3);
  test.each(cusps.map((c, i) => [i, c] as const))('cusp %i: a loop, when there is one, is a closed counter-clockwise circle in the stroke that exchanges the outer solutions', (_i, cusp) => {
    const loop = threeRPRCuspLoop(g, rho3, cusp);
    if (!loop) return;
    const pts = loop.points;
    expect(pts[0]).toEqual(pts[pts.length - 1]);
    const step = ((0.5 * Math.PI) / 180) * ((g.rmax - g.rmin) / (2 * Math.PI));
    let area = 0;
    for (let k = 0; k + 1 < pts.length; k++) {
      const [a1, a2] = pts[k] as [number, number], [b1, b2] = pts[k + 1] as [number, number];
      expect(Math.hypot(b1 - a1, b2 - a2)).toBeLessThanOrEqual(step * 1.0001);
      expect(Math.abs(Math.hypot(a1 - cusp.rho1, a2 - cusp.rho2) - loop.radius)).toBeLessThan(1e-12 * g.rmax);
      area += a1 * b2 - b1 * a2;
    }
    expect(area).toBeGreaterThan(0);
    // It starts on the horn's axis, inside the horn: three real roots near the cusp's φ there.
    const axis = threeRPRCuspAxis(g, rho3, cusp);
    expect(axis).toEqual(loop.axis);
    const [s1, s2] = pts[0] as [number, number];
    expect(Math.abs(s1 - cusp.rho1 - loop.radius * loop.axis[0])).toBeLessThan(1e-12);
    const start = threeRPRForward(g, [s1, s2, rho3]).filter((r) => r.real).reduce((a, b) => (angleDistance(b.phi.re, loop.startPhi) < angleDistance(a.phi.re, loop.startPhi) ? b : a));
    const round = follow(g, rho3, pts, start);
    expect(round.real).toBe(true);
    expect(round.minType2).toBeGreaterThanOrEqual(CUSP_LOOP_MIN_TYPE2);
    expect(angleDistance(round.last.phi.re, loop.endPhi)).toBeLessThan(1e-6);
    expect(angleDistance(loop.startPhi, loop.endPhi)).toBeGreaterThan(1e-3);
  });

  test('five of the literature slice’s six cusps have a loop within the stroke', () => {
    expect(cusps.filter((c) => threeRPRCuspLoop(g, rho3, c) !== null).length).toBeGreaterThanOrEqual(5);
  });
});

describe('threeRPRFollowRoot', () => {
  test('along a straight path the followed root ends on a root of the forward problem there, and back again to where it started', () => {
    const path: [number, number][] = [[1.498, 1.538], [1.7, 1.3], [1.2, 1.9]];
    const out = threeRPRFollowRoot(g, rho3, path, literature.phi);
    expect(out.tracked).toBe(true);
    const end = out.phi[out.phi.length - 1] as number;
    expect(threeRPRForward(g, [1.2, 1.9, rho3]).some((r) => angleDistance(r.phi.re, end) < 1e-9)).toBe(true);
    const back = threeRPRFollowRoot(g, rho3, [...path].reverse(), end);
    expect(angleDistance(back.phi[back.phi.length - 1] as number, out.phi[0] as number)).toBeLessThan(1e-9);
  });

  test('RangeError naming a bad path, φ0, ρ3 or cusp', () => {
    expect(() => threeRPRFollowRoot(g, rho3, [], 0)).toThrow(/^path\b/);
    expect(() => threeRPRFollowRoot(g, rho3, [[1, NaN]], 0)).toThrow(/^path\[0\]\[1\]/);
    expect(() => threeRPRFollowRoot(g, rho3, [[1, 1]], NaN)).toThrow(/^phi0\b/);
    expect(() => threeRPRFollowRoot(g, -1, [[1, 1]], 0)).toThrow(/^rho3\b/);
    expect(() => threeRPRCuspLoop(g, rho3, { rho1: NaN, rho2: 1, phi: 0 })).toThrow(/^cusp\.rho1\b/);
  });
});
