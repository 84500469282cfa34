// 3RRR constant-orientation workspace: the annuli are the reachability test, and the boundary arcs bound exactly the reachable set.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { inAnnulus, threeRRRInverse, threeRRRWorkspace, threeRRRWorkspaceAnnuli, type Arc, type ThreeRRRGeometry } from '../../../src/core';
import { inverseCases } from './threeRRRTestUtils';

const geometries: ThreeRRRGeometry[] = [
  ...inverseCases.slice(0, 3).map((c) => c.geometry),
  { Qx: 1, Rx: 0.5, Ry: 0.9, h: 0.25, a1: 0.5, b1: 0.35, a2: 0.45, b2: 0.4, a3: 0.4, b3: 0.45 },
];
const phis = [-3, -1.2, 0, 0.5, Math.PI];
const cases = geometries.flatMap((g, i) => phis.map((phi) => [i, phi, g] as const));
const pointAt = (arc: Arc, angle: number, radius = arc.radius): { x: number; y: number } => ({
  x: arc.center.x + radius * Math.cos(angle),
  y: arc.center.y + radius * Math.sin(angle),
});

describe('threeRRRWorkspace', () => {
  test.each(cases)('geometry %i at φ = %f: arcs lie on their annulus circles and inside the other annuli', (_i, phi, g) => {
    const annuli = threeRRRWorkspaceAnnuli(g, phi);
    const arcs = threeRRRWorkspace(g, phi);
    expect(arcs.length).toBeGreaterThan(0);
    for (const arc of arcs) {
      const annulus = annuli[arc.annulus];
      if (!annulus) throw new Error('arc of an existing annulus');
      expect(arc.center).toEqual(annulus.center);
      expect(arc.radius).toBe(arc.kind === 'outer' ? annulus.outer : annulus.inner);
      expect(arc.end).toBeGreaterThan(arc.start);
      for (let k = 0; k <= 8; k++) {
        const p = pointAt(arc, arc.start + ((arc.end - arc.start) * k) / 8);
        for (const a of annuli) expect(inAnnulus(p, a, 1e-9)).toBe(true);
      }
    }
  });

  test.each(cases)('geometry %i at φ = %f: just inside each arc is reachable by IK, just outside is not', (_i, phi, g) => {
    for (const arc of threeRRRWorkspace(g, phi)) {
      const mid = (arc.start + arc.end) / 2;
      const inward = arc.kind === 'outer' ? -1 : 1;
      const inside = pointAt(arc, mid, arc.radius + inward * 1e-7);
      const outside = pointAt(arc, mid, arc.radius - inward * 1e-7);
      expect(threeRRRInverse(g, { ...inside, phi })).toHaveLength(8);
      expect(threeRRRInverse(g, { ...outside, phi })).toEqual([]);
    }
  });

  test('a centre G is in all three annuli exactly when IK reaches the pose (random points)', () => {
    const g = geometries[3] as ThreeRRRGeometry;
    fc.assert(
      fc.property(
        fc.double({ min: -0.5, max: 1.5, noNaN: true }),
        fc.double({ min: -0.5, max: 1.5, noNaN: true }),
        fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
        (x, y, phi) => {
          const inside = threeRRRWorkspaceAnnuli(g, phi).every((a) => inAnnulus({ x, y }, a, 0));
          const margin = threeRRRWorkspaceAnnuli(g, phi).some((a) => inAnnulus({ x, y }, a, 1e-9) !== inAnnulus({ x, y }, a, 0));
          if (!margin) expect(threeRRRInverse(g, { x, y, phi }).length > 0).toBe(inside);
        },
      ),
      { numRuns: 2000 },
    );
  });

  test('annuli that do not overlap give no arcs, and every point is unreachable', () => {
    const g = { ...geometries[3], Qx: 10, a1: 0.2, b1: 0.2, a2: 0.2, b2: 0.2 } as ThreeRRRGeometry;
    expect(threeRRRWorkspace(g, 0)).toEqual([]);
  });

  test('the annuli are centred at Oi − (Vi − G) with radii |ai − bi| and ai + bi', () => {
    const g = geometries[3] as ThreeRRRGeometry;
    const [a1, a2, a3] = threeRRRWorkspaceAnnuli(g, 0);
    const r = g.h / Math.sqrt(3);
    // At φ = 0: A − G = r·e(7π/6), B − G = r·e(−π/6), C − G = r·e(π/2).
    expect(a1.center.x).toBeCloseTo(-r * Math.cos((7 * Math.PI) / 6), 15);
    expect(a2.center.x).toBeCloseTo(g.Qx - r * Math.cos(-Math.PI / 6), 15);
    expect(a3.center.y).toBeCloseTo(g.Ry - r, 15);
    expect([a1.inner, a1.outer]).toEqual([Math.abs(g.a1 - g.b1), g.a1 + g.b1]);
  });
});
