// 3RRR κ, ellipses and rotation gain: the reference file, an exact (BigInt) oracle, scale invariance, κ ≥ 1e8 / Infinity where it must be, and bad input.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import {
  ADJUGATE_LENGTH,
  THREE_RRR_WORKING_MODES,
  threeRRRAdjugateColumns,
  threeRRRConditionNumber,
  threeRRREllipses,
  threeRRRInverseBranch,
  threeRRRKappaOf,
  threeRRRPlatform,
  threeRRRWorkingModes,
  threeRRRWorkspace,
  type Pose,
  type ThreeRRRAngles,
  type ThreeRRRGeometry,
  type Vec2,
} from '../../../src/core';
import {
  axisDistance,
  relativeError,
  sampledGains,
  stretchedPosture,
  threeRRRBases,
  threeRRRCases,
  threeRRRExactKappa,
  threeRRRJacobianDouble,
  typeTwoPoints,
} from '../conditionTestUtils';
import { reachableGeometryAndPose } from './threeRRRTestUtils';

// Property runs and reference grids take seconds, and more on a shared machine under load: well past the 5 s default.
const SLOW = { timeout: 60_000 };

const scaleGeometry = (g: ThreeRRRGeometry, s: number): ThreeRRRGeometry =>
  Object.fromEntries(Object.entries(g).map(([k, v]) => [k, v * s])) as ThreeRRRGeometry;

