// Five-bar singular curves: joint-space vertices have |B1B2| = L2 ± L3 and B1P ∥ B2P; task-space vertices have det A ≈ 0 in their working mode and end on the workspace boundary.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import {
  FIVE_BAR_WORKING_MODES,
  distance,
  fiveBarAnnuli,
  fiveBarB1,
  fiveBarB2,
  fiveBarForward,
  fiveBarInverseBranch,
  fiveBarJacobians,
  fiveBarJointSingularCurves,
  fiveBarTaskSingularCurves,
  fiveBarWorkingModes,
  type FiveBarGeometry,
  type Vec2,
  type WorkingModes,
} from '../../../src/core';
import { geometryArb, namedGeometries, scaleOf } from './fiveBarArbitraries';

const distanceOf = (g: FiveBarGeometry, kind: 'sum' | 'difference'): number => (kind === 'sum' ? g.L2 + g.L3 : Math.abs(g.L2 - g.L3));

/**
 * At a double root the forward solution is determined only to √ε, so P's offset from the line B1B2 is ~1e-8,
 * more when the distal bars are short against the design (rounding in B1, B2 is relative to its size) or |B1B2| is short (the chord position a ≈ (r1² − r2²)/2d then
 * amplifies rounding in d).
 */
function doubleRootTolerance(g: FiveBarGeometry, d: number): number {
  const longer = Math.max(g.L2, g.L3);
  return 3e-7 * (scaleOf(g) / Math.min(g.L2, g.L3)) * Math.max(1, longer / d);
}

/** Distance from p to the nearest annulus circle of either chain: 0 on the workspace boundary of some chain. */
function boundaryDistance(g: FiveBarGeometry, p: Vec2): number {
  return Math.min(
    ...fiveBarAnnuli(g).flatMap((a) => {
      const d = Math.hypot(p.x - a.center.x, p.y - a.center.y);
      return [Math.abs(d - a.outer), Math.abs(d - a.inner)];
    }),
  );
}

/** The designs of the table except the deliberately degenerate one (b = L1 with L4 = L2 + L3 puts B1 on A2). */
const wellPosed = namedGeometries.filter(([name]) => !name.startsWith('b = L1'));

/** Checks every vertex; violations are collected (expect per vertex is too slow for property runs) and reported together. */
function checkJointCurves(g: FiveBarGeometry): number {
  let vertices = 0;
  const problems: string[] = [];
  for (const curve of fiveBarJointSingularCurves(g)) {
    const d = distanceOf(g, curve.kind);
    if (curve.points.length < 2) problems.push(`${curve.kind} curve with ${curve.points.length} vertex`);
    curve.points.forEach((v, i) => {
      vertices++;
      if (Math.abs(v.x) > Math.PI || Math.abs(v.y) > Math.PI) problems.push(`vertex ${i} outside the square`);
      const gap = Math.abs(distance(fiveBarB1(g, v.x), fiveBarB2(g, v.y)) - d);
      if (!(gap < 1e-12 * scaleOf(g))) problems.push(`vertex ${i}: | |B1B2| − d | = ${gap}`);
      const positions = fiveBarForward(g, v.x, v.y);
      // The forward solver accepts a tangency within its rounding tolerance (1e-12·L2²). Rounding in |B1B2| is
      // amplified by (L2 + L3)/|B1B2| in the chord position, so on a short 'difference' curve or a tiny loop it can
      // land just past that tolerance: a missing double root is a problem only for a well-conditioned vertex.
      if (positions.length !== 2 && gap * Math.max(1, (g.L2 + g.L3) / d) < 1e-15 * scaleOf(g)) problems.push(`vertex ${i}: ${positions.length} forward solutions`);
      for (const p of positions) {
        const type2 = Math.abs(fiveBarJacobians(g, v.x, v.y, p).type2);
        if (!(type2 < doubleRootTolerance(g, d))) problems.push(`vertex ${i}: |type2| = ${type2}`);
      }
      // Consecutive vertices are close: a jump would be a line drawn across the square at a wrap.
      const next = curve.points[i + 1];
      if (next && !(Math.hypot(next.x - v.x, next.y - v.y) < 0.5)) problems.push(`jump after vertex ${i}`);
    });
  }
  expect(problems).toEqual([]);
  return vertices;
}

