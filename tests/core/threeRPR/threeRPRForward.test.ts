// 3-RPR forward and inverse kinematics: the reference roots (0/2/4/6 real, the literature design), round trips, an independent φ scan, φ = π, near-double roots, a leg of length 0, and the input rules of issue 22 §1.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import {
  FORWARD_FIELDS,
  FORWARD_STRIDE,
  threeRPRCircumradius,
  threeRPRForward,
  threeRPRForwardInto,
  threeRPRInverse,
  threeRPRLoopResidual,
  threeRPRPlatform,
  type ForwardRoot,
  type Pose,
  type ThreeRPRGeometry,
} from '../../../src/core';
import { unmatched } from '../threeRRR/threeRRRTestUtils';
import { angleDistance, geometryArb, legsOf, poseArb, reference, scanForward, type ForwardCase } from './threeRPRTestUtils';

type RefRoot = { phiRe: number; phiIm: number; real: boolean; x?: number; y?: number; kappa?: number };
const rhoOf = (r: readonly number[]): [number, number, number] => [r[0] as number, r[1] as number, r[2] as number];
const size = (g: ThreeRPRGeometry): number => Math.max(g.d1, g.d2, g.d3, Math.abs(g.A2x), Math.hypot(g.A3x, g.A3y));

describe('threeRPRForward: reference cases', () => {
  test.each(reference.forward.map((c) => [c.name, c.nReal, c] as const))('%s (%i real): six roots as a set, real poses to 1e-9 of the design size, complex to 1e-6', (_n, nReal, c) => {
    const roots = threeRPRForward(c.geometry, rhoOf(c.rho));
    expect(roots).toHaveLength(6);
    expect(roots.filter((r) => r.real)).toHaveLength(nReal);
    const s = size(c.geometry);
    const distance = (ref: RefRoot, r: ForwardRoot): number =>
      r.real !== ref.real
        ? Infinity
        : ref.real
          ? Math.max(angleDistance(ref.phiRe, r.phi.re), Math.abs(r.phi.im), Math.abs((ref.x ?? NaN) - r.pose.x) / s, Math.abs((ref.y ?? NaN) - r.pose.y) / s) * 1e3
          : Math.max(angleDistance(ref.phiRe, r.phi.re), Math.abs(ref.phiIm - r.phi.im));
    expect(unmatched(c.roots, roots, distance, 1e-6)).toEqual([]);
    for (const r of roots) {
      expect(r.phi.re > -Math.PI && r.phi.re <= Math.PI).toBe(true);
      expect(r.pose.phi).toBe(r.phi.re);
      const residual = threeRPRLoopResidual(c.geometry, rhoOf(c.rho), r.pose);
      if (r.real) expect(residual).toBeLessThan(1e-9 * s);
      else expect(residual).toBeGreaterThan(1e-6);
    }
  });

  test('the raw output holds the same roots in the same order', () => {
    const out = new Float64Array(6 * FORWARD_STRIDE);
    for (const c of reference.forward) {
      const rho = rhoOf(c.rho);
      expect(threeRPRForwardInto(c.geometry, rho[0], rho[1], rho[2], out)).toBe(6);
      threeRPRForward(c.geometry, rho).forEach((r, k) => {
        expect(out[k * FORWARD_STRIDE + FORWARD_FIELDS.phiRe]).toBe(r.phi.re);
        expect(out[k * FORWARD_STRIDE + FORWARD_FIELDS.x]).toBe(r.pose.x);
        expect(out[k * FORWARD_STRIDE + FORWARD_FIELDS.real] === 1).toBe(r.real);
      });
    }
  });

  test('circumradius of the literature platform', () => {
    const t = reference.type2[0];
    expect(t).toBeDefined();
    if (t) expect(Math.abs(threeRPRCircumradius(t.geometry) - t.L)).toBeLessThan(1e-12 * t.L);
  });
});

