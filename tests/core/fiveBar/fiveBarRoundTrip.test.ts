// Five-bar round trips on random designs: FK(IK(P)) ∋ P and IK(FK(θ)) ∋ θ for every branch, with matching branch labels.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import {
  FIVE_BAR_WORKING_MODES,
  fiveBarAssemblyMode,
  fiveBarForward,
  fiveBarForwardBranch,
  fiveBarInverse,
  fiveBarInverseBranch,
  fiveBarJacobians,
  fiveBarWorkingModes,
  type FiveBarGeometry,
  type Vec2,
} from '../../../src/core';
import { angleArb, geometryArb, sameAngles, samePoint, scaleOf } from './fiveBarArbitraries';

const RUNS = 2000;
const TOL = 1e-9;
/** Closer than this to a singularity the solutions are determined only to about ε/margin (√ε at the singularity). */
const MIN_MARGIN = 1e-4;

/**
 * Distance from the nearest singularity: the normalised type-2 measure (which is also the assembly-mode cross
 * product) and type-1 measures (the working-mode cross products). Labels are ambiguous near 0.
 */
function labelMargins(g: FiveBarGeometry, theta: readonly [number, number], p: Vec2): number {
  const { type1, type2 } = fiveBarJacobians(g, theta[0], theta[1], p);
  return Math.min(Math.abs(type2), Math.abs(type1[0]), Math.abs(type1[1]));
}

describe('five-bar round trips', () => {
  test('IK(FK(θ)) contains θ for every FK branch, and the labels agree with the branches', () => {
    let checked = 0;
    fc.assert(
      fc.property(geometryArb, angleArb, angleArb, (g, t1, t2) => {
        const positions = fiveBarForward(g, t1, t2);
        const tol = TOL * scaleOf(g);
        positions.forEach((p, i) => {
          const assemblyMode = i === 0 ? 1 : -1;
          expect(samePoint(fiveBarForwardBranch(g, t1, t2, assemblyMode) ?? { x: NaN, y: NaN }, p, 0)).toBe(true);
          // Near a singularity the angles are ill-conditioned and the labels ambiguous.
          if (labelMargins(g, [t1, t2], p) < MIN_MARGIN) return;
          checked++;
          const modes = fiveBarWorkingModes(g, t1, t2, p);
          const back = fiveBarInverse(g, p);
          expect(back).toHaveLength(4);
          expect(fiveBarAssemblyMode(g, t1, t2, p)).toBe(assemblyMode);
          expect(back.some((theta) => sameAngles(theta, [t1, t2], tol))).toBe(true);
          const branch = fiveBarInverseBranch(g, p, modes);
          expect(branch && sameAngles(branch, [t1, t2], tol)).toBe(true);
        });
      }),
      { numRuns: RUNS },
    );
    expect(checked).toBeGreaterThan(RUNS / 4);
  });

  test('FK(IK(P)) contains P for every IK branch, and each branch has the working modes it was asked for', () => {
    let checked = 0;
    fc.assert(
      fc.property(geometryArb, angleArb, angleArb, fc.constantFrom(1, -1), (g, t1, t2, assemblyMode) => {
        // A reachable P: the forward solution of random joint angles.
        const p = fiveBarForwardBranch(g, t1, t2, assemblyMode);
        fc.pre(p !== null && labelMargins(g, [t1, t2], p) >= MIN_MARGIN);
        const tol = TOL * scaleOf(g);
        const solutions = fiveBarInverse(g, p);
        expect(solutions).toHaveLength(4);
        solutions.forEach((theta, i) => {
          const wanted = FIVE_BAR_WORKING_MODES[i] ?? [1, 1];
          expect(fiveBarInverseBranch(g, p, wanted)).toEqual(theta);
          if (labelMargins(g, theta, p) < MIN_MARGIN) return;
          checked++;
          const forward = fiveBarForward(g, theta[0], theta[1]);
          expect(forward.some((q) => samePoint(q, p, tol))).toBe(true);
          expect(fiveBarWorkingModes(g, theta[0], theta[1], p)).toEqual(wanted);
          const label = fiveBarAssemblyMode(g, theta[0], theta[1], p);
          expect(samePoint(fiveBarForwardBranch(g, theta[0], theta[1], label) ?? { x: NaN, y: NaN }, p, tol)).toBe(true);
        });
      }),
      { numRuns: RUNS },
    );
    expect(checked).toBeGreaterThan(RUNS);
  });
});
