// Five-bar workspace arcs: on the annulus circles, only where the other annulus admits them, and enclosing exactly the reachable set.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { fiveBarAnnuli, fiveBarForwardBranch, fiveBarInverse, fiveBarWorkspace, inAnnulus, type Arc, type FiveBarGeometry, type Vec2 } from '../../../src/core';
import { angleArb, geometryArb, namedGeometries, scaleOf, uniformArb } from './fiveBarArbitraries';

const TWO_PI = 2 * Math.PI;
const pointOn = (arc: Arc, angle: number): Vec2 => ({
  x: arc.center.x + arc.radius * Math.cos(angle),
  y: arc.center.y + arc.radius * Math.sin(angle),
});

/** Distance from p to the nearest of the other annulus's two circles. */
function distanceToOtherBoundary(g: FiveBarGeometry, arc: Arc, p: Vec2): number {
  const other = fiveBarAnnuli(g)[1 - arc.annulus];
  if (!other) return Infinity;
  const d = Math.hypot(p.x - other.center.x, p.y - other.center.y);
  return Math.min(Math.abs(d - other.outer), Math.abs(d - other.inner));
}

/** Crossings of the ray from p in +x with the arcs: odd exactly when p is enclosed. */
function rayCrossings(arcs: Arc[], p: Vec2): number {
  let count = 0;
  for (const arc of arcs) {
    const dy = p.y - arc.center.y;
    const half = arc.radius * arc.radius - dy * dy;
    if (half <= 0) continue;
    for (const dx of [Math.sqrt(half), -Math.sqrt(half)]) {
      if (arc.center.x + dx <= p.x) continue;
      const angle = Math.atan2(dy, dx);
      const along = (((angle - arc.start) % TWO_PI) + TWO_PI) % TWO_PI;
      if (along <= arc.end - arc.start) count++;
    }
  }
  return count;
}

describe('fiveBarWorkspace', () => {
  test.each(namedGeometries)('arcs of the %s design lie on annulus circles, inside the other annulus, with reach just inside and none just outside', (_, g) => {
    const arcs = fiveBarWorkspace(g);
    expect(arcs.length).toBeGreaterThan(0);
    const annuli = fiveBarAnnuli(g);
    const offset = 1e-7 * scaleOf(g);
    let probes = 0;
    for (const arc of arcs) {
      const own = annuli[arc.annulus];
      expect(own).toBeDefined();
      if (!own) continue;
      expect(arc.center).toEqual(own.center);
      expect(arc.radius).toBe(arc.kind === 'outer' ? own.outer : own.inner);
      expect(arc.end).toBeGreaterThan(arc.start);
      expect(arc.end - arc.start).toBeLessThanOrEqual(TWO_PI + 1e-12);
      for (let k = 0; k <= 16; k++) {
        const angle = arc.start + ((arc.end - arc.start) * k) / 16;
        const p = pointOn(arc, angle);
        const other = annuli[1 - arc.annulus];
        if (other) expect(inAnnulus(p, other, 1e-9)).toBe(true);
        // Probe across the boundary, away from the corners where the other annulus's boundary is near too.
        if (distanceToOtherBoundary(g, arc, p) < 5 * offset) continue;
        const inward = arc.kind === 'outer' ? -offset : offset;
        const inside = pointOn({ ...arc, radius: arc.radius + inward }, angle);
        const outside = pointOn({ ...arc, radius: arc.radius - inward }, angle);
        expect(fiveBarInverse(g, inside)).toHaveLength(4);
        expect(fiveBarInverse(g, outside)).toEqual([]);
        probes++;
      }
    }
    expect(probes).toBeGreaterThan(0);
  });

  test('on random designs the arcs enclose exactly the points fiveBarInverse can reach', () => {
    let reachable = 0;
    let unreachable = 0;
    // Half the probes near a reachable point (random θ through the forward kinematics, then nudged), half anywhere.
    const probe = fc.tuple(geometryArb, angleArb, angleArb, uniformArb(-1, 1), uniformArb(-1, 1), fc.boolean());
    fc.assert(
      fc.property(probe, ([g, t1, t2, u, v, nearReachable]) => {
        const arcs = fiveBarWorkspace(g);
        const reach = g.L1 + g.L2;
        const anchor = nearReachable ? fiveBarForwardBranch(g, t1, t2, 1) : null;
        const spread = anchor ? 0.2 * reach : reach;
        const p = { x: (anchor?.x ?? 0) + spread * u, y: (anchor?.y ?? 0) + spread * v };
        const annuli = fiveBarAnnuli(g);
        // Skip points within rounding of a circle, where membership is a coin toss.
        const margin = Math.min(
          ...annuli.flatMap((a) => {
            const d = Math.hypot(p.x - a.center.x, p.y - a.center.y);
            return [Math.abs(d - a.outer), Math.abs(d - a.inner)];
          }),
        );
        fc.pre(margin > 1e-9 * scaleOf(g));
        const reached = fiveBarInverse(g, p).length > 0;
        if (reached) reachable++;
        else unreachable++;
        expect(rayCrossings(arcs, p) % 2 === 1).toBe(reached);
      }),
      { numRuns: 2000 },
    );
    expect(reachable).toBeGreaterThan(150);
    expect(unreachable).toBeGreaterThan(150);
  });

  test('concentric annuli whose inner circles are 3e-9 apart: only the larger inner circle bounds the workspace (found by the property test above)', () => {
    const g = { b: 0, L1: 0.05, L2: 2.999995142291386, L3: 2.9999951453413813, L4: 0.05 };
    const arcs = fiveBarWorkspace(g);
    expect(arcs.map((a) => [a.kind, a.radius])).toEqual([
      ['outer', g.L1 + g.L2],
      ['inner', g.L3 - g.L4],
    ]);
    // A point in the thin ring between the two inner circles is in the hole of the second annulus: unreachable, outside.
    const p = { x: 0, y: -2.9499951437 };
    expect(fiveBarInverse(g, p)).toEqual([]);
    expect(rayCrossings(arcs, p) % 2).toBe(0);
  });

  test('identical annuli whose centres are a subnormal apart (b = 5e-324) bound the workspace once (found by the property test above)', () => {
    const g = { b: 5e-324, L1: 2.9999999807681887, L2: 2.999999945051968, L3: 2.999999945051968, L4: 2.9999999807681887 };
    const arcs = fiveBarWorkspace(g);
    // One outer and one inner circle, each whole: the two annuli are the same annulus.
    expect(arcs.map((a) => [a.annulus, a.kind, a.end - a.start])).toEqual([
      [0, 'outer', TWO_PI],
      [0, 'inner', TWO_PI],
    ]);
    const p = { x: -0.979496493935585 * (g.L1 + g.L2), y: -0.2014612052589655 * (g.L1 + g.L2) };
    expect(fiveBarInverse(g, p)).toHaveLength(4);
    expect(rayCrossings(arcs, p) % 2).toBe(1);
  });

  test('disjoint annuli give no arcs', () => {
    expect(fiveBarWorkspace({ b: 10, L1: 1, L2: 1, L3: 1, L4: 1 })).toEqual([]);
  });
});
