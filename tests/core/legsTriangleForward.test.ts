// The shared three-legs-to-a-triangle forward kernel on its own: a general triangle and general base points, round trips from a known pose, the reported point's offset, and the 3RRR written as that problem.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import {
  FORWARD_FIELDS,
  FORWARD_STRIDE,
  legsTriangle,
  legsTriangleInto,
  legsTriangleRoots,
  legsTriangleSextic,
  legsTriangleSolve,
  threeRRRForward,
  type ForwardRoot,
} from '../../src/core';
import { angleDistance, forwardCases, anglesOf } from './threeRRR/threeRRRTestUtils';

const between = (min: number, max: number): fc.Arbitrary<number> => fc.double({ min, max, noNaN: true, noDefaultInfinity: true });

type Case = { p: [number, number][]; s: number; t: number; beta: number; x: number; y: number; phi: number; q: number; qAngle: number };

/** The triangle's vertices V1, V2, V3 for V1 = (x, y) at orientation φ. */
function vertices(c: Case): [number, number][] {
  return [
    [c.x, c.y],
    [c.x + c.s * Math.cos(c.phi), c.y + c.s * Math.sin(c.phi)],
    [c.x + c.t * Math.cos(c.phi + c.beta), c.y + c.t * Math.sin(c.phi + c.beta)],
  ];
}

/** Writes the kernel's problem for base points p, the triangle of `c` and the leg lengths that close at c's pose. */
function setUp(c: Case): void {
  const v = vertices(c);
  const [p1, p2, p3] = c.p as [[number, number], [number, number], [number, number]];
  const len = (i: number): number => Math.hypot((v[i] as [number, number])[0] - (c.p[i] as [number, number])[0], (v[i] as [number, number])[1] - (c.p[i] as [number, number])[1]);
  Object.assign(legsTriangle, {
    dx: p1[0],
    dy: p1[1],
    ux: p2[0] - p1[0],
    uy: p2[1] - p1[1],
    vx: p3[0] - p1[0],
    vy: p3[1] - p1[1],
    b1: len(0),
    b2: len(1),
    b3: len(2),
    s: c.s,
    t: c.t,
    cb: Math.cos(c.beta),
    sb: Math.sin(c.beta),
    r: c.q,
    rc: Math.cos(c.qAngle),
    rs: Math.sin(c.qAngle),
    tol: 1e-9 * Math.max(1, len(0), len(1), len(2), c.s, c.t),
  });
}

const caseArb: fc.Arbitrary<Case> = fc.record({
  p: fc.tuple(
    fc.tuple(between(-1.5, -0.6), between(-1.5, -0.6)),
    fc.tuple(between(1, 3), between(-1, 1)),
    fc.tuple(between(-1, 2), between(1.5, 3)),
  ),
  s: between(0.2, 1.5),
  t: between(0.2, 1.5),
  beta: between(0.3, 2.8),
  x: between(-0.5, 1.5),
  y: between(-0.5, 1.5),
  phi: between(-Math.PI, Math.PI),
  q: between(0, 1),
  qAngle: between(-Math.PI, Math.PI),
});

describe('legsTriangleSolve', () => {
  test('round trip: the pose the legs were measured at is one of the real roots, reported at its offset point (property)', () => {
    fc.assert(
      fc.property(caseArb, (c) => {
        setUp(c);
        expect(legsTriangleSolve()).toBe(true);
        const roots = legsTriangleRoots();
        expect(roots).toHaveLength(6);
        const qx = c.x + c.q * Math.cos(c.phi + c.qAngle), qy = c.y + c.q * Math.sin(c.phi + c.qAngle);
        const near = roots.filter((r) => r.real && angleDistance(r.phi.re, c.phi) < 1e-6);
        // Double precision places a well-conditioned root to ~1e-12; near a singularity two roots crowd it (then 1e-6).
        expect(near.some((r) => Math.hypot(r.pose.x - qx, r.pose.y - qy) < 1e-6)).toBe(true);
      }),
      { numRuns: 400, seed: 22 },
    );
  });

  test('every real root closes the three loops to the tolerance; the raw output matches the records', () => {
    fc.assert(
      fc.property(caseArb, (c) => {
        setUp(c);
        legsTriangleSolve();
        const records = legsTriangleRoots();
        const out = new Float64Array(6 * FORWARD_STRIDE);
        legsTriangleInto(out);
        records.forEach((r: ForwardRoot, k) => {
          const o = k * FORWARD_STRIDE;
          expect(out[o + FORWARD_FIELDS.phiRe]).toBe(r.phi.re);
          expect(out[o + FORWARD_FIELDS.real] === 1).toBe(r.real);
          if (!r.real) return;
          // Back from the reported point to V1, then the three leg lengths.
          const x = r.pose.x - c.q * Math.cos(r.phi.re + c.qAngle), y = r.pose.y - c.q * Math.sin(r.phi.re + c.qAngle);
          const v = vertices({ ...c, x, y, phi: r.phi.re });
          const lengths = [legsTriangle.b1, legsTriangle.b2, legsTriangle.b3];
          v.forEach(([vx, vy], i) => {
            const [px, py] = c.p[i] as [number, number];
            expect(Math.abs(Math.hypot(vx - px, vy - py) - (lengths[i] as number))).toBeLessThan(1e-8);
          });
        });
      }),
      { numRuns: 200, seed: 7 },
    );
  });

  test('the octic divides exactly by 1 + t² for a general triangle', () => {
    fc.assert(
      fc.property(caseArb, (c) => {
        setUp(c);
        expect(legsTriangleSextic(0.4).remainder).toBeLessThan(1e-13);
      }),
      { numRuns: 100, seed: 3 },
    );
  });

  test.each(forwardCases.slice(0, 6).map((c, i) => [i, c] as const))('3RRR case %i: the kernel given the elbows, legs b and an equilateral triangle is threeRRRForward', (_i, c) => {
    const g = c.geometry;
    const th = anglesOf(c.theta);
    const expected = threeRRRForward(g, th);
    const d = [g.a1 * Math.cos(th[0]), g.a1 * Math.sin(th[0])] as const;
    const e = [g.Qx + g.a2 * Math.cos(th[1]), g.a2 * Math.sin(th[1])] as const;
    const f = [g.Rx + g.a3 * Math.cos(th[2]), g.Ry + g.a3 * Math.sin(th[2])] as const;
    Object.assign(legsTriangle, {
      dx: d[0],
      dy: d[1],
      ux: e[0] - d[0],
      uy: e[1] - d[1],
      vx: f[0] - d[0],
      vy: f[1] - d[1],
      b1: g.b1,
      b2: g.b2,
      b3: g.b3,
      s: g.h,
      t: g.h,
      cb: Math.cos(Math.PI / 3),
      sb: Math.sin(Math.PI / 3),
      r: g.h / Math.sqrt(3),
      rc: Math.cos(Math.PI / 6),
      rs: Math.sin(Math.PI / 6),
      tol: 1e-9 * Math.max(1, g.h, g.a1, g.a2, g.a3, g.b1, g.b2, g.b3),
    });
    expect(legsTriangleSolve()).toBe(true);
    const roots = legsTriangleRoots();
    roots.forEach((r, k) => {
      const x = expected[k] as ForwardRoot;
      expect(r.real).toBe(x.real);
      expect(angleDistance(r.phi.re, x.phi.re)).toBeLessThan(1e-9);
      expect(Math.abs(r.phi.im - x.phi.im)).toBeLessThan(1e-9);
      if (r.real) expect(Math.hypot(r.pose.x - x.pose.x, r.pose.y - x.pose.y)).toBeLessThan(1e-9);
    });
  });
});
