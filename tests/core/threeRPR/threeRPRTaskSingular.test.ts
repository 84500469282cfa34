// 3-RPR workspace and type-2 curves at constant φ: the reference points, vertices on the locus (legs concurrent), inside the workspace and close together, an independent grid of det signs, ends on the boundary, a split conic, degenerate designs.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import {
  arcsBounds,
  threeRPRCircumradius,
  threeRPRInverse,
  threeRPRTaskSingularCurves,
  threeRPRWorkspace,
  threeRPRWorkspaceAnnuli,
  type ThreeRPRGeometry,
  type Vec2,
} from '../../../src/core';
import { between, betaOf, geometryArb, reference, type2Of } from './threeRPRTestUtils';

/** Distance from p to the nearest segment of the polylines. */
function distanceToCurves(curves: readonly Vec2[][], p: readonly [number, number]): number {
  let best = Infinity;
  for (const c of curves) {
    for (let k = 0; k + 1 < c.length; k++) {
      const a = c[k] as Vec2, b = c[k + 1] as Vec2;
      const sx = b.x - a.x, sy = b.y - a.y;
      const s2 = sx * sx + sy * sy;
      const t = s2 > 0 ? Math.min(1, Math.max(0, ((p[0] - a.x) * sx + (p[1] - a.y) * sy) / s2)) : 0;
      best = Math.min(best, Math.hypot(p[0] - a.x - t * sx, p[1] - a.y - t * sy));
    }
  }
  return best;
}

const sizeOf = (g: ThreeRPRGeometry, phi: number): number => {
  const b = arcsBounds(threeRPRWorkspace(g, phi));
  return b ? Math.max(b.xMax - b.xMin, b.yMax - b.yMin) : 0;
};

/** A lab-scale design with a stroke, and an orientation. */
const designArb = fc.record({ g: geometryArb, rmin: between(0, 0.4), rmax: between(0.8, 2.5), phi: between(-Math.PI, Math.PI) }).map(({ g, rmin, rmax, phi }) => ({ g: { ...g, rmin, rmax }, phi }));

describe('threeRPRWorkspace', () => {
  test('the annuli: B1 in annulus i exactly when leg i is within the stroke (property)', () => {
    fc.assert(
      fc.property(designArb, between(-3, 3), between(-3, 3), ({ g, phi }, x, y) => {
        const rho = threeRPRInverse(g, { x, y, phi });
        threeRPRWorkspaceAnnuli(g, phi).forEach((a, i) => {
          const d = Math.hypot(x - a.center.x, y - a.center.y);
          expect(Math.abs(d - (rho[i] as number))).toBeLessThan(1e-12);
          expect(a.inner).toBe(g.rmin);
          expect(a.outer).toBe(g.rmax);
        });
      }),
      { numRuns: 200, seed: 3 },
    );
  });
});

