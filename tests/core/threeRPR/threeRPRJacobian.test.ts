// 3-RPR Jacobian, κ, ellipses and leg forces: the reference κ, an exact-arithmetic oracle, J against finite differences of the forward solution, virtual work, type-2 postures (parallel legs: κ = Infinity) and scale invariance.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import {
  threeRPRCircumradius,
  threeRPRConditionNumber,
  threeRPREllipses,
  threeRPRForward,
  threeRPRInverse,
  threeRPRJacobians,
  threeRPRLegForces,
  threeRPRPlatform,
  type Pose,
  type ThreeRPRGeometry,
} from '../../../src/core';
import { adjugate, dyadic, exactKappa3, matMul, mul, sub, type Dyadic } from '../exactConditionNumber';
import { angleDistance, betaOf, geometryArb, poseArb, reference, type2Of } from './threeRPRTestUtils';

const cross = (ax: Dyadic, ay: Dyadic, bx: Dyadic, by: Dyadic): Dyadic => sub(mul(ax, by), mul(ay, bx));
const diag = (d: readonly Dyadic[]): Dyadic[][] => d.map((v, i) => d.map((_, j) => (i === j ? v : { n: 0n, e: 0 })));
const rhoOf = (r: readonly number[]): [number, number, number] => [r[0] as number, r[1] as number, r[2] as number];

/** Platform vertices from the conventions (not the core). */
function verticesOf(g: ThreeRPRGeometry, p: Pose): [number, number][] {
  const beta = betaOf(g);
  return [
    [p.x, p.y],
    [p.x + g.d1 * Math.cos(p.phi), p.y + g.d1 * Math.sin(p.phi)],
    [p.x + g.d3 * Math.cos(p.phi + beta), p.y + g.d3 * Math.sin(p.phi + beta)],
  ];
}
const basesOf = (g: ThreeRPRGeometry): [number, number][] => [
  [0, 0],
  [g.A2x, 0],
  [g.A3x, g.A3y],
];

/**
 * κ of diag(1, 1, L)·A⁻¹ in exact arithmetic: A⁻¹ with unit rows ui is adj(W)·diag(ρ)/det W for the rows
 * wi = (Bi − Ai, cross(Bi − B1, Bi − Ai)), so κ is that of diag(1, 1, L)·adj(W)·diag(ρ), all entries exact from the doubles.
 */
function exactKappa(g: ThreeRPRGeometry, p: Pose, L: number): number | null {
  const v = verticesOf(g, p), a = basesOf(g);
  const rows: Dyadic[][] = [];
  const lengths: Dyadic[] = [];
  for (let i = 0; i < 3; i++) {
    const [vx, vy] = v[i] as [number, number], [ax, ay] = a[i] as [number, number];
    const wx = sub(dyadic(vx), dyadic(ax)), wy = sub(dyadic(vy), dyadic(ay));
    const rx = sub(dyadic(vx), dyadic(p.x)), ry = sub(dyadic(vy), dyadic(p.y));
    rows.push([wx, wy, cross(rx, ry, wx, wy)]);
    lengths.push(dyadic(Math.hypot(vx - ax, vy - ay)));
  }
  return exactKappa3(matMul(matMul(diag([dyadic(1), dyadic(1), dyadic(L)]), adjugate(rows)), diag(lengths)));
}

