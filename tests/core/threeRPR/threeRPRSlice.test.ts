// 3-RPR joint-space slice at fixed ρ3: the reference double-root points and cusps, residuals of an independent closure at every vertex and cusp, vertex spacing, regions 0/2/4/6 bounded by the curves, the same-φ double roots reported as neither curve nor cusp, the resumable task, the input rules.
import { describe, expect, test } from 'vitest';
import {
  threeRPRCusps,
  threeRPRForward,
  threeRPRJointSingularBranches,
  threeRPRJointSingularCurves,
  threeRPRJointSliceTask,
  threeRPRRealCountGrid,
  threeRPRSliceScale,
  type ThreeRPRGeometry,
} from '../../../src/core';
import { angleDistance, betaOf, closureSeries, reference } from './threeRPRTestUtils';

const sizeOf = (g: ThreeRPRGeometry): number => Math.max(g.d1, g.d2, g.d3, Math.abs(g.A2x), Math.hypot(g.A3x, g.A3y));

function distanceToCurves(curves: readonly [number, number][][], p: readonly [number, number]): number {
  let best = Infinity;
  for (const c of curves) {
    for (let k = 0; k + 1 < c.length; k++) {
      const a = c[k] as [number, number], b = c[k + 1] as [number, number];
      const sx = b[0] - a[0], sy = b[1] - a[1];
      const s2 = sx * sx + sy * sy;
      const t = s2 > 0 ? Math.min(1, Math.max(0, ((p[0] - a[0]) * sx + (p[1] - a[1]) * sy) / s2)) : 0;
      best = Math.min(best, Math.hypot(p[0] - a[0] - t * sx, p[1] - a[1] - t * sy));
    }
  }
  return best;
}

/** The literature slice (ρ3 = 12 in the paper's units) over [0, 40]², and a random design's slice: the reference's two. */
const literature = reference.slices[0] as (typeof reference.slices)[number];
const randomUnit = reference.slices[1] as (typeof reference.slices)[number];

describe('threeRPRJointSingularCurves and threeRPRCusps: references', () => {
  test('the literature slice: the curves pass within 2e-3 of the design size of every reference double root', () => {
    const g = literature.geometry;
    const curves = threeRPRJointSingularCurves(g, literature.rho3);
    expect(curves.length).toBeGreaterThan(0);
    if (!('points' in literature)) throw new Error('reference slice without points');
    for (const p of literature.points) expect(distanceToCurves(curves, [p.rho1, p.rho2])).toBeLessThan(2e-3 * sizeOf(g));
  });

  test('the random design: every reference cusp found to 1e-6 of the design size (and φ to 1e-6); more cusps are allowed, each a triple root', () => {
    const g = randomUnit.geometry;
    const cusps = threeRPRCusps(g, randomUnit.rho3);
    if (!('cusps' in randomUnit)) throw new Error('reference slice without cusps');
    for (const ref of randomUnit.cusps) {
      const rho1 = Number(ref.rho1_40), rho2 = Number(ref.rho2_40), phi = Number(ref.phi_40);
      expect(cusps.some((c) => Math.hypot(c.rho1 - rho1, c.rho2 - rho2) < 1e-6 * sizeOf(g) && angleDistance(c.phi, phi) < 1e-6)).toBe(true);
    }
  });
});