describe('threeRPRTaskSingularCurves', () => {
  test('literature design at φ = 0.6: the curves pass within 2e-3 of the design size of every reference point', () => {
    for (const c of reference.type2) {
      const curves = threeRPRTaskSingularCurves(c.geometry, c.phi);
      expect(curves.length).toBeGreaterThan(0);
      const size = Math.max(c.geometry.d1, c.geometry.d2, c.geometry.d3, c.geometry.A2x, Math.hypot(c.geometry.A3x, c.geometry.A3y));
      for (const p of c.points) expect(distanceToCurves(curves, p as [number, number])).toBeLessThan(2e-3 * size);
    }
  });

  test('every vertex is on the locus: the leg lines concur, |det A| ≤ 1e-9 with unit directions and moments over L (property)', () => {
    fc.assert(
      fc.property(designArb, ({ g, phi }) => {
        const L = threeRPRCircumradius(g);
        for (const c of threeRPRTaskSingularCurves(g, phi)) for (const v of c) expect(Math.abs(type2Of(g, { x: v.x, y: v.y, phi }, L))).toBeLessThan(1e-9);
      }),
      { numRuns: 200, seed: 1 },
    );
  });

  test('the leg lines meet in one point at a vertex (or are parallel): the least-squares meeting point is on all three', () => {
    fc.assert(
      fc.property(designArb, ({ g, phi }) => {
        const beta = betaOf(g);
        for (const c of threeRPRTaskSingularCurves(g, phi)) {
          for (const v of c.filter((_, k) => k % 7 === 0)) {
            const B = [
              [v.x, v.y],
              [v.x + g.d1 * Math.cos(phi), v.y + g.d1 * Math.sin(phi)],
              [v.x + g.d3 * Math.cos(phi + beta), v.y + g.d3 * Math.sin(phi + beta)],
            ];
            const A = [[0, 0], [g.A2x, 0], [g.A3x, g.A3y]];
            // Unit normals ni of the leg lines and offsets ni·Ai; least squares for the meeting point.
            const lines = B.map((b, i) => {
              const a = A[i] as number[];
              const dx = (b[0] as number) - (a[0] as number), dy = (b[1] as number) - (a[1] as number), n = Math.hypot(dx, dy);
              const nx = -dy / n, ny = dx / n;
              return { nx, ny, o: nx * (a[0] as number) + ny * (a[1] as number) };
            });
            let sxx = 0, sxy = 0, syy = 0, bx = 0, by = 0;
            for (const l of lines) {
              sxx += l.nx * l.nx;
              sxy += l.nx * l.ny;
              syy += l.ny * l.ny;
              bx += l.nx * l.o;
              by += l.ny * l.o;
            }
            const det = sxx * syy - sxy * sxy;
            if (det < 1e-6) continue; // (nearly) parallel legs: they meet at infinity
            const px = (syy * bx - sxy * by) / det, py = (sxx * by - sxy * bx) / det;
            const miss = Math.max(...lines.map((l) => Math.abs(l.nx * px + l.ny * py - l.o)));
            expect(miss / Math.max(1, Math.hypot(px, py))).toBeLessThan(1e-7);
          }
        }
      }),
      { numRuns: 100, seed: 5 },
    );
  });

  test('vertices lie in the workspace, neighbours at most 1 % of its size apart, open ends on a stroke end (property)', () => {
    fc.assert(
      fc.property(designArb, ({ g, phi }) => {
        const size = sizeOf(g, phi);
        const tol = 1e-9 * Math.max(1, g.rmax);
        for (const c of threeRPRTaskSingularCurves(g, phi)) {
          expect(c.length).toBeGreaterThanOrEqual(2);
          for (const v of c) {
            for (const r of threeRPRInverse(g, { x: v.x, y: v.y, phi })) {
              expect(r).toBeGreaterThanOrEqual(g.rmin - tol);
              expect(r).toBeLessThanOrEqual(g.rmax + tol);
            }
          }
          for (let k = 0; k + 1 < c.length; k++) expect(Math.hypot((c[k + 1] as Vec2).x - (c[k] as Vec2).x, (c[k + 1] as Vec2).y - (c[k] as Vec2).y)).toBeLessThanOrEqual(0.01 * size);
          const first = c[0] as Vec2, last = c[c.length - 1] as Vec2;
          if (first.x === last.x && first.y === last.y) continue;
          for (const end of [first, last]) {
            const rho = threeRPRInverse(g, { x: end.x, y: end.y, phi });
            // Bisected in α: where the conic is nearly split, X(α) runs fast and the end is placed to ~1e-9 only.
            expect(Math.min(...rho.map((r) => Math.min(Math.abs(r - g.rmin), Math.abs(r - g.rmax))))).toBeLessThan(1e-8 * Math.max(1, g.rmax));
          }
        }
      }),
      { numRuns: 200, seed: 2 },
    );
  });

  test('completeness: every sign change of det A between neighbours of a fine grid inside the workspace is next to a curve (property)', () => {
    fc.assert(
      fc.property(designArb, ({ g, phi }) => {
        const b = arcsBounds(threeRPRWorkspace(g, phi));
        if (!b) return;
        const curves = threeRPRTaskSingularCurves(g, phi);
        const n = 60;
        const cell = Math.max(b.xMax - b.xMin, b.yMax - b.yMin) / n;
        const inside = (x: number, y: number): boolean => threeRPRInverse(g, { x, y, phi }).every((r) => r >= g.rmin && r <= g.rmax);
        for (let j = 0; j <= n; j++) {
          for (let i = 0; i < n; i++) {
            const x0 = b.xMin + i * cell, x1 = x0 + cell, y = b.yMin + j * cell;
            if (!inside(x0, y) || !inside(x1, y)) continue;
            const f0 = type2Of(g, { x: x0, y, phi }), f1 = type2Of(g, { x: x1, y, phi });
            if ((f0 < 0) === (f1 < 0)) continue;
            expect(distanceToCurves(curves, [0.5 * (x0 + x1), y])).toBeLessThan(1.5 * cell);
          }
        }
      }),
      { numRuns: 60, seed: 6 },
    );
  });

  test('a split conic: with A3 level with B3 − B1 at φ = 0 every B1 on the x axis has three parallel legs', () => {
    const d1 = 0.8, d3 = 0.6, beta = 1.2;
    const g: ThreeRPRGeometry = { A2x: 1.4, A3x: 0.2, A3y: d3 * Math.sin(beta), d1, d2: Math.sqrt(d1 * d1 + d3 * d3 - 2 * d1 * d3 * Math.cos(beta)), d3, rmin: 0.05, rmax: 2 };
    const curves = threeRPRTaskSingularCurves(g, 0);
    // Points of the x axis inside the workspace lie on the curves.
    let checked = 0;
    for (let x = -1; x <= 2.5; x += 0.1) {
      const rho = threeRPRInverse(g, { x, y: 0, phi: 0 });
      if (!rho.every((r) => r >= g.rmin && r <= g.rmax)) continue;
      checked++;
      expect(distanceToCurves(curves, [x, 0])).toBeLessThan(1e-9);
    }
    expect(checked).toBeGreaterThan(5);
  });

  test('[] when the workspace is empty, and when every posture is singular (A1 = A2 = A3)', () => {
    const g: ThreeRPRGeometry = { A2x: 10, A3x: 5, A3y: 9, d1: 0.5, d2: 0.5, d3: 0.5, rmin: 0.1, rmax: 1 };
    expect(threeRPRWorkspace(g, 0)).toEqual([]);
    expect(threeRPRTaskSingularCurves(g, 0)).toEqual([]);
    const all: ThreeRPRGeometry = { A2x: 0, A3x: 0, A3y: 0, d1: 0.5, d2: 0.6, d3: 0.7, rmin: 0, rmax: 2 };
    expect(threeRPRTaskSingularCurves(all, 0.3)).toEqual([]);
  });

  test('RangeError for a bad geometry or φ', () => {
    const g: ThreeRPRGeometry = { A2x: 1.5, A3x: 0.4, A3y: 1.6, d1: 0.6, d2: 0.5, d3: 0.55, rmin: 0.05, rmax: 3 };
    expect(() => threeRPRTaskSingularCurves(g, NaN)).toThrow(/^phi /);
    expect(() => threeRPRTaskSingularCurves({ ...g, rmax: 0 }, 0)).toThrow(/^rmax /);
  });
});