describe('threeRPRConditionNumber', () => {
  test('the reference κ at every real root that has one, to 1e-9 relative', () => {
    let checked = 0;
    for (const c of reference.forward) {
      const rho = rhoOf(c.rho);
      for (const ref of c.roots) {
        const { kappa: expected, x, y }: { phiRe: number; kappa?: number; x?: number; y?: number } = ref;
        if (expected === undefined || x === undefined || y === undefined) continue;
        const kappa = threeRPRConditionNumber(c.geometry, rho, { x, y, phi: ref.phiRe });
        expect(Math.abs(kappa - expected) / expected).toBeLessThan(1e-9);
        checked++;
      }
    }
    expect(checked).toBeGreaterThanOrEqual(10);
  });

  test('matches an exact-arithmetic oracle on random postures (property), default L the circumradius', () => {
    fc.assert(
      fc.property(geometryArb, poseArb, (g, p) => {
        const rho = threeRPRInverse(g, p);
        const L = threeRPRCircumradius(g);
        const exact = exactKappa(g, p, L);
        if (exact === null || !(exact < 1e6)) return;
        expect(Math.abs(threeRPRConditionNumber(g, rho, p) - exact) / exact).toBeLessThan(1e-9);
        expect(Math.abs(threeRPRConditionNumber(g, rho, p, 2 * L) - (exactKappa(g, p, 2 * L) ?? NaN)) / exact).toBeLessThan(1e-9);
      }),
      { numRuns: 150, seed: 2 },
    );
  });

  test('scale-free: scaling the design and the pose leaves κ and type2 unchanged', () => {
    fc.assert(
      fc.property(geometryArb, poseArb, fc.double({ min: 0.1, max: 30, noNaN: true }), (g, p, k) => {
        const big = { ...g, A2x: k * g.A2x, A3x: k * g.A3x, A3y: k * g.A3y, d1: k * g.d1, d2: k * g.d2, d3: k * g.d3, rmax: k * g.rmax };
        const q = { x: k * p.x, y: k * p.y, phi: p.phi };
        const a = threeRPRConditionNumber(g, threeRPRInverse(g, p), p), b = threeRPRConditionNumber(big, threeRPRInverse(big, q), q);
        if (a < 1e6) expect(Math.abs(a - b) / a).toBeLessThan(1e-9);
        expect(Math.abs(threeRPRJacobians(g, threeRPRInverse(g, p), p).type2 - threeRPRJacobians(big, threeRPRInverse(big, q), q).type2)).toBeLessThan(1e-12);
      }),
      { numRuns: 100, seed: 8 },
    );
  });

  test('Infinity at a type-2 posture: three parallel legs', () => {
    // Put every Ai straight below its Bi: the leg lines are parallel (they meet at infinity), det A = 0 exactly.
    const d1 = 0.9, d3 = 0.7, beta = 1.1;
    const shape = { d1, d2: Math.sqrt(d1 * d1 + d3 * d3 - 2 * d1 * d3 * Math.cos(beta)), d3, rmin: 0, rmax: 5 };
    const shifted = { x: 0, y: 1, phi: 0 };
    const B3 = threeRPRPlatform({ ...shape, A2x: 1, A3x: 0, A3y: 1 }, shifted).B3;
    const g: ThreeRPRGeometry = { ...shape, A2x: d1, A3x: B3.x, A3y: 0 };
    const rho = threeRPRInverse(g, shifted);
    expect(threeRPRJacobians(g, rho, shifted).detA).toBe(0);
    expect(threeRPRConditionNumber(g, rho, shifted)).toBe(Infinity);
    const e = threeRPREllipses(g, rho, shifted);
    expect(e.velocity.unbounded).toBe(true);
    expect(e.rotationGain).toBe(Infinity);
    // A vertical load is carried (the legs are vertical), a horizontal one is not.
    expect(threeRPRLegForces(g, rho, shifted, { Fx: 0, Fy: -1, M: 0 }).unbounded).toBe(false);
    expect(threeRPRLegForces(g, rho, shifted, { Fx: 1, Fy: 0, M: 0 }).unbounded).toBe(true);
  });

  test('type2 is the determinant of the unit-direction rows with moments over L (independent formula)', () => {
    fc.assert(
      fc.property(geometryArb, poseArb, (g, p) => {
        const L = threeRPRCircumradius(g);
        expect(Math.abs(threeRPRJacobians(g, threeRPRInverse(g, p), p).type2 - type2Of(g, p, L))).toBeLessThan(1e-12);
      }),
      { numRuns: 200, seed: 4 },
    );
  });
});