describe('threeRRRConditionNumber', SLOW, () => {
  test.each(threeRRRCases.map((c, i) => [i, c] as const))('reference case %i (40-digit SVD) to 1e-9', (_i, c) => {
    expect(relativeError(threeRRRConditionNumber(c.g, c.theta, c.pose, c.length), c.kappa)).toBeLessThan(1e-9);
    // The default length is h/√3, the one the reference used.
    expect(relativeError(threeRRRConditionNumber(c.g, c.theta, c.pose), c.kappa)).toBeLessThan(1e-9);
    expect(relativeError(threeRRRExactKappa(c.g, c.theta, c.pose, c.length) ?? NaN, c.kappa)).toBeLessThan(1e-12);
  });

  test('matches the exact oracle on random postures, every working mode and random L (κ ≤ 1e6) to 1e-9', () => {
    let compared = 0;
    fc.assert(
      fc.property(
        reachableGeometryAndPose(),
        fc.integer({ min: 0, max: 7 }),
        fc.double({ min: 0.05, max: 5, noNaN: true }),
        ({ g, pose }, k, lengthFactor) => {
          const theta = threeRRRInverseBranch(g, pose, THREE_RRR_WORKING_MODES[k] ?? [1, 1, 1]);
          if (!theta) throw new Error('reachable by construction');
          const length = (lengthFactor * g.h) / Math.sqrt(3);
          const expected = threeRRRExactKappa(g, theta, pose, length);
          if (expected === null || expected > 1e6) return;
          compared++;
          expect(relativeError(threeRRRConditionNumber(g, theta, pose, length), expected)).toBeLessThan(1e-9);
        },
      ),
      { numRuns: 400 },
    );
    expect(compared).toBeGreaterThan(300);
  });

  const singularDesigns = threeRRRCases.map((c, i) => {
    const modes = threeRRRWorkingModes(c.g, c.theta, c.pose);
    return { name: `case ${i}`, g: c.g, modes, points: typeTwoPoints(c.g, c.pose.phi, modes) };
  });

  test('the grid search finds type-2 points in most reference designs', () => {
    expect(singularDesigns.filter((d) => d.points.length > 0).length).toBeGreaterThanOrEqual(6);
  });

  test.each(singularDesigns.map((d) => [d.name, d.points.length, d] as const))(
    'κ ≥ 1e8 on the type-2 locus at the φ and working modes of %s (%i points)',
    (_n, _count, d) => {
      for (const point of d.points) expect(threeRRRConditionNumber(d.g, point.theta, point.pose)).toBeGreaterThanOrEqual(1e8);
    },
  );

  test.each(singularDesigns.map((d) => [d.name, d] as const))(
    'near the type-2 locus of %s (G moved by 1e-3 … 1e-6) κ matches the oracle',
    (_n, d) => {
      let compared = 0;
      for (const point of d.points.filter((_p, k) => k % 4 === 0)) {
        for (const delta of [1e-3, 1e-5, 1e-6]) {
          const pose = { ...point.pose, y: point.pose.y + delta };
          const theta = threeRRRInverseBranch(d.g, pose, d.modes);
          if (!theta) continue;
          const expected = threeRRRExactKappa(d.g, theta, pose);
          if (expected === null || expected > 1e6) continue;
          compared++;
          expect(relativeError(threeRRRConditionNumber(d.g, theta, pose), expected)).toBeLessThan(1e-9);
        }
      }
      expect(compared > 0 || d.points.length === 0).toBe(true);
    },
  );

  test('κ ≥ 1e8 on the constant-orientation workspace boundary (a chain exactly stretched or folded)', () => {
    let checked = 0;
    for (const c of threeRRRCases) {
      const phi = c.pose.phi;
      const { A, B, C } = threeRRRPlatform(c.g, { x: 0, y: 0, phi });
      const arms = [A, B, C];
      const bases = threeRRRBases(c.g);
      const bars = [
        [c.g.a1, c.g.b1],
        [c.g.a2, c.g.b2],
        [c.g.a3, c.g.b3],
      ] as const;
      for (const arc of threeRRRWorkspace(c.g, phi)) {
        for (let k = 1; k < 8; k++) {
          const angle = arc.start + ((arc.end - arc.start) * k) / 8;
          const pose = { x: arc.center.x + arc.radius * Math.cos(angle), y: arc.center.y + arc.radius * Math.sin(angle), phi };
          const i = arc.annulus;
          const arm = arms[i] as Vec2, o = bases[i] as Vec2;
          const [crank, distal] = bars[i] as readonly [number, number];
          // The vertex is at the circle's radius from the base: the crank points at it (stretched, or folded with the
          // longer crank) or away from it (folded with the longer distal bar).
          const toVertex = Math.atan2(pose.y + arm.y - o.y, pose.x + arm.x - o.x);
          const crankAngle = arc.kind === 'outer' || crank > distal ? toVertex : toVertex + Math.PI;
          for (const modes of THREE_RRR_WORKING_MODES) {
            const theta = threeRRRInverseBranch(c.g, pose, modes);
            if (!theta) continue;
            theta[i] = crankAngle;
            checked++;
            expect(threeRRRConditionNumber(c.g, theta, pose)).toBeGreaterThanOrEqual(1e8);
          }
        }
      }
    }
    expect(checked).toBeGreaterThan(1000);
  });

  test.each([false, true])('exactly Infinity with chain 1 stretched (and chain 2 too: %s)', (two) => {
    const { g, theta, pose } = stretchedPosture(two);
    expect(threeRRRConditionNumber(g, theta, pose)).toBe(Infinity);
  });

  test('the kernel is Infinity exactly when det A = 0 with no chain stretched (all distal bars parallel)', () => {
    // Chain vectors: cranks (0, 1), distal bars horizontal, platform arms anywhere: A's second column is 0.
    const v = new Float64Array([0, 1, 2, 0, -0.1, -0.05, 0, 1, 1.5, 0, 0.1, -0.05, 0, 1, 3, 0, 0, 0.11]);
    const adj = new Float64Array(ADJUGATE_LENGTH);
    threeRRRAdjugateColumns(v, adj);
    expect(adj[9]).toBe(0);
    expect([adj[10], adj[11], adj[12]].every((b) => b !== 0)).toBe(true);
    expect(threeRRRKappaOf(adj, 0.2)).toBe(Infinity);
    // Tilting one bar makes it finite.
    v[3] = 1e-3;
    threeRRRAdjugateColumns(v, adj);
    expect(Number.isFinite(threeRRRKappaOf(adj, 0.2))).toBe(true);
  });

  test('scale invariance: every length and G scaled by s leaves κ unchanged (random postures)', () => {
    fc.assert(
      fc.property(
        reachableGeometryAndPose(),
        fc.integer({ min: 0, max: 7 }),
        fc.constantFrom(1e-3, 0.37, 2, 25, 1e3),
        ({ g, pose }, k, s) => {
          const theta = threeRRRInverseBranch(g, pose, THREE_RRR_WORKING_MODES[k] ?? [1, 1, 1]);
          if (!theta) throw new Error('reachable by construction');
          const kappa = threeRRRConditionNumber(g, theta, pose);
          if (kappa > 1e6) return;
          const scaled = threeRRRConditionNumber(scaleGeometry(g, s), theta, { x: pose.x * s, y: pose.y * s, phi: pose.phi });
          // Rounding of the scaled inputs moves κ by ~ε·κ.
          expect(relativeError(scaled, kappa)).toBeLessThan(1e-13 * Math.max(10, kappa));
        },
      ),
      { numRuns: 400 },
    );
  });

  const c0 = threeRRRCases[0];
  if (!c0) throw new Error('fixtures');
  const badCases: [string, ThreeRRRGeometry, ThreeRRRAngles, Pose, number | undefined][] = [
    ['theta1', c0.g, [Number.NaN, 0, 0], c0.pose, undefined],
    ['theta3', c0.g, [0, 0, Infinity], c0.pose, undefined],
    ['phi', c0.g, c0.theta, { ...c0.pose, phi: Number.NaN }, undefined],
    ['x', c0.g, c0.theta, { ...c0.pose, x: -Infinity }, undefined],
    ['Ry', { ...c0.g, Ry: Number.NaN }, c0.theta, c0.pose, undefined],
    ['h', { ...c0.g, h: 0 }, c0.theta, c0.pose, undefined],
    ['b2', { ...c0.g, b2: -0.5 }, c0.theta, c0.pose, undefined],
    ['length', c0.g, c0.theta, c0.pose, 0],
    ['length', c0.g, c0.theta, c0.pose, Number.NaN],
  ];
  test.each(badCases)('bad %s → RangeError naming it', (field, g, theta, pose, length) => {
    expect(() => threeRRRConditionNumber(g, theta, pose, length)).toThrow(RangeError);
    expect(() => threeRRRConditionNumber(g, theta, pose, length)).toThrow(field);
    if (field !== 'length') expect(() => threeRRREllipses(g, theta, pose)).toThrow(field);
  });
});

