// Five-bar κ and ellipses: the reference file, an exact (BigInt) oracle on random and near-singular postures, κ = 1 / ≥ 1e8 / Infinity where they must be, and bad input.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import {
  FIVE_BAR_WORKING_MODES,
  fiveBarConditionNumber,
  fiveBarEllipses,
  fiveBarForward,
  fiveBarForwardBranch,
  fiveBarInverseBranch,
  fiveBarJointSingularCurves,
  fiveBarKappaOf,
  fiveBarTaskSingularCurves,
  fiveBarWorkspace,
  gainEllipses,
  type FiveBarGeometry,
  type Vec2,
} from '../../../src/core';
import { angleArb, geometryArb, namedGeometries } from './fiveBarArbitraries';
import {
  axisDistance,
  fiveBarCases,
  fiveBarElbows,
  fiveBarExactKappa,
  fiveBarJacobianDouble,
  relativeError,
  sampledGains,
} from '../conditionTestUtils';

// Property runs and reference grids take seconds, and more on a shared machine under load: well past the 5 s default.
const SLOW = { timeout: 60_000 };

const isotropic: FiveBarGeometry = { b: 4, L1: Math.SQRT2, L2: Math.SQRT2, L3: Math.SQRT2, L4: Math.SQRT2 };

describe('fiveBarConditionNumber', SLOW, () => {
  test.each(fiveBarCases.map((c, i) => [i, c] as const))('reference case %i (40-digit SVD) to 1e-9', (_i, c) => {
    const kappa = fiveBarConditionNumber(c.g, c.t1, c.t2, c.p);
    expect(relativeError(kappa, c.kappa)).toBeLessThan(1e-9);
    // The oracle agrees with the reference file too, so it can stand in for it below.
    expect(relativeError(fiveBarExactKappa(c.g, c.t1, c.t2, c.p), c.kappa)).toBeLessThan(1e-12);
  });

  test('matches the exact oracle on random assembled postures (κ ≤ 1e6) to 1e-9', () => {
    let compared = 0;
    fc.assert(
      fc.property(geometryArb, angleArb, angleArb, fc.constantFrom(1, -1), (g, t1, t2, mode) => {
        const p = fiveBarForwardBranch(g, t1, t2, mode);
        fc.pre(p !== null);
        const expected = fiveBarExactKappa(g, t1, t2, p);
        fc.pre(expected <= 1e6);
        compared++;
        expect(relativeError(fiveBarConditionNumber(g, t1, t2, p), expected)).toBeLessThan(1e-9);
      }),
      { numRuns: 600 },
    );
    expect(compared).toBeGreaterThan(200);
  });

  // Near each kind of singularity κ is large and ill-conditioned: the place where a naive formula loses digits.
  const nearSingular = namedGeometries.flatMap(([name, g]) =>
    FIVE_BAR_WORKING_MODES.flatMap((modes) =>
      fiveBarTaskSingularCurves(g, modes).flatMap((curve) => {
        const k = Math.floor(curve.points.length / 3);
        const a = curve.points[k], b = curve.points[k + 1];
        if (!a || !b) return [];
        const len = Math.hypot(b.x - a.x, b.y - a.y);
        if (len === 0) return [];
        // Step off the curve along its normal by δ: κ ~ 1/δ.
        return [1e-3, 1e-5, 1e-6].map((delta) => ({
          name,
          g,
          modes,
          delta,
          p: { x: a.x - (delta * (b.y - a.y)) / len, y: a.y + (delta * (b.x - a.x)) / len },
        }));
      }),
    ),
  );

  test.each(nearSingular.map((c) => [c.name, c.modes.join(''), c.delta, c] as const))(
    '%s, modes %s: δ = %d off a type-2 curve, matches the oracle (κ ≤ 1e6)',
    (_n, _m, _d, c) => {
      const theta = fiveBarInverseBranch(c.g, c.p, c.modes);
      if (!theta) return; // stepped out of the workspace at a curve's end
      const expected = fiveBarExactKappa(c.g, theta[0], theta[1], c.p);
      const kappa = fiveBarConditionNumber(c.g, theta[0], theta[1], c.p);
      if (expected > 1e6) expect(kappa).toBeGreaterThan(1e5);
      else expect(relativeError(kappa, expected)).toBeLessThan(1e-9);
    },
  );

  test('near the workspace boundary (a chain almost stretched) it matches the oracle', () => {
    const g = namedGeometries[1]?.[1] as FiveBarGeometry;
    for (const delta of [1e-2, 1e-4, 1e-6, 1e-8]) {
      // P on the ray at θ = 0.9 from A1, δ inside the outer circle of chain 1.
      const radius = g.L1 + g.L2 - delta;
      const p = { x: radius * Math.cos(0.9), y: radius * Math.sin(0.9) };
      for (const modes of FIVE_BAR_WORKING_MODES) {
        const theta = fiveBarInverseBranch(g, p, modes);
        if (!theta) continue;
        const expected = fiveBarExactKappa(g, theta[0], theta[1], p);
        const kappa = fiveBarConditionNumber(g, theta[0], theta[1], p);
        if (expected <= 1e6) expect(relativeError(kappa, expected)).toBeLessThan(1e-9);
        else expect(kappa).toBeGreaterThan(1e5);
      }
    }
  });

  test('κ = 1 at the isotropic posture of the symmetric five-bar (b = 4, bars √2, P = (2, 0))', () => {
    const t1 = -Math.PI / 4, t2 = (-3 * Math.PI) / 4;
    const [b1, b2] = fiveBarElbows(isotropic, t1, t2);
    expect(b1.x).toBeCloseTo(1, 14);
    expect(b1.y).toBeCloseTo(-1, 14);
    expect(b2.x).toBeCloseTo(3, 14);
    expect(b2.y).toBeCloseTo(-1, 14);
    expect(Math.abs(fiveBarConditionNumber(isotropic, t1, t2, { x: 2, y: 0 }) - 1)).toBeLessThan(1e-12);
  });

  /**
   * Points of the workspace boundary arcs with the chain whose circle it is stretched or folded exactly (its crank
   * along the line from its base to P) and the other chain by inverse kinematics in both of its modes.
   */
  const boundaryPostures = (g: FiveBarGeometry): { p: Vec2; theta: [number, number] }[] =>
    fiveBarWorkspace(g).flatMap((arc) =>
      [1, 2, 3, 4, 5, 6, 7].flatMap((k) => {
        const angle = arc.start + ((arc.end - arc.start) * k) / 8;
        const p = { x: arc.center.x + arc.radius * Math.cos(angle), y: arc.center.y + arc.radius * Math.sin(angle) };
        const [crank, distal] = arc.annulus === 0 ? [g.L1, g.L2] : [g.L4, g.L3];
        // Stretched: the crank points at P; folded: at P when the crank is the longer bar, away from it otherwise.
        const crankAngle = arc.kind === 'outer' || crank > distal ? angle : angle + Math.PI;
        return FIVE_BAR_WORKING_MODES.flatMap((modes) => {
          const theta = fiveBarInverseBranch(g, p, modes);
          if (!theta) return [];
          const posture: [number, number] = arc.annulus === 0 ? [crankAngle, theta[1]] : [theta[0], crankAngle];
          return [{ p, theta: posture }];
        });
      }),
    );

  test('κ ≥ 1e8 on the workspace boundary arcs (a chain exactly stretched or folded)', () => {
    let checked = 0;
    for (const [, g] of namedGeometries) {
      for (const { p, theta } of boundaryPostures(g)) {
        checked++;
        expect(fiveBarConditionNumber(g, theta[0], theta[1], p)).toBeGreaterThanOrEqual(1e8);
      }
    }
    expect(checked).toBeGreaterThan(500);
  });

  test('κ ≥ 1e7 at boundary points solved by inverse kinematics alone (its elbow is only √ε-accurate there)', () => {
    // A point of the arc is on the circle only to rounding, and the elbow moves like the square root of that
    // distance (|L1 + L2 − |P|| ~ ε gives a crank-to-bar angle of ~√ε ≈ 1.5e-8): κ ~ 1/√ε ≈ 7e7, not 1e15. This is the
    // inverse kinematics' conditioning, not κ's; the stretched posture itself is checked above.
    let checked = 0;
    for (const [, g] of namedGeometries) {
      for (const { p } of boundaryPostures(g)) {
        for (const modes of FIVE_BAR_WORKING_MODES) {
          const theta = fiveBarInverseBranch(g, p, modes);
          if (!theta) continue;
          checked++;
          expect(fiveBarConditionNumber(g, theta[0], theta[1], p)).toBeGreaterThanOrEqual(1e7);
        }
      }
    }
    expect(checked).toBeGreaterThan(500);
  });

  test('κ ≥ 1e8 at the vertices of the task-space type-2 curves (B1, P, B2 in line)', () => {
    let checked = 0;
    for (const [, g] of namedGeometries) {
      for (const modes of FIVE_BAR_WORKING_MODES) {
        for (const curve of fiveBarTaskSingularCurves(g, modes)) {
          for (const p of curve.points) {
            const theta = fiveBarInverseBranch(g, p, modes);
            if (!theta) continue;
            checked++;
            expect(fiveBarConditionNumber(g, theta[0], theta[1], p)).toBeGreaterThanOrEqual(1e8);
          }
        }
      }
    }
    expect(checked).toBeGreaterThan(2000);
  });

  test('κ ≥ 1e7 at the vertices of the joint-space type-2 curves, P by forward kinematics (its double root is √ε-accurate)', () => {
    // On |B1B2| = L2 ± L3 the two assembly modes merge: a vertex within rounding of the curve puts P ~√ε off the line
    // B1B2, so κ ~ 1/√ε there (median 4e16 over these vertices, smallest ~2.5e7), as at the boundary points above.
    let checked = 0;
    for (const [, g] of namedGeometries) {
      for (const curve of fiveBarJointSingularCurves(g)) {
        for (const { x: t1, y: t2 } of curve.points) {
          for (const p of fiveBarForward(g, t1, t2)) {
            checked++;
            expect(fiveBarConditionNumber(g, t1, t2, p)).toBeGreaterThanOrEqual(1e7);
          }
        }
      }
    }
    expect(checked).toBeGreaterThan(5000);
  });

  test.each([0.3, 1.7, -2.4, Math.PI])('exactly Infinity at P = 2·B1 with L1 = L2 (chain 1 stretched), θ1 = %d', (t1) => {
    const g = { b: 1, L1: 1, L2: 1, L3: 1.6, L4: 1.2 };
    const [b1] = fiveBarElbows(g, t1, 0);
    const p = { x: 2 * b1.x, y: 2 * b1.y };
    for (const modes of FIVE_BAR_WORKING_MODES) {
      const theta = fiveBarInverseBranch(g, p, modes);
      // Chain 2 reaches P for these angles; chain 1 is given its exact stretched angle.
      if (!theta) continue;
      expect(fiveBarConditionNumber(g, t1, theta[1], p)).toBe(Infinity);
    }
    // Folded: L1 = L2 and P = A1, so P − B1 = −B1.
    const theta2 = fiveBarInverseBranch(g, { x: 0, y: 0 }, [1, 1]);
    if (theta2) expect(fiveBarConditionNumber(g, t1, theta2[1], { x: 0, y: 0 })).toBe(Infinity);
  });

  test('the kernel is Infinity exactly when B1P ∥ B2P (type 2) or a crank is in line with its bar (type 1)', () => {
    // The kernel from bars ri and cranks ci, with qi = P − Ai = ci + ri.
    const kernel = (r1x: number, r1y: number, r2x: number, r2y: number, c1x: number, c1y: number, c2x: number, c2y: number): number =>
      fiveBarKappaOf(r1x, r1y, r2x, r2y, c1x, c1y, c2x, c2y, c1x + r1x, c1y + r1y, c2x + r2x, c2y + r2y);
    // r1 = (1, 2), r2 = (−2, −4): det A = 0 exactly; cranks not in line with the bars.
    expect(kernel(1, 2, -2, -4, 1, 0, 0, 1)).toBe(Infinity);
    expect(kernel(1, 2, 2, -1, 0.5, 1, 0, 1)).toBe(Infinity); // crank 1 ∥ r1
    expect(kernel(1, 2, 2, -1, 1, 0, 4, -2)).toBe(Infinity); // crank 2 ∥ r2
    expect(Number.isFinite(kernel(1, 2, 2, -1, 1, 0, 0, 1))).toBe(true);
  });

  test('a chain folded almost onto its base pivot keeps κ to 1e-9 (its cross product taken from P − A, not P − B)', () => {
    // Found by the random test above: bars of 3 and 0.05, b = 0, P 2e-4 from the pivots; from P − B1 κ was off by 1.75e-9.
    const g: FiveBarGeometry = { b: 0, L1: 2.99909061556682, L2: 2.999285241495818, L3: 0.05, L4: 0.05 };
    const t1 = 0.41358608182897516;
    const t2 = -1.159692840353127;
    const p = fiveBarForwardBranch(g, t1, t2, -1);
    if (!p) throw new Error('the posture assembles');
    expect(Math.hypot(p.x, p.y)).toBeLessThan(1e-3);
    expect(relativeError(fiveBarConditionNumber(g, t1, t2, p), fiveBarExactKappa(g, t1, t2, p))).toBeLessThan(1e-10);
  });

  const bad: [string, FiveBarGeometry, number, number, Vec2][] = [
    ['theta1', isotropic, Number.NaN, 0, { x: 2, y: 0 }],
    ['theta2', isotropic, 0, Infinity, { x: 2, y: 0 }],
    ['x', isotropic, 0, 0, { x: Number.NaN, y: 0 }],
    ['y', isotropic, 0, 0, { x: 2, y: -Infinity }],
    ['b', { ...isotropic, b: Number.NaN }, 0, 0, { x: 2, y: 0 }],
    ['L1', { ...isotropic, L1: 0 }, 0, 0, { x: 2, y: 0 }],
    ['L3', { ...isotropic, L3: -1 }, 0, 0, { x: 2, y: 0 }],
  ];
  test.each(bad)('bad %s → RangeError naming it (κ and ellipses)', (field, g, t1, t2, p) => {
    expect(() => fiveBarConditionNumber(g, t1, t2, p)).toThrow(RangeError);
    expect(() => fiveBarConditionNumber(g, t1, t2, p)).toThrow(field);
    expect(() => fiveBarEllipses(g, t1, t2, p)).toThrow(field);
  });
});

