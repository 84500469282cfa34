// 3RRR forward kinematics: reference roots, round trips with inverse kinematics, φ = π and φ = 0, near-singular pairs, degenerate inputs.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import {
  FORWARD_STRIDE,
  threeRRRForward,
  threeRRRForwardInto,
  threeRRRInverse,
  threeRRRJacobians,
  threeRRRLinesMeet,
  threeRRRLoopResidual,
  threeRRRSextic,
  polynomialRoots,
  wrapAngle,
  type ForwardRoot,
  type Pose,
  type ThreeRRRAngles,
  type ThreeRRRGeometry,
} from '../../../src/core';
import { angleDistance, anglesDistance, anglesOf, forwardCases, reachableGeometryAndPose, unmatched, type ForwardCase } from './threeRRRTestUtils';

const realRoots = (g: ThreeRRRGeometry, theta: ThreeRRRAngles): ForwardRoot[] => threeRRRForward(g, theta).filter((r) => r.real);
const poseDistance = (p: Pose, q: Pose): number => Math.max(Math.abs(p.x - q.x), Math.abs(p.y - q.y), angleDistance(p.phi, q.phi));
const containsPose = (roots: readonly ForwardRoot[], pose: Pose, tol: number): boolean => roots.some((r) => r.real && poseDistance(r.pose, pose) <= tol);
/** Well-conditioned posture: away from type-1 and type-2 singularities, where 1e-9 is attainable in double precision. */
const wellConditioned = (g: ThreeRRRGeometry, theta: ThreeRRRAngles, pose: Pose): boolean => {
  const { type1, type2 } = threeRRRJacobians(g, theta, pose);
  return Math.abs(type2) > 1e-6 && Math.min(...type1.map(Math.abs)) > 1e-6;
};

/**
 * How well double precision can place a real root: 1e-9 away from type-2 singularities, and ~1e-13/|det A| closer
 * in, where two real roots are near each other and a root's condition number grows like 1/|det A| (found by the
 * property test: det A = −4.5e-6, two roots 3e-6 apart in φ, pose error 1.0e-9); never above 1e-7 (wellConditioned
 * keeps |det A| > 1e-6).
 */
const poseTolerance = (g: ThreeRRRGeometry, theta: ThreeRRRAngles, pose: Pose): number =>
  Math.min(1e-7, Math.max(1e-9, 1e-13 / Math.abs(threeRRRJacobians(g, theta, pose).type2)));

type RefRoot = ForwardCase['roots'][number];
const refDistance = (ref: RefRoot, r: ForwardRoot): number =>
  r.real !== ref.real
    ? Infinity
    : ref.real
      ? Math.max(angleDistance(ref.phiRe, r.phi.re), Math.abs(r.phi.im), Math.abs((ref.x ?? NaN) - r.pose.x), Math.abs((ref.y ?? NaN) - r.pose.y)) * 1e3
      : Math.max(angleDistance(ref.phiRe, r.phi.re), Math.abs(ref.phiIm - r.phi.im));