describe('threeRRREllipses', SLOW, () => {
  test('semi-axes, direction and rotation gain are those of the unscaled J = A⁻¹B (explicit inverse, brute force), random postures', () => {
    let compared = 0;
    fc.assert(
      fc.property(reachableGeometryAndPose(), fc.integer({ min: 0, max: 7 }), ({ g, pose }, k) => {
        const theta = threeRRRInverseBranch(g, pose, THREE_RRR_WORKING_MODES[k] ?? [1, 1, 1]);
        if (!theta) throw new Error('reachable by construction');
        if (threeRRRConditionNumber(g, theta, pose) > 1e3) return;
        compared++;
        const J = threeRRRJacobianDouble(g, theta, pose);
        const rows = [J[0] as number[], J[1] as number[]];
        const sampled = sampledGains(rows);
        const { velocity, force, rotationGain } = threeRRREllipses(g, theta, pose);
        expect(relativeError(velocity.major, sampled.max)).toBeLessThan(1e-8);
        expect(relativeError(velocity.minor, sampled.min)).toBeLessThan(1e-8);
        if (velocity.major > 1.01 * velocity.minor) expect(axisDistance(velocity.angle, sampled.angleOfMax)).toBeLessThan(1e-5);
        expect(relativeError(rotationGain, Math.hypot(...(J[2] as number[])))).toBeLessThan(1e-9);
        const jtNorm = (a: number, r: number): number =>
          Math.hypot(...[0, 1, 2].map((j) => (rows[0]?.[j] ?? 0) * r * Math.cos(a) + (rows[1]?.[j] ?? 0) * r * Math.sin(a)));
        expect(jtNorm(force.angle, force.major)).toBeCloseTo(1, 8);
        expect(jtNorm(force.angle + Math.PI / 2, force.minor)).toBeCloseTo(1, 8);
        expect(velocity.unbounded || force.unbounded).toBe(false);
      }),
      { numRuns: 300 },
    );
    expect(compared).toBeGreaterThan(100);
  });

  test('one chain stretched: J loses a column but J_t keeps rank 2, so both ellipses stay bounded (brute force agrees)', () => {
    const { g, theta, pose } = stretchedPosture(false);
    const { velocity, force, rotationGain } = threeRRREllipses(g, theta, pose);
    const J = threeRRRJacobianDouble(g, theta, pose);
    const sampled = sampledGains([J[0] as number[], J[1] as number[]]);
    expect(relativeError(velocity.major, sampled.max)).toBeLessThan(1e-8);
    expect(relativeError(velocity.minor, sampled.min)).toBeLessThan(1e-8);
    expect(velocity.unbounded || force.unbounded).toBe(false);
    expect(Number.isFinite(rotationGain)).toBe(true);
  });

  test('two chains stretched: the force ellipse is unbounded (a force can be held with no torque), the velocity ellipse flat', () => {
    const { g, theta, pose } = stretchedPosture(true);
    const { velocity, force } = threeRRREllipses(g, theta, pose);
    expect(velocity.minor).toBe(0);
    expect(Number.isFinite(velocity.major)).toBe(true);
    expect(force).toMatchObject({ major: Infinity, unbounded: true });
    expect(Number.isFinite(force.minor)).toBe(true);
  });

  test('toward the type-2 locus: the velocity ellipse and rotation gain grow like 1/δ, the minor axis and force ellipse stay finite', () => {
    const c = threeRRRCases[0];
    if (!c) throw new Error('fixtures');
    const modes = threeRRRWorkingModes(c.g, c.theta, c.pose);
    const point = typeTwoPoints(c.g, c.pose.phi, modes)[0];
    if (!point) throw new Error('case 0 has a type-2 curve');
    const majors: number[] = [];
    for (const delta of [1e-3, 1e-4, 1e-5]) {
      const pose = { ...point.pose, x: point.pose.x + delta };
      const theta = threeRRRInverseBranch(c.g, pose, modes);
      if (!theta) throw new Error('inside the workspace');
      const { velocity, force, rotationGain } = threeRRREllipses(c.g, theta, pose);
      majors.push(velocity.major);
      expect(Number.isFinite(velocity.minor) && velocity.minor > 0).toBe(true);
      expect(Number.isFinite(force.major)).toBe(true);
      expect(rotationGain).toBeGreaterThan(1 / (1e3 * delta));
    }
    expect((majors[1] as number) / (majors[0] as number)).toBeCloseTo(10, 0);
    expect((majors[2] as number) / (majors[1] as number)).toBeCloseTo(10, 0);
  });
});