describe('fiveBarEllipses', SLOW, () => {
  test('semi-axes and direction are those of the image of the unit circle under J (brute force) on random postures', () => {
    let compared = 0;
    fc.assert(
      fc.property(geometryArb, angleArb, angleArb, fc.constantFrom(1, -1), (g, t1, t2, mode) => {
        const p = fiveBarForwardBranch(g, t1, t2, mode);
        fc.pre(p !== null);
        const kappa = fiveBarConditionNumber(g, t1, t2, p);
        fc.pre(kappa < 1e3);
        compared++;
        const J = fiveBarJacobianDouble(g, t1, t2, p);
        const sampled = sampledGains(J);
        const { velocity, force } = fiveBarEllipses(g, t1, t2, p);
        expect(relativeError(velocity.major, sampled.max)).toBeLessThan(1e-9);
        expect(relativeError(velocity.minor, sampled.min)).toBeLessThan(1e-9);
        if (kappa > 1.01) expect(axisDistance(velocity.angle, sampled.angleOfMax)).toBeLessThan(1e-6);
        expect(velocity.major / velocity.minor).toBeCloseTo(kappa, 6);
        // The force ellipse's boundary: |Jᵀ·F| = 1 at F = major·e(angle) and minor·e(angle + π/2).
        const jtNorm = (a: number, r: number): number => {
          const fx = r * Math.cos(a), fy = r * Math.sin(a);
          return Math.hypot(J[0][0] * fx + J[1][0] * fy, J[0][1] * fx + J[1][1] * fy);
        };
        expect(jtNorm(force.angle, force.major)).toBeCloseTo(1, 9);
        expect(jtNorm(force.angle + Math.PI / 2, force.minor)).toBeCloseTo(1, 9);
        expect(velocity.unbounded || force.unbounded).toBe(false);
        expect(velocity.angle).toBeGreaterThan(-Math.PI / 2);
        expect(velocity.angle).toBeLessThanOrEqual(Math.PI / 2);
        expect(force.angle).toBeGreaterThan(-Math.PI / 2);
        expect(force.angle).toBeLessThanOrEqual(Math.PI / 2);
      }),
      { numRuns: 300 },
    );
    expect(compared).toBeGreaterThan(100);
  });

  test('at a type-1 posture (P = 2·B1, L1 = L2) the force ellipse is unbounded and the velocity ellipse flat, never NaN', () => {
    const g = { b: 1, L1: 1, L2: 1, L3: 1.6, L4: 1.2 };
    const [b1] = fiveBarElbows(g, 0.3, 0);
    const p = { x: 2 * b1.x, y: 2 * b1.y };
    const theta = fiveBarInverseBranch(g, p, [1, 1]);
    expect(theta).not.toBeNull();
    const { velocity, force } = fiveBarEllipses(g, 0.3, theta?.[1] ?? 0, p);
    expect(velocity).toMatchObject({ minor: 0, unbounded: false });
    expect(Number.isFinite(velocity.major)).toBe(true);
    expect(force).toMatchObject({ major: Infinity, unbounded: true });
    expect(Number.isFinite(force.minor)).toBe(true);
    // The stretched chain's line is the direction the gripper cannot move: velocity major axis ⊥ chain 1.
    expect(axisDistance(velocity.angle, 0.3 + Math.PI / 2)).toBeLessThan(1e-9);
  });

  test('approaching a type-2 curve the velocity ellipse grows like 1/δ while its minor axis and the force ellipse stay finite', () => {
    const g = namedGeometries[1]?.[1] as FiveBarGeometry;
    const curve = fiveBarTaskSingularCurves(g, [1, 1])[0];
    const a = curve?.points[10], b = curve?.points[11];
    if (!a || !b) throw new Error('the generic design has a ++ curve');
    const len = Math.hypot(b.x - a.x, b.y - a.y);
    const majors: number[] = [];
    for (const delta of [1e-3, 1e-4, 1e-5]) {
      const p = { x: a.x - (delta * (b.y - a.y)) / len, y: a.y + (delta * (b.x - a.x)) / len };
      const theta = fiveBarInverseBranch(g, p, [1, 1]);
      if (!theta) throw new Error('inside the workspace');
      const { velocity, force } = fiveBarEllipses(g, theta[0], theta[1], p);
      majors.push(velocity.major);
      expect(velocity.minor).toBeGreaterThan(1e-3);
      expect(velocity.minor).toBeLessThan(1e3);
      expect(force.minor).toBeGreaterThan(0);
      expect(Number.isFinite(force.major)).toBe(true);
    }
    expect((majors[1] as number) / (majors[0] as number)).toBeCloseTo(10, 0);
    expect((majors[2] as number) / (majors[1] as number)).toBeCloseTo(10, 0);
  });

  test('at det A = 0 exactly: velocity unbounded (finite minor), force minor 0; with N = 0 the force ellipse is the plane', () => {
    const singular = gainEllipses(4, 2, 1, 0.5, 0);
    expect(singular.velocity).toMatchObject({ major: Infinity, unbounded: true });
    expect(singular.velocity.minor).toBeCloseTo(0.5 / Math.sqrt(5), 14);
    expect(singular.force.minor).toBe(0);
    expect(singular.force.major).toBeCloseTo(Math.sqrt(5) / 0.5, 12);
    const still = gainEllipses(0, 0, 0, 0, 2);
    expect(still.velocity).toMatchObject({ major: 0, minor: 0, unbounded: false });
    expect(still.force).toMatchObject({ major: Infinity, minor: Infinity, unbounded: true });
  });
});