describe('threeRRRForward: reference cases', () => {
  test.each(forwardCases.map((c, i) => [i, c.roots.filter((r) => r.real).length, c] as const))(
    'case %i (%i real): six roots as a set — real poses to 1e-9, complex roots to 1e-6',
    (_i, _k, c) => {
      const roots = threeRRRForward(c.geometry, anglesOf(c.theta));
      expect(roots).toHaveLength(6);
      // refDistance scales real mismatches by 1e3, so the 1e-6 tolerance is 1e-9 on real poses.
      expect(unmatched(c.roots, roots, refDistance, 1e-6)).toEqual([]);
      for (const r of roots) {
        expect(r.phi.re > -Math.PI && r.phi.re <= Math.PI).toBe(true);
        expect(r.pose.phi).toBe(r.phi.re);
        if (!r.real) expect(roots.some((s) => !s.real && Math.abs(s.phi.re - r.phi.re) < 1e-9 && Math.abs(s.phi.im + r.phi.im) < 1e-9)).toBe(true);
      }
      if (c.sourcePose) expect(containsPose(roots, { x: c.sourcePose[0] ?? NaN, y: c.sourcePose[1] ?? NaN, phi: c.sourcePose[2] ?? NaN }, 1e-9)).toBe(true);
    },
  );

  test.each(forwardCases.map((c, i) => [i, c] as const))('case %i: real roots close the loops, complex ones do not', (_i, c) => {
    const theta = anglesOf(c.theta);
    for (const r of threeRRRForward(c.geometry, theta)) {
      const residual = threeRRRLoopResidual(c.geometry, theta, r.pose);
      if (r.real) expect(residual).toBeLessThan(1e-12);
      else expect(residual).toBeGreaterThan(1e-6);
    }
  });

  test.each(forwardCases.map((c, i) => [i, c] as const))('case %i: the sextic divides exactly, and every offset φ0 gives the same roots', (_i, c) => {
    const theta = anglesOf(c.theta);
    const roots = threeRRRForward(c.geometry, theta);
    for (const phi0 of [0, 0.7, -2.5]) {
      const { coefficients, remainder } = threeRRRSextic(c.geometry, theta, phi0);
      expect(remainder).toBeLessThan(1e-13);
      // Map t-roots back to φ = φ0 + 2·atan(t); compare real parts only where t is not near infinity (φ ≈ φ0 + π).
      const phis = polynomialRoots(coefficients)
        .filter((t) => Math.abs(t.im) < 1e-8 && Math.abs(t.re) < 1e6)
        .map((t) => wrapAngle(phi0 + 2 * Math.atan(t.re)));
      const real = roots.filter((r) => r.real && angleDistance(r.phi.re, phi0 + Math.PI) > 1e-3).map((r) => r.phi.re);
      expect(unmatched(real, phis, angleDistance, 1e-9)).toEqual([]);
    }
  });

  test('threeRRRForwardInto writes the same roots into a Float64Array', () => {
    const out = new Float64Array(6 * FORWARD_STRIDE);
    for (const c of forwardCases) {
      const theta = anglesOf(c.theta);
      expect(threeRRRForwardInto(c.geometry, theta[0], theta[1], theta[2], out)).toBe(6);
      threeRRRForward(c.geometry, theta).forEach((r, k) => {
        expect(out[k * FORWARD_STRIDE]).toBe(r.phi.re);
        expect(out[k * FORWARD_STRIDE + 1]).toBe(r.phi.im);
        expect(out[k * FORWARD_STRIDE + 2]).toBe(r.real ? 1 : 0);
        expect(out[k * FORWARD_STRIDE + 3]).toBe(r.pose.x);
      });
    }
  });
});

describe('threeRRRForward: round trips with inverse kinematics (random geometries)', () => {
  test('FK(IK(pose)) contains the pose to 1e-9 for every IK branch (looser only within |det A| < 1e-4, see poseTolerance)', () => {
    let checked = 0;
    fc.assert(
      fc.property(reachableGeometryAndPose(), ({ g, pose }) => {
        for (const theta of threeRRRInverse(g, pose)) {
          if (!wellConditioned(g, theta, pose)) continue;
          checked++;
          const roots = threeRRRForward(g, theta);
          expect(roots).toHaveLength(6);
          expect(containsPose(roots, pose, poseTolerance(g, theta, pose))).toBe(true);
        }
      }),
      { numRuns: 1500 },
    );
    expect(checked).toBeGreaterThan(1500 * 8 * 0.9);
  });

  test('IK(FK root) contains θ to 1e-9 for every real root (every assembly mode)', () => {
    let checked = 0;
    fc.assert(
      fc.property(reachableGeometryAndPose(), fc.integer({ min: 0, max: 7 }), ({ g, pose }, k) => {
        const theta = threeRRRInverse(g, pose)[k];
        if (!theta) throw new Error('reachable by construction');
        for (const r of realRoots(g, theta)) {
          if (!wellConditioned(g, theta, r.pose)) continue;
          checked++;
          expect(threeRRRLoopResidual(g, theta, r.pose)).toBeLessThan(1e-9);
          expect(unmatched([theta], threeRRRInverse(g, r.pose), anglesDistance, 1e-9)).toEqual([]);
        }
      }),
      { numRuns: 1500 },
    );
    expect(checked).toBeGreaterThan(1500);
  });

  test.each([
    ['φ = π', Math.PI],
    ['φ = 0', 0],
    ['φ = −π/2', -Math.PI / 2],
    ['φ just below π', Math.PI - 1e-9],
    ['φ just above −π', -Math.PI + 1e-9],
  ])('%s: poses built by IK come back from FK', (_name, phi) => {
    fc.assert(
      fc.property(reachableGeometryAndPose(phi), ({ g, pose }) => {
        for (const theta of threeRRRInverse(g, pose)) {
          if (!wellConditioned(g, theta, pose)) continue;
          const roots = threeRRRForward(g, theta);
          expect(roots).toHaveLength(6);
          expect(containsPose(roots, pose, poseTolerance(g, theta, pose))).toBe(true);
          for (const r of roots) expect(r.phi.re > -Math.PI && r.phi.re <= Math.PI).toBe(true);
        }
      }),
      { numRuns: 150 },
    );
  });

  test('the reference φ = π case reports φ = π (not a root lost at t = ∞)', () => {
    const c = forwardCases.find((f) => f.sourcePose?.[2] === Math.PI);
    if (!c) throw new Error('the fixtures contain a φ = π case');
    const roots = threeRRRForward(c.geometry, anglesOf(c.theta));
    const atPi = roots.filter((r) => r.real && angleDistance(r.phi.re, Math.PI) < 1e-9);
    expect(atPi).toHaveLength(1);
  });
});

