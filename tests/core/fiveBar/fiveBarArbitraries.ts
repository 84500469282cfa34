// Shared fast-check generators and helpers for the five-bar tests: random geometries, angles and tolerant comparisons.
import fc from 'fast-check';
import type { FiveBarGeometry, Vec2 } from '../../../src/core';
import { angleDiff } from '../../../src/core';

/**
 * Numbers in [min, max]: mostly spread evenly (fc.double alone favours the bounds and values near 0, by float
 * index), and sometimes fc.double's own picks so the edge cases stay in.
 */
export function uniformArb(min: number, max: number): fc.Arbitrary<number> {
  const even = fc.integer({ min: 0, max: 1 << 30 }).map((k) => min + ((max - min) * k) / (1 << 30));
  return fc.oneof({ arbitrary: even, weight: 4 }, { arbitrary: fc.double({ min, max, noNaN: true, noDefaultInfinity: true }), weight: 1 });
}

const length = uniformArb(0.05, 3);

/** Random five-bar designs, including a negative base and bars of very different lengths. */
export const geometryArb: fc.Arbitrary<FiveBarGeometry> = fc.record({
  b: uniformArb(-1.5, 3),
  L1: length,
  L2: length,
  L3: length,
  L4: length,
});

export const angleArb = uniformArb(-Math.PI, Math.PI);

/** Typical size of a design, for relative tolerances. */
export const scaleOf = (g: FiveBarGeometry): number => Math.max(1, Math.abs(g.b), g.L1, g.L2, g.L3, g.L4);

export const sameAngles = (a: readonly [number, number], b: readonly [number, number], tol: number): boolean =>
  Math.abs(angleDiff(a[0], b[0])) <= tol && Math.abs(angleDiff(a[1], b[1])) <= tol;

export const samePoint = (a: Vec2, b: Vec2, tol: number): boolean => Math.hypot(a.x - b.x, a.y - b.y) <= tol;

/** Hand-picked designs, from a generic one to coincidences (b = 0, L1 = L2, L2 = L3, b = L1) that stress the curves. */
export const namedGeometries: [string, FiveBarGeometry][] = [
  ['paper-like', { b: 1, L1: 1, L2: 1.2, L3: 1.2, L4: 1 }],
  ['generic', { b: 1.321223, L1: 1.61268, L2: 1.69279, L3: 1.913675, L4: 1.609848 }],
  ['long distal bars', { b: 0.5, L1: 0.4, L2: 2.1, L3: 1.7, L4: 0.6 }],
  ['long cranks', { b: 1.2, L1: 2, L2: 0.7, L3: 0.9, L4: 1.8 }],
  ['coincident bases', { b: 0, L1: 1, L2: 1.5, L3: 1.1, L4: 0.8 }],
  ['negative base', { b: -0.8, L1: 1.1, L2: 1.3, L3: 0.9, L4: 1.4 }],
  ['L1 = L2', { b: 1, L1: 1, L2: 1, L3: 1.3, L4: 0.7 }],
  ['L2 = L3', { b: 1, L1: 0.9, L2: 1.1, L3: 1.1, L4: 0.8 }],
  ['b = L1 and L4 = L2 + L3', { b: 1, L1: 1, L2: 0.6, L3: 0.5, L4: 1.1 }],
  ['tiny base', { b: 1e-6, L1: 1, L2: 1, L3: 1, L4: 1 }],
];
