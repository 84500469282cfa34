// 3RRR type-2 curves at constant φ: every vertex has det A = 0 (normalised rows) in its working modes, neighbours ≤ 1 % of the workspace apart, and every point of the locus found by an independent fine-grid scan lies on a returned curve.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import {
  THREE_RRR_WORKING_MODES,
  threeRRRInverseBranch,
  threeRRRJacobians,
  threeRRRLinesMeet,
  threeRRRTaskSingularCurves,
  type Sign,
  type ThreeRRRGeometry,
  type Vec2,
} from '../../../src/core';
import { polylineDistance, referenceDet, singularCases, taskReferencePoints, workspaceDiameter, type SingularCase } from './threeRRRSingularReference';
import { reachableGeometryAndPose } from './threeRRRTestUtils';

type Modes = readonly [Sign, Sign, Sign];

/** The invariants of every returned curve: on the locus in these working modes, inside the workspace, finely spaced. */
function checkInvariants(g: ThreeRRRGeometry, phi: number, wm: Modes, curves: Vec2[][], diameter: number): void {
  for (const curve of curves) {
    expect(curve.length).toBeGreaterThanOrEqual(2);
    curve.forEach((v, k) => {
      expect(Number.isFinite(v.x) && Number.isFinite(v.y)).toBe(true);
      const pose = { x: v.x, y: v.y, phi };
      const theta = threeRRRInverseBranch(g, pose, wm);
      expect(theta, `vertex ${k} (${v.x}, ${v.y}) is reachable`).not.toBeNull();
      if (!theta) return;
      expect(Math.abs(threeRRRJacobians(g, theta, pose).type2)).toBeLessThanOrEqual(1e-9);
      const next = curve[k + 1];
      if (next) expect(Math.hypot(next.x - v.x, next.y - v.y)).toBeLessThanOrEqual(0.01 * diameter);
    });
  }
}

/** Every independently found locus point lies on a returned curve: within vertex spacing of a vertex, and next to a segment. */
function checkCoverage(g: ThreeRRRGeometry, phi: number, wm: Modes, curves: Vec2[][], diameter: number, gridSide: number): number {
  const reference = taskReferencePoints(g, phi, wm, gridSide);
  const far = reference.filter((p) => {
    const d = polylineDistance(p, curves);
    return d.vertex > 0.01 * diameter || d.segment > 1e-3 * diameter;
  });
  expect(far).toEqual([]);
  return reference.length;
}

describe.each(singularCases)('reference design "$name"', (c) => {
  const wm = c.task.workingModes as unknown as Modes;
  const curves = threeRRRTaskSingularCurves(c.geometry, c.task.phi, wm);
  const diameter = workspaceDiameter(c.geometry, c.task.phi);

  test('every vertex is on the locus, reachable in these working modes, and ≤ 1 % of the workspace from the next', () => {
    expect(curves.length).toBeGreaterThan(0);
    checkInvariants(c.geometry, c.task.phi, wm, curves, diameter);
  });

  test('every reference point (40-digit) lies on a returned curve', () => {
    const far = c.task.points.filter(([x, y]) => {
      const d = polylineDistance({ x: x as number, y: y as number }, curves);
      return d.vertex > 0.01 * diameter || d.segment > 1e-3 * diameter;
    });
    expect(far).toEqual([]);
  });

  test('every point of an independent 300² scan of det A lies on a returned curve', () => {
    expect(checkCoverage(c.geometry, c.task.phi, wm, curves, diameter, 300)).toBeGreaterThan(20);
  }, 30_000);

  test('at a vertex the lines DA, EB, FC meet (or are parallel)', () => {
    const curve = curves[0] as Vec2[];
    const v = curve[Math.floor(curve.length / 2)] as Vec2;
    const pose = { x: v.x, y: v.y, phi: c.task.phi };
    const theta = threeRRRInverseBranch(c.geometry, pose, wm);
    expect(theta).not.toBeNull();
    if (theta) expect(threeRRRLinesMeet(c.geometry, theta, pose).spread).toBeLessThan(1e-8);
  });
});

describe('all eight working modes of the symmetric design', () => {
  const c = singularCases[1] as SingularCase;
  test.each(THREE_RRR_WORKING_MODES.map((wm) => [wm.join(''), wm] as const))('modes %s: invariants and coverage', (_, wm) => {
    const phi = 0.4;
    const curves = threeRRRTaskSingularCurves(c.geometry, phi, wm);
    const diameter = workspaceDiameter(c.geometry, phi);
    checkInvariants(c.geometry, phi, wm, curves, diameter);
    checkCoverage(c.geometry, phi, wm, curves, diameter, 160);
  }, 30_000);
});

test('random reachable designs: invariants and coverage of a 120² scan', () => {
  fc.assert(
    fc.property(reachableGeometryAndPose(), fc.constantFrom(...THREE_RRR_WORKING_MODES), ({ g, pose }, wm) => {
      const curves = threeRRRTaskSingularCurves(g, pose.phi, wm);
      const diameter = workspaceDiameter(g, pose.phi);
      checkInvariants(g, pose.phi, wm, curves, diameter);
      checkCoverage(g, pose.phi, wm, curves, diameter, 120);
    }),
    { numRuns: 12, seed: 11 },
  );
}, 120_000);

test('an empty workspace has no curves', () => {
  const g = { Qx: 8, Rx: 4, Ry: 7, h: 0.2, a1: 0.3, b1: 0.3, a2: 0.3, b2: 0.3, a3: 0.3, b3: 0.3 };
  expect(threeRRRTaskSingularCurves(g, 0, [1, 1, 1])).toEqual([]);
});

describe('bad input throws a RangeError naming the field', () => {
  const g = singularCases[0]?.geometry as ThreeRRRGeometry;
  test.each([
    ['h', { ...g, h: 0 }],
    ['b2', { ...g, b2: -1 }],
    ['Qx', { ...g, Qx: NaN }],
    ['Ry', { ...g, Ry: Infinity }],
  ])('%s', (field, bad) => {
    expect(() => threeRRRTaskSingularCurves(bad, 0, [1, 1, 1])).toThrow(new RegExp(`^${field}\\b`));
    expect(() => threeRRRTaskSingularCurves(bad, 0, [1, 1, 1])).toThrow(RangeError);
  });
  test('phi', () => {
    expect(() => threeRRRTaskSingularCurves(g, NaN, [1, 1, 1])).toThrow(/^phi\b/);
  });
  test.each([[[1, 0, 1]], [[1, 1]], [[2, 1, -1]]])('workingModes %j', (wm) => {
    expect(() => threeRRRTaskSingularCurves(g, 0, wm as unknown as Modes)).toThrow(/^workingModes\b/);
  });
});

test('the reference det agrees with threeRRRJacobians (the two sides of every check above measure the same thing)', () => {
  const c = singularCases[0] as (typeof singularCases)[number];
  const pose = { x: 1, y: 0.9, phi: 0.3 };
  for (const wm of THREE_RRR_WORKING_MODES) {
    const theta = threeRRRInverseBranch(c.geometry, pose, wm);
    if (!theta) continue;
    expect(referenceDet(c.geometry, pose.phi, wm, pose.x, pose.y)).toBeCloseTo(threeRRRJacobians(c.geometry, theta, pose).type2, 12);
  }
});