/** Smallest φ gap between two real roots, and the pair. */
function closestPair(roots: readonly ForwardRoot[]): { gap: number; pair: [ForwardRoot, ForwardRoot] | null } {
  let best: { gap: number; pair: [ForwardRoot, ForwardRoot] | null } = { gap: Infinity, pair: null };
  roots.forEach((p, i) => {
    for (const q of roots.slice(i + 1)) {
      const gap = angleDistance(p.phi.re, q.phi.re);
      if (gap < best.gap) best = { gap, pair: [p, q] };
    }
  });
  return best;
}

/**
 * Walks θ1 from a case with k real roots until k − 2 remain, then bisects θ1 until the two merging real roots are
 * `gap` apart: a posture a hair away from a type-2 singularity.
 */
function nearSingular(g: ThreeRRRGeometry, theta: ThreeRRRAngles, gap: number): { lo: ThreeRRRAngles; hi: ThreeRRRAngles; k: number } {
  const k = realRoots(g, theta).length;
  const at = (t1: number): ThreeRRRAngles => [t1, theta[1], theta[2]];
  for (const dir of [1, -1]) {
    let prev = theta[0];
    for (let step = 1; step <= 400; step++) {
      const next = theta[0] + dir * step * 0.005;
      if (realRoots(g, at(next)).length !== k - 2) {
        prev = next;
        continue;
      }
      let lo = prev;
      let hi = next;
      let past = next;
      // The gap shrinks like √(θ* − θ1): bisect for a θ1 on the k-real side whose gap is in [gap/2, gap];
      // `past` is the nearest θ1 seen beyond the merge (k − 2 real roots).
      for (let it = 0; it < 200 && closestPair(realRoots(g, at(lo))).gap > gap; it++) {
        const mid = (lo + hi) / 2;
        const roots = realRoots(g, at(mid));
        if (roots.length === k && closestPair(roots).gap >= gap / 2) lo = mid;
        else {
          hi = mid;
          if (roots.length === k - 2) past = mid;
        }
      }
      return { lo: at(lo), hi: at(past), k };
    }
  }
  throw new Error('no merging pair found');
}

describe('threeRRRForward near type-2 singularities (merging real roots)', () => {
  const cases = forwardCases.filter((c) => c.roots.filter((r) => r.real).length >= 4);
  test.each(cases.flatMap((c, i) => [1e-4, 1e-5].map((gap) => [i, gap, c] as const)))(
    'case %i: real roots %f apart stay two real roots with correct poses; det A ≈ 0 and the lines meet there',
    (_i, gap, c) => {
      const g = c.geometry;
      const { lo, hi, k } = nearSingular(g, anglesOf(c.theta), gap);
      const roots = realRoots(g, lo);
      expect(roots).toHaveLength(k);
      const { gap: found, pair } = closestPair(roots);
      if (!pair) throw new Error('a pair exists');
      expect(found).toBeLessThanOrEqual(gap);
      expect(found).toBeGreaterThanOrEqual(gap / 2);
      for (const r of pair) {
        expect(threeRRRLoopResidual(g, lo, r.pose)).toBeLessThan(1e-9);
        expect(unmatched([lo], threeRRRInverse(g, r.pose), anglesDistance, 1e-9)).toEqual([]);
        expect(Math.abs(threeRRRJacobians(g, lo, r.pose).type2)).toBeLessThan(50 * gap);
        expect(threeRRRLinesMeet(g, lo, r.pose).spread).toBeLessThan(50 * gap);
      }
      // The two assemblies lie on opposite sides of the singularity: det A changes sign between them.
      const [p, q] = pair;
      expect(Math.sign(threeRRRJacobians(g, lo, p.pose).detA)).toBe(-Math.sign(threeRRRJacobians(g, lo, q.pose).detA));
      // Past the merge the pair is a complex-conjugate pair with a small imaginary part.
      const after = threeRRRForward(g, hi);
      expect(after.filter((r) => r.real)).toHaveLength(k - 2);
      const mid = (p.phi.re + q.phi.re) / 2;
      const complexPair = after.filter((r) => !r.real && angleDistance(r.phi.re, mid) < 10 * gap && Math.abs(r.phi.im) < 10 * gap);
      expect(complexPair).toHaveLength(2);
    },
  );
});