describe('threeRPRForward ↔ threeRPRInverse', () => {
  test('inverse gives |Bi − Ai| as the conventions define them', () => {
    fc.assert(
      fc.property(geometryArb, poseArb, (g, p) => {
        const rho = threeRPRInverse(g, p);
        const expected = legsOf(g, p);
        rho.forEach((r, i) => {
          expect(Math.abs(r - (expected[i] as number))).toBeLessThan(1e-12);
        });
        const { B1, B2, B3 } = threeRPRPlatform(g, p);
        expect(Math.abs(Math.hypot(B2.x - B1.x, B2.y - B1.y) - g.d1)).toBeLessThan(1e-12);
        expect(Math.abs(Math.hypot(B3.x - B2.x, B3.y - B2.y) - g.d2)).toBeLessThan(1e-12);
        expect(Math.abs(Math.hypot(B3.x - B1.x, B3.y - B1.y) - g.d3)).toBeLessThan(1e-12);
        // B3 to the left of B1→B2.
        expect((B2.x - B1.x) * (B3.y - B1.y) - (B2.y - B1.y) * (B3.x - B1.x)).toBeGreaterThan(0);
      }),
      { numRuns: 300, seed: 1 },
    );
  });

  test('round trip: the pose the legs came from is a real root, to 1e-9 away from singularities (property)', () => {
    fc.assert(
      fc.property(geometryArb, poseArb, (g, p) => {
        const rho = threeRPRInverse(g, p);
        const roots = threeRPRForward(g, rho);
        expect(roots).toHaveLength(6);
        const best = Math.min(...roots.filter((r) => r.real).map((r) => Math.max(angleDistance(r.pose.phi, p.phi), Math.abs(r.pose.x - p.x), Math.abs(r.pose.y - p.y))));
        // Two roots crowd each other near a type-2 singularity (the gap like √ of the distance): a looser bound there.
        const gaps = roots.filter((r) => r.real && angleDistance(r.phi.re, p.phi) > 1e-12).map((r) => angleDistance(r.phi.re, p.phi));
        const nearest = Math.min(1, ...gaps);
        expect(best).toBeLessThan(nearest > 1e-3 ? 1e-9 : 1e-6);
        // Every real root is a genuine assembly: inverse kinematics gives back the same legs.
        for (const r of roots.filter((q) => q.real)) {
          threeRPRInverse(g, r.pose).forEach((v, i) => {
            expect(Math.abs(v - (rho[i] as number))).toBeLessThan(1e-9);
          });
        }
      }),
      { numRuns: 1000, seed: 22 },
    );
  });

  test('an independent φ scan of circle intersections finds the same real solutions (property)', () => {
    fc.assert(
      fc.property(geometryArb, poseArb, (g, p) => {
        const rho = threeRPRInverse(g, p);
        const scanned = scanForward(g, rho);
        const real = threeRPRForward(g, rho).filter((r) => r.real);
        // The scan misses pairs closer than its step: compare only where the core's real roots are well apart.
        const phis = real.map((r) => r.phi.re).sort((a, b) => a - b);
        const apart = phis.every((a, k) => angleDistance(a, phis[(k + 1) % phis.length] as number) > 1e-2 || phis.length === 1);
        if (!apart) return;
        expect(real.length).toBe(scanned.length);
        for (const s of scanned) {
          expect(real.some((r) => angleDistance(r.phi.re, s.phi) < 1e-9 && Math.hypot(r.pose.x - s.x, r.pose.y - s.y) < 1e-8)).toBe(true);
        }
      }),
      { numRuns: 150, seed: 5 },
    );
  });

  test.each([Math.PI, 0, -Math.PI / 2])('φ = %f exactly: the root is found to 1e-9 (trap 1 at π)', (phi) => {
    fc.assert(
      fc.property(geometryArb, poseArb, (g, p0) => {
        const p = { ...p0, phi };
        const roots = threeRPRForward(g, threeRPRInverse(g, p));
        const hit = roots.find((r) => r.real && angleDistance(r.phi.re, phi) < 1e-6);
        expect(hit).toBeDefined();
        if (hit) expect(Math.max(angleDistance(hit.phi.re, phi), Math.abs(hit.pose.x - p.x), Math.abs(hit.pose.y - p.y))).toBeLessThan(1e-9);
      }),
      { numRuns: 200, seed: 9 },
    );
  });

  test('a leg of length 0 (Bi on Ai, the kinematic type-1 of a prismatic leg): a double root, found to √ε, and legs just off 0 to 1e-9', () => {
    // At ρi = 0 the leg's constraint |Bi − Ai|² = 0 has no gradient: the assembly is a double root of the sextic in any
    // elimination, which rounding splits by ~1e-8 (onto the real axis or just off it). A leg 1e-6 long is regular again.
    const g: ThreeRPRGeometry = { A2x: 1.2, A3x: 0.3, A3y: 1.1, d1: 0.8, d2: 0.7, d3: 0.6, rmin: 0, rmax: 3 };
    const onA1 = (phi: number): Pose => ({ x: 0, y: 0, phi });
    const onA2 = (phi: number): Pose => ({ x: 1.2 - 0.8 * Math.cos(phi), y: -0.8 * Math.sin(phi), phi });
    for (const p of [onA1(0.4), onA2(2.1), onA1(-2.5)]) {
      const roots = threeRPRForward(g, threeRPRInverse(g, p));
      expect(roots).toHaveLength(6);
      expect(roots.some((r) => Math.abs(r.phi.im) < 1e-6 && angleDistance(r.phi.re, p.phi) < 1e-6 && Math.hypot(r.pose.x - p.x, r.pose.y - p.y) < 1e-6)).toBe(true);
      // Moved off the base joint: a pair of real roots about as far apart as the move, each real and as accurate as
      // double precision allows next to a double root (~1e-13 over the gap).
      for (const [off, tol] of [[1e-6, 1e-8], [1e-3, 1e-9]] as const) {
        const q = { x: p.x + off * Math.cos(p.phi + 2), y: p.y + off * Math.sin(p.phi + 2), phi: p.phi };
        const near = threeRPRForward(g, threeRPRInverse(g, q));
        expect(near.some((r) => r.real && Math.max(angleDistance(r.phi.re, q.phi), Math.abs(r.pose.x - q.x), Math.abs(r.pose.y - q.y)) < tol)).toBe(true);
      }
    }
  });

  test('a near-double pair (two real roots 1e-4 apart) keeps both, each closing its legs', () => {
    // Along a straight line of ρ1 through a double root the pair splits like a square root: bisect on the real count.
    const c = reference.forward[1] as ForwardCase;
    const g = c.geometry;
    const base = rhoOf(c.rho);
    const count = (r1: number): number => threeRPRForward(g, [r1, base[1], base[2]]).filter((r) => r.real).length;
    const n0 = count(base[0]);
    let lo = base[0], hi = base[0];
    // Walk until the count drops.
    for (let k = 1; k < 400 && count(hi) === n0; k++) hi = base[0] + 0.005 * k;
    expect(count(hi)).toBeLessThan(n0);
    for (let it = 0; it < 60; it++) {
      const mid = 0.5 * (lo + hi);
      if (count(mid) === n0) lo = mid;
      else hi = mid;
    }
    const roots = threeRPRForward(g, [lo, base[1], base[2]]).filter((r) => r.real);
    expect(roots).toHaveLength(n0);
    const phis = roots.map((r) => r.phi.re).sort((a, b) => a - b);
    const gap = Math.min(...phis.slice(1).map((v, k) => v - (phis[k] as number)));
    expect(gap).toBeLessThan(1e-4);
    for (const r of roots) expect(threeRPRLoopResidual(g, [lo, base[1], base[2]], r.pose)).toBeLessThan(1e-9);
  });
});