describe('residuals of an independent closure (the reference elimination, fitted as a trigonometric polynomial)', () => {
  test.each([
    ['literature', literature],
    ['random design', randomUnit],
  ] as const)('%s: at every traced vertex some φ has |f|, |∂f/∂φ| ≤ 1e-9 of max |f|; neighbours ≤ 1° apart in normalised coordinates', (_name, slice) => {
    const g = slice.geometry;
    const { toLength, perRadian } = threeRPRSliceScale(g);
    const branches = threeRPRJointSingularBranches(g, slice.rho3);
    expect(branches.length).toBeGreaterThan(0);
    let vertices = 0;
    for (const b of branches) {
      const p = b.points;
      for (let k = 0; k < p.length; k += 3) {
        const rho: [number, number, number] = [toLength(p[k] as number), toLength(p[k + 1] as number), slice.rho3];
        const series = closureSeries(g, rho);
        const [f, fp] = series.at(p[k + 2] as number);
        expect(Math.abs(f) / series.max).toBeLessThan(1e-9);
        expect(Math.abs(fp) / series.max).toBeLessThan(1e-9);
        expect(rho[0]).toBeGreaterThanOrEqual(g.rmin - 1e-12);
        expect(rho[0]).toBeLessThanOrEqual(g.rmax + 1e-12);
        expect(rho[1]).toBeGreaterThanOrEqual(g.rmin - 1e-12);
        expect(rho[1]).toBeLessThanOrEqual(g.rmax + 1e-12);
        if (k >= 3) {
          const step = Math.max(Math.abs((p[k] as number) - (p[k - 3] as number)), Math.abs((p[k + 1] as number) - (p[k - 2] as number)), angleDistance(p[k + 2] as number, p[k - 1] as number));
          expect(step).toBeLessThanOrEqual(Math.PI / 180);
        }
        vertices++;
      }
    }
    expect(vertices).toBeGreaterThan(100);
    expect(perRadian).toBeCloseTo((g.rmax - g.rmin) / (2 * Math.PI), 12);
  });

  test.each([
    ['literature', literature],
    ['random design', randomUnit],
  ] as const)('%s: at every cusp ∂²f/∂φ² vanishes too (|f|, |f′| ≤ 1e-9, |f″| ≤ 1e-7 of max |f|), and three real roots meet there', (_name, slice) => {
    const g = slice.geometry;
    const cusps = threeRPRCusps(g, slice.rho3);
    expect(cusps.length).toBeGreaterThan(0);
    for (const c of cusps) {
      const series = closureSeries(g, [c.rho1, c.rho2, slice.rho3]);
      const [f, f1, f2] = series.at(c.phi);
      expect(Math.abs(f) / series.max).toBeLessThan(1e-9);
      expect(Math.abs(f1) / series.max).toBeLessThan(1e-9);
      expect(Math.abs(f2) / series.max).toBeLessThan(1e-7);
      // Just off the cusp, three real roots sit next to φc on one side of the horn: the forward solver sees them.
      const near = threeRPRForward(g, [c.rho1, c.rho2, slice.rho3]).filter((r) => angleDistance(r.phi.re, c.phi) < 1e-3);
      expect(near.length).toBeGreaterThanOrEqual(3);
    }
  });
});

describe('regions and curves', () => {
  test('the counts are 0, 2, 4 or 6, and every change of count between neighbours has a curve between them', () => {
    const g = literature.geometry;
    const n = 128;
    const counts = threeRPRRealCountGrid(g, literature.rho3, n);
    const curves = threeRPRJointSingularCurves(g, literature.rho3);
    const cell = (g.rmax - g.rmin) / n;
    const at = (i: number): number => g.rmin + (i + 0.5) * cell;
    for (const c of counts) expect([0, 2, 4, 6]).toContain(c);
    for (let j = 0; j < n; j++) {
      for (let i = 0; i + 1 < n; i++) {
        if (counts[j * n + i] === counts[j * n + i + 1]) continue;
        expect(distanceToCurves(curves, [at(i) + 0.5 * cell, at(j)])).toBeLessThan(cell);
      }
    }
    // And the counts are the forward solver's at the cell centres (spot checks).
    for (const [i, j] of [[3, 5], [64, 64], [100, 20], [20, 110]] as const) {
      expect(threeRPRForward(g, [at(i), at(j), literature.rho3]).filter((r) => r.real).length).toBe(counts[j * n + i]);
    }
  });

  test('two assemblies with the same φ (the Cramer determinant and both numerators vanish) are neither a curve nor a cusp', () => {
    // Where D(φ*) = 0 the two loop differences are parallel: p3 = λ·p2. They are consistent when r3 = λ·r2, which fixes
    // ρ2 for each ρ1: along that curve of the slice two distinct assemblies share φ*, a double root of N.
    const g = literature.geometry;
    const rho3 = literature.rho3;
    const beta = betaOf(g);
    const p = (phi: number): [number, number, number, number] => [g.d1 * Math.cos(phi) - g.A2x, g.d1 * Math.sin(phi), g.d3 * Math.cos(phi + beta) - g.A3x, g.d3 * Math.sin(phi + beta) - g.A3y];
    const cross = (phi: number): number => {
      const [ax, ay, bx, by] = p(phi);
      return ax * by - ay * bx;
    };
    const roots: number[] = [];
    for (let k = 0; k < 3600; k++) {
      const a = -Math.PI + (2 * Math.PI * k) / 3600, b = a + (2 * Math.PI) / 3600;
      if ((cross(a) < 0) === (cross(b) < 0)) continue;
      let lo = a, hi = b;
      for (let it = 0; it < 80; it++) {
        const mid = 0.5 * (lo + hi);
        if ((cross(mid) < 0) === (cross(lo) < 0)) lo = mid;
        else hi = mid;
      }
      roots.push(0.5 * (lo + hi));
    }
    expect(roots.length).toBeGreaterThan(0);
    const curves = threeRPRJointSingularCurves(g, rho3);
    const cusps = threeRPRCusps(g, rho3);
    let checked = 0;
    for (const phi of roots) {
      const [ax, ay, bx, by] = p(phi);
      const lambda = (ax * bx + ay * by) / (ax * ax + ay * ay);
      for (let rho1 = 1; rho1 < 39; rho1 += 0.5) {
        const rho2sq = rho1 * rho1 + ax * ax + ay * ay + (rho3 * rho3 - rho1 * rho1 - (bx * bx + by * by)) / lambda;
        if (!(rho2sq > 0)) continue;
        const rho2 = Math.sqrt(rho2sq);
        if (rho2 > 39) continue;
        const series = closureSeries(g, [rho1, rho2, rho3]);
        const [f, f1] = series.at(phi);
        // A double root of N indeed (so the tracer had to tell it apart)…
        expect(Math.abs(f) / series.max).toBeLessThan(1e-9);
        expect(Math.abs(f1) / series.max).toBeLessThan(1e-9);
        // …with real assemblies there (two of them share φ*) whose count does not change across it…
        const real = threeRPRForward(g, [rho1, rho2, rho3]).filter((r) => r.real);
        const same = real.filter((r) => angleDistance(r.phi.re, phi) < 1e-6);
        if (same.length < 2) continue;
        const off = (d: number): number => threeRPRForward(g, [rho1, rho2 + d, rho3]).filter((r) => r.real).length;
        // …and no singular curve nor cusp is drawn through it (where a genuine curve crosses it nearby, the count changes).
        expect(cusps.every((c) => Math.hypot(c.rho1 - rho1, c.rho2 - rho2) > 0.05)).toBe(true);
        if (off(0.05) !== off(-0.05)) continue;
        expect(distanceToCurves(curves, [rho1, rho2])).toBeGreaterThan(0.05);
        checked++;
      }
    }
    expect(checked).toBeGreaterThan(5);
  });
});