describe('threeRRRForward where the Cramer determinant nearly vanishes at a real root (found by the φ = 0 property test)', () => {
  // Δ = −6.9e-5 at the pose (relative 2.4e-4) makes N′ tiny there: the sextic's rounding turned two real roots
  // 2e-6 apart into a complex pair with Im φ = 4e-7, and the pose built by IK was lost. Each member of such a pair is
  // now polished from Re ± |Im| on the real axis, and kept as real only if its pose closes all three loops.
  const g = { Qx: 0.7775709445926089, Rx: 0, Ry: 1.0770676163549848, h: 0.49820203175763644, a1: 0.24271914940691305, a2: 0.3712414471323951, a3: 0.2, b1: 0.12358905211775412, b2: 0.4950874589681619, b3: 0.5897827738468784 };
  const pose = { x: 0.4140272428977804, y: 0.2398524650246235, phi: 0 };
  test('the pose comes back, and both nearby roots are real assemblies that close every loop', () => {
    const theta = threeRRRInverse(g, pose)[7];
    if (!theta) throw new Error('reachable by construction');
    const roots = threeRRRForward(g, theta);
    expect(roots).toHaveLength(6);
    expect(containsPose(roots, pose, 1e-9)).toBe(true);
    const nearZero = roots.filter((r) => Math.abs(r.phi.re) < 1e-5);
    expect(nearZero.map((r) => r.real)).toEqual([true, true]);
    for (const r of nearZero) expect(threeRRRLoopResidual(g, theta, r.pose)).toBeLessThan(1e-9);
  });
});

describe('threeRRRForward: no assembly and degenerate problems', () => {
  const g: ThreeRRRGeometry = { Qx: 1, Rx: 0.5, Ry: 1, h: 0.2, a1: 0.4, b1: 0.4, a2: 0.4, b2: 0.4, a3: 0.4, b3: 0.4 };

  test('cranks pointing apart: six complex roots in conjugate pairs, all finite, none real', () => {
    const theta: ThreeRRRAngles = [-2.3, -0.8, 1.6];
    const roots = threeRRRForward(g, theta);
    expect(roots).toHaveLength(6);
    for (const r of roots) {
      expect(r.real).toBe(false);
      for (const v of [r.phi.re, r.phi.im, r.pose.x, r.pose.y, r.pose.phi]) expect(Number.isFinite(v)).toBe(true);
      expect(roots.some((s) => Math.abs(s.phi.re - r.phi.re) < 1e-9 && Math.abs(s.phi.im + r.phi.im) < 1e-9)).toBe(true);
    }
  });

  const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
  test('random inputs never give NaN, and every root flagged real closes the loops', () => {
    fc.assert(
      fc.property(
        fc.tuple(angle, angle, angle),
        fc.double({ min: 0.05, max: 1.5, noNaN: true }),
        ([t1, t2, t3], b) => {
          const geometry = { ...g, b1: b, b2: 1.6 - b, b3: 0.3 + b / 2 };
          const theta: ThreeRRRAngles = [t1, t2, t3];
          const roots = threeRRRForward(geometry, theta);
          expect(roots).toHaveLength(6);
          for (const r of roots) {
            for (const v of [r.phi.re, r.phi.im, r.pose.x, r.pose.y]) expect(Number.isFinite(v)).toBe(true);
            if (r.real) expect(threeRRRLoopResidual(geometry, theta, r.pose)).toBeLessThanOrEqual(1.6e-9);
          }
        },
      ),
      { numRuns: 1000 },
    );
  });

  test('D = E = F with every bi = h/√3: a continuum of assemblies (the sextic vanishes identically) gives []', () => {
    // Base triangle equilateral with side 2, elbows all at its centroid, bars from there to the platform's vertices.
    const r = 0.3 / Math.sqrt(3);
    const centroid = { x: 1, y: 1 / Math.sqrt(3) };
    const a = Math.hypot(centroid.x, centroid.y);
    const degenerate: ThreeRRRGeometry = { Qx: 2, Rx: 1, Ry: Math.sqrt(3), h: 0.3, a1: a, b1: r, a2: a, b2: r, a3: a, b3: r };
    const theta: ThreeRRRAngles = [
      Math.atan2(centroid.y, centroid.x),
      Math.atan2(centroid.y, centroid.x - 2),
      Math.atan2(centroid.y - Math.sqrt(3), centroid.x - 1),
    ];
    expect(threeRRRForward(degenerate, theta)).toEqual([]);
  });

  test('D = E = F with unequal bars is not degenerate: roots are finite', () => {
    const degenerate: ThreeRRRGeometry = { Qx: 2, Rx: 1, Ry: Math.sqrt(3), h: 0.3, a1: 1.1547005383792515, b1: 0.2, a2: 1.1547005383792515, b2: 0.17, a3: 1.1547005383792515, b3: 0.18 };
    const theta: ThreeRRRAngles = [Math.PI / 6, (5 * Math.PI) / 6, -Math.PI / 2];
    const roots = threeRRRForward(degenerate, theta);
    for (const r of roots) for (const v of [r.phi.re, r.phi.im, r.pose.x, r.pose.y]) expect(Number.isFinite(v)).toBe(true);
  });
});