function checkTaskCurves(g: FiveBarGeometry, modes: WorkingModes): number {
  const tol = 1e-9 * scaleOf(g);
  let vertices = 0;
  const problems: string[] = [];
  for (const curve of fiveBarTaskSingularCurves(g, modes)) {
    const points = curve.points;
    const first = points[0];
    const last = points[points.length - 1];
    if (!first || !last || points.length < 2) {
      problems.push(`${curve.kind} curve with ${points.length} vertex`);
      continue;
    }
    const closed = Math.hypot(first.x - last.x, first.y - last.y) < tol;
    // An open curve stops where a chain's working mode changes: on the workspace boundary, not a sample short.
    if (!closed && !(boundaryDistance(g, first) < tol && boundaryDistance(g, last) < tol)) {
      problems.push(`open ${curve.kind} curve ends ${boundaryDistance(g, first)}, ${boundaryDistance(g, last)} from the boundary`);
    }
    points.forEach((p, i) => {
      vertices++;
      const theta = fiveBarInverseBranch(g, p, modes);
      if (!theta) {
        // Only P on a base with a folded chain of equal bars (infinitely many θ) has no inverse solution.
        if (!(boundaryDistance(g, p) < tol)) problems.push(`vertex ${i} unreachable`);
        return;
      }
      const j = fiveBarJacobians(g, theta[0], theta[1], p);
      const type1 = Math.min(Math.abs(j.type1[0]), Math.abs(j.type1[1]));
      if (type1 < 1e-4) {
        // Near a chain's own singularity the inverse angles are determined only to about ε/type1, up to √ε on it;
        // such a vertex must be that close to the workspace boundary (the distance is at most ~L·type1).
        if (!(boundaryDistance(g, p) < 2 * scaleOf(g) * type1 + tol)) problems.push(`vertex ${i}: type1 ${type1} off the boundary`);
        return;
      }
      // The inverse angles carry rounding amplified by ~1/type1, and type2 divides by L2·L3.
      const type2Tolerance = 1e-9 + (1e-13 * scaleOf(g) ** 2) / (g.L2 * g.L3 * type1);
      if (!(Math.abs(j.type2) < type2Tolerance)) problems.push(`vertex ${i}: |type2| = ${Math.abs(j.type2)}`);
      const found = fiveBarWorkingModes(g, theta[0], theta[1], p);
      if (found[0] !== modes[0] || found[1] !== modes[1]) problems.push(`vertex ${i}: working modes ${found.join(',')}`);
    });
  }
  expect(problems).toEqual([]);
  return vertices;
}

describe('fiveBarJointSingularCurves', () => {
  test.each(wellPosed)('vertices of the %s design have |B1B2| = L2 ± L3 and B1P ∥ B2P', (_, g) => {
    expect(checkJointCurves(g)).toBeGreaterThan(50);
  });

  test('random designs: every vertex is singular and no line jumps', () => {
    fc.assert(
      fc.property(geometryArb, (g) => {
        fc.pre(Math.abs(g.L2 - g.L3) > 1e-3);
        checkJointCurves(g);
      }),
      { numRuns: 150 },
    );
  });

  test('the sum curve of a symmetric design reaches the edges of the square on both sides', () => {
    const g = { b: 1, L1: 1, L2: 1.2, L3: 1.2, L4: 1 };
    const ends = fiveBarJointSingularCurves(g)
      .filter((c) => c.kind === 'sum')
      .flatMap((c) => [c.points[0], c.points[c.points.length - 1]])
      .filter((p): p is Vec2 => p !== undefined);
    expect(ends.some((p) => p.x === Math.PI)).toBe(true);
    expect(ends.some((p) => p.x === -Math.PI)).toBe(true);
  });

  test('L2 = L3 has no difference curve (B1 = B2 is isolated postures), and the sum curve is still there', () => {
    const curves = fiveBarJointSingularCurves({ b: 1, L1: 0.9, L2: 1.1, L3: 1.1, L4: 0.8 });
    expect(curves.some((c) => c.kind === 'difference')).toBe(false);
    expect(curves.some((c) => c.kind === 'sum')).toBe(true);
  });

  test('a design whose distal bars cannot span |B1B2| has no curve of that kind', () => {
    // |B1B2| ≥ b − L1 − L4 = 6 > L2 + L3 = 2: never stretched.
    expect(fiveBarJointSingularCurves({ b: 8, L1: 1, L2: 1, L3: 1, L4: 1 })).toEqual([]);
  });
});

describe('fiveBarTaskSingularCurves', () => {
  const cases = wellPosed.flatMap(([name, g]) => FIVE_BAR_WORKING_MODES.map((m) => [name, m.join(''), g, m] as const));
  test.each(cases)('vertices of the %s design in working mode %s are type-2 singular in that mode', (_, __, g, modes) => {
    checkTaskCurves(g, modes);
  });

  test('every well-posed design has task-space singular curves in some working mode', () => {
    for (const [, g] of wellPosed) {
      const total = FIVE_BAR_WORKING_MODES.reduce((n, m) => n + fiveBarTaskSingularCurves(g, m).length, 0);
      expect(total).toBeGreaterThan(0);
    }
  });

  test('random designs: every vertex is singular in its working mode and open curves end on the boundary', () => {
    fc.assert(
      fc.property(geometryArb, fc.constantFrom(...FIVE_BAR_WORKING_MODES), (g, modes) => {
        fc.pre(Math.abs(g.L2 - g.L3) > 1e-3);
        checkTaskCurves(g, modes);
      }),
      { numRuns: 200 },
    );
  });
});