describe('J maps leg rates to the twist at B1; the leg forces do no virtual work with the load', () => {
  /** J by finite differences of the forward solution: the real root nearest the pose, each leg moved by ±h. */
  function numericJ(g: ThreeRPRGeometry, p: Pose, h: number): number[][] | null {
    const rho = threeRPRInverse(g, p);
    const columns: number[][] = [];
    for (let i = 0; i < 3; i++) {
      const ends = [h, -h].map((d) => {
        const r = [...rho] as [number, number, number];
        r[i] = (r[i] as number) + d;
        const near = threeRPRForward(g, r)
          .filter((q) => q.real)
          .sort((a, b) => angleDistance(a.phi.re, p.phi) + Math.hypot(a.pose.x - p.x, a.pose.y - p.y) - (angleDistance(b.phi.re, p.phi) + Math.hypot(b.pose.x - p.x, b.pose.y - p.y)))[0];
        return near ? near.pose : null;
      });
      const [a, b] = ends;
      if (!a || !b) return null;
      let dphi = a.phi - b.phi;
      if (dphi > Math.PI) dphi -= 2 * Math.PI;
      if (dphi < -Math.PI) dphi += 2 * Math.PI;
      columns.push([(a.x - b.x) / (2 * h), (a.y - b.y) / (2 * h), dphi / (2 * h)]);
    }
    return [0, 1, 2].map((r) => columns.map((c) => c[r] as number));
  }

  test('the velocity ellipse and rotation gain agree with J from finite differences (property)', () => {
    fc.assert(
      fc.property(geometryArb, poseArb, (g, p) => {
        const rho = threeRPRInverse(g, p);
        if (Math.abs(type2Of(g, p)) < 0.05 || Math.min(...rho) < 0.05) return;
        const J = numericJ(g, p, 1e-6);
        if (!J) return;
        const [r0, r1, r2] = J as [number[], number[], number[]];
        // Largest gain of the translation rows: the major semi-axis.
        const p00 = r0.reduce((s, v) => s + v * v, 0), p11 = r1.reduce((s, v) => s + v * v, 0), p01 = r0.reduce((s, v, k) => s + v * (r1[k] as number), 0);
        const major = Math.sqrt(0.5 * (p00 + p11) + Math.hypot(0.5 * (p00 - p11), p01));
        const e = threeRPREllipses(g, rho, p);
        expect(Math.abs(e.velocity.major - major) / major).toBeLessThan(1e-5);
        const rot = Math.hypot(...r2);
        expect(Math.abs(e.rotationGain - rot) / rot).toBeLessThan(1e-5);
      }),
      { numRuns: 100, seed: 12 },
    );
  });

  test('virtual work: f·δρ + F·δB1 + M·δφ = 0 for the leg forces and the motion J·δρ (property)', () => {
    fc.assert(
      fc.property(geometryArb, poseArb, fc.tuple(fc.double({ min: -2, max: 2, noNaN: true }), fc.double({ min: -2, max: 2, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true })), (g, p, [Fx, Fy, M]) => {
        const rho = threeRPRInverse(g, p);
        if (Math.abs(type2Of(g, p)) < 0.05 || Math.min(...rho) < 0.05) return;
        const J = numericJ(g, p, 1e-6);
        if (!J) return;
        const { forces } = threeRPRLegForces(g, rho, p, { Fx, Fy, M });
        for (let i = 0; i < 3; i++) {
          // Leg i moves by 1 alone: the platform moves by column i of J.
          const work = (forces[i] as number) + Fx * ((J[0] as number[])[i] as number) + Fy * ((J[1] as number[])[i] as number) + M * ((J[2] as number[])[i] as number);
          expect(Math.abs(work)).toBeLessThan(1e-5 * (1 + Math.abs(forces[i] as number) + Math.hypot(Fx, Fy, M)));
        }
      }),
      { numRuns: 100, seed: 13 },
    );
  });

  test('a pure force along a leg through B1 (leg 1) is held by leg 1 alone when legs 2 and 3 cannot carry it', () => {
    const g: ThreeRPRGeometry = { A2x: 1.5, A3x: 0.4, A3y: 1.6, d1: 0.6, d2: 0.5, d3: 0.55, rmin: 0.05, rmax: 3 };
    const p = { x: 0.5, y: 0.4, phi: 0.3 };
    const rho = threeRPRInverse(g, p);
    const u = [p.x / rho[0], p.y / rho[0]] as const;
    const { forces } = threeRPRLegForces(g, rho, p, { Fx: u[0], Fy: u[1], M: 0 });
    // Pulling B1 outward along leg 1 with a unit force: leg 1 pulls back with 1, the others do nothing.
    expect(Math.abs((forces[0]) + 1)).toBeLessThan(1e-12);
    expect(Math.abs(forces[1])).toBeLessThan(1e-12);
    expect(Math.abs(forces[2])).toBeLessThan(1e-12);
  });

  test('RangeError naming a bad load, length or posture field', () => {
    const g: ThreeRPRGeometry = { A2x: 1.5, A3x: 0.4, A3y: 1.6, d1: 0.6, d2: 0.5, d3: 0.55, rmin: 0.05, rmax: 3 };
    const p = { x: 0.5, y: 0.4, phi: 0.3 };
    const rho = threeRPRInverse(g, p);
    expect(() => threeRPRLegForces(g, rho, p, { Fx: NaN, Fy: 0, M: 0 })).toThrow(/^Fx /);
    expect(() => threeRPRLegForces(g, rho, p, { Fx: 0, Fy: 0, M: Infinity })).toThrow(/^M /);
    expect(() => threeRPRConditionNumber(g, rho, p, 0)).toThrow(/^length /);
    expect(() => threeRPRConditionNumber(g, rho, { ...p, phi: NaN })).toThrow(/^phi /);
    expect(() => threeRPRConditionNumber(g, [rho[0], -1, rho[2]], p)).toThrow(/^rho2 /);
  });
});