describe('the literature preset of the lab (issue 22 §3: the design at 1/10, stroke [0.05, 4], ρ3 = 1.2)', () => {
  const g: ThreeRPRGeometry = { A2x: 1.591, A3x: 0, A3y: 1.0, d1: 1.704, d2: 1.654, d3: 2.084, rmin: 0.05, rmax: 4 };
  test('six real assembly modes at ρ = (1.498, 1.538, 1.2), and all six cusps of the ρ3 = 1.2 slice inside the stroke', () => {
    expect(threeRPRForward(g, [1.498, 1.538, 1.2]).filter((r) => r.real)).toHaveLength(6);
    const cusps = threeRPRCusps(g, 1.2);
    expect(cusps).toHaveLength(6);
    // The same cusps as the paper-scale slice, scaled by 1/10.
    const full = threeRPRCusps(literature.geometry, 12);
    for (const c of cusps) expect(full.some((d) => Math.hypot(d.rho1 / 10 - c.rho1, d.rho2 / 10 - c.rho2) < 1e-9 && angleDistance(d.phi, c.phi) < 1e-9)).toBe(true);
  });
});

describe('the slice task and the input rules', () => {
  test('the task run a few steps at a time gives the one-shot counts, curves and cusps', () => {
    const g = randomUnit.geometry;
    const rho3 = randomUnit.rho3 + 0.01;
    const task = threeRPRJointSliceTask(g, rho3);
    let result = null;
    let runs = 0;
    let steps = 0;
    while (!result && runs < 100000) {
      steps = 0;
      result = task.run(() => ++steps >= 5);
      runs++;
    }
    expect(task.done).toBe(true);
    expect(runs).toBeGreaterThan(100);
    expect(result?.counts).toEqual(threeRPRRealCountGrid(g, rho3, 128));
    expect(result?.curves).toEqual(threeRPRJointSingularCurves(g, rho3));
    expect(result?.cusps).toEqual(threeRPRCusps(g, rho3));
  });

  test('RangeError for a bad ρ3, geometry or grid side', () => {
    const g = randomUnit.geometry;
    expect(() => threeRPRJointSingularCurves(g, NaN)).toThrow(/^rho3 /);
    expect(() => threeRPRCusps(g, -1)).toThrow(/^rho3 /);
    expect(() => threeRPRRealCountGrid(g, 1, 1)).toThrow(/^n /);
    expect(() => threeRPRJointSliceTask({ ...g, rmin: 2, rmax: 1 }, 1)).toThrow(/^rmax /);
  });

  test('[] where no two real solutions meet within the stroke', () => {
    // A stroke so short that the legs never reach the platform: no real solution, no curve, no cusp.
    const g = { ...randomUnit.geometry, rmin: 0.01, rmax: 0.02 };
    expect(threeRPRJointSingularCurves(g, 0.015)).toEqual([]);
    expect(threeRPRCusps(g, 0.015)).toEqual([]);
  });
});