describe('input rules (issue 22 §1)', () => {
  const g: ThreeRPRGeometry = { A2x: 1.5, A3x: 0.4, A3y: 1.2, d1: 0.6, d2: 0.5, d3: 0.55, rmin: 0.05, rmax: 3 };
  test.each([
    ['A2x', { A2x: NaN }],
    ['A3x', { A3x: Infinity }],
    ['A3y', { A3y: -Infinity }],
    ['d1', { d1: 0 }],
    ['d2', { d2: -1 }],
    ['d3', { d3: NaN }],
    ['d1', { d1: 2 }],
    ['d2', { d2: 1.15 }],
    ['d3', { d3: 1.1 }],
    ['rmin', { rmin: -0.1 }],
    ['rmax', { rmax: 0.05 }],
    ['rmax', { rmax: NaN }],
    ['rmin', { rmin: Infinity }],
  ] as const)('RangeError naming %s', (field, change) => {
    const bad = { ...g, ...change };
    expect(() => threeRPRForward(bad, [1, 1, 1])).toThrow(RangeError);
    expect(() => threeRPRForward(bad, [1, 1, 1])).toThrow(new RegExp(`^${field} `));
    expect(() => threeRPRInverse(bad, { x: 0, y: 0, phi: 0 })).toThrow(new RegExp(`^${field} `));
  });

  test.each([
    ['rho1', [NaN, 1, 1]],
    ['rho2', [1, Infinity, 1]],
    ['rho3', [1, 1, -0.5]],
  ] as const)('RangeError naming %s', (field, rho) => {
    expect(() => threeRPRForward(g, rho)).toThrow(new RegExp(`^${field} `));
  });

  test.each([['x', { x: NaN, y: 0, phi: 0 }], ['y', { x: 0, y: Infinity, phi: 0 }], ['phi', { x: 0, y: 0, phi: NaN }]] as const)('inverse: RangeError naming %s', (field, pose) => {
    expect(() => threeRPRInverse(g, pose)).toThrow(new RegExp(`^${field} `));
  });

  test('A2x, A3x, A3y may be any finite values: zero, negative, A3 on the x axis', () => {
    for (const base of [
      { A2x: 0, A3x: 0, A3y: 1 },
      { A2x: -1.5, A3x: -0.4, A3y: -1.2 },
      { A2x: 1.5, A3x: 0.7, A3y: 0 },
    ]) {
      const h = { ...g, ...base };
      const p = { x: 0.3, y: 0.6, phi: 0.8 };
      const roots = threeRPRForward(h, threeRPRInverse(h, p));
      expect(roots).toHaveLength(6);
      expect(roots.some((r) => r.real && angleDistance(r.phi.re, p.phi) < 1e-9)).toBe(true);
    }
  });

  test('six roots always: all complex when the legs cannot meet the platform', () => {
    const roots = threeRPRForward(g, [0.1, 0.1, 0.1]);
    expect(roots).toHaveLength(6);
    expect(roots.every((r) => !r.real && Number.isFinite(r.pose.x) && Number.isFinite(r.pose.y))).toBe(true);
  });

  test('six roots also for a continuum of assemblies: A1 = A2 = A3 with every leg the circumradius (the platform turns about that point)', () => {
    const shape = { d1: 0.6, d2: 0.5, d3: 0.55, rmin: 0, rmax: 3 };
    const h = { ...shape, A2x: 0, A3x: 0, A3y: 0 };
    const L = threeRPRCircumradius(h);
    const roots = threeRPRForward(h, [L, L, L]);
    expect(roots).toHaveLength(6);
    for (const r of roots) {
      expect(r.real).toBe(true);
      expect(threeRPRLoopResidual(h, [L, L, L], r.pose)).toBeLessThan(1e-9);
    }
    expect(new Set(roots.map((r) => r.phi.re)).size).toBe(6);
    // The raw solver reports the degenerate problem as such (the slice's grid counts 0 there).
    expect(threeRPRForwardInto(h, L, L, L, new Float64Array(6 * FORWARD_STRIDE))).toBe(0);
  });

  test('forward and inverse ignore the stroke: legs outside [rmin, rmax] solve as inside', () => {
    const p = { x: 3, y: 2.5, phi: -0.7 };
    const rho = threeRPRInverse(g, p);
    expect(Math.max(...rho)).toBeGreaterThan(g.rmax);
    const roots = threeRPRForward(g, rho);
    expect(roots.some((r) => r.real && angleDistance(r.phi.re, p.phi) < 1e-9)).toBe(true);
    const narrow = { ...g, rmin: 0, rmax: 1e-3 };
    expect(threeRPRForward(narrow, rho)).toEqual(roots);
  });
});
