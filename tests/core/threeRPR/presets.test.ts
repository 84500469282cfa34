// The 3-RPR presets the lab opens with (issue 22 §3), checked with the core and, for the cusp loop, with the test's own continuation on the forward solver.
import { describe, expect, test } from 'vitest';
import {
  THREE_RPR_PRESETS,
  threeRPRConditionNumber,
  threeRPRCuspLoop,
  threeRPRCusps,
  threeRPRForward,
  threeRPRNearestCusp,
  threeRPRRealCountGrid,
  threeRPRTaskSingularCurves,
  threeRPRWorkspace,
  type ForwardRoot,
  type ThreeRPRPreset,
} from '../../../src/core';
import { angleDistance, follow } from './threeRPRTestUtils';

const preset = (id: ThreeRPRPreset['id']): ThreeRPRPreset => THREE_RPR_PRESETS.find((p) => p.id === id) as ThreeRPRPreset;
const opened = (p: ThreeRPRPreset): ForwardRoot =>
  threeRPRForward(p.geometry, p.rho)
    .filter((r) => r.real)
    .reduce((a, b) => (angleDistance(b.phi.re, p.phi) < angleDistance(a.phi.re, p.phi) ? b : a));

describe('presets', () => {
  test('every preset opens unambiguously on a real posture (one real root near its φ) with its legs within the stroke', () => {
    for (const p of THREE_RPR_PRESETS) {
      for (const r of p.rho) {
        expect(r).toBeGreaterThanOrEqual(p.geometry.rmin);
        expect(r).toBeLessThanOrEqual(p.geometry.rmax);
      }
      expect(angleDistance(opened(p).phi.re, p.phi)).toBeLessThan(0.01);
      expect(threeRPRForward(p.geometry, p.rho).filter((r) => r.real && angleDistance(r.phi.re, p.phi) < 0.05)).toHaveLength(1);
    }
  });

  test('default: four real assembly modes, a well-conditioned start, a workspace crossed by type-2 curves, a slice with regions 0/2/4 and cusps with loops', () => {
    const p = preset('default');
    expect(threeRPRForward(p.geometry, p.rho).filter((r) => r.real)).toHaveLength(4);
    const root = opened(p);
    expect(threeRPRConditionNumber(p.geometry, p.rho, root.pose)).toBeLessThan(2);
    expect(threeRPRWorkspace(p.geometry, root.pose.phi).length).toBeGreaterThan(0);
    expect(threeRPRTaskSingularCurves(p.geometry, root.pose.phi).length).toBeGreaterThan(0);
    const counts = new Set(threeRPRRealCountGrid(p.geometry, p.rho[2], 64));
    for (const n of [0, 2, 4]) expect(counts.has(n)).toBe(true);
    const cusps = threeRPRCusps(p.geometry, p.rho[2]);
    expect(cusps.length).toBeGreaterThanOrEqual(2);
    for (const c of cusps) expect(threeRPRCuspLoop(p.geometry, p.rho[2], c)).not.toBeNull();
  });

  test('literature: six real assembly modes, the opened one the best conditioned, all six cusps of the ρ3 slice within the stroke', () => {
    const p = preset('literature');
    const real = threeRPRForward(p.geometry, p.rho).filter((r) => r.real);
    expect(real).toHaveLength(6);
    const kappas = real.map((r) => threeRPRConditionNumber(p.geometry, p.rho, r.pose));
    expect(threeRPRConditionNumber(p.geometry, p.rho, opened(p).pose)).toBe(Math.min(...kappas));
    expect(threeRPRCusps(p.geometry, p.rho[2])).toHaveLength(6);
  });

  test('cusp: opened at the start of the loop round the nearest cusp, on the outer solution it exchanges, real and non-singular all round', () => {
    const p = preset('cusp');
    const rho3 = p.rho[2];
    const cusp = threeRPRNearestCusp(p.geometry, rho3, p.rho[0], p.rho[1]);
    expect(cusp).not.toBeNull();
    if (!cusp) return;
    const loop = threeRPRCuspLoop(p.geometry, rho3, cusp);
    expect(loop).not.toBeNull();
    if (!loop) return;
    const [s1, s2] = loop.points[0] as [number, number];
    expect(Math.hypot(s1 - p.rho[0], s2 - p.rho[1])).toBeLessThan(1e-3);
    expect(angleDistance(loop.startPhi, p.phi)).toBeLessThan(1e-3);
    // From the preset's own posture onto the loop's start, then once round, by the test's own continuation.
    const start = opened(p);
    const path: [number, number][] = [[p.rho[0], p.rho[1]], [s1, s2], ...loop.points.slice(1)];
    const round = follow(p.geometry, rho3, path, start);
    expect(round.real).toBe(true);
    expect(round.minType2).toBeGreaterThanOrEqual(1e-3);
    expect(angleDistance(round.last.phi.re, loop.endPhi)).toBeLessThan(1e-6);
    expect(angleDistance(loop.endPhi, loop.startPhi)).toBeGreaterThan(0.1);
    // The loop crosses the horn's two branches: the real count changes exactly twice along it.
    const counts = loop.points.map(([a, b]) => threeRPRForward(p.geometry, [a, b, rho3]).filter((r) => r.real).length);
    expect(counts.slice(1).filter((c, k) => c !== counts[k]).length).toBe(2);
    // The loop keeps the legs within the stroke.
    for (const [a, b] of loop.points) for (const r of [a, b]) expect(r >= p.geometry.rmin && r <= p.geometry.rmax).toBe(true);
  });
});
