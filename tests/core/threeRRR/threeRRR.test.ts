// 3RRR conventions, inverse kinematics against the reference cases, working-mode order, loop closure and the error rules.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import {
  THREE_RRR_WORKING_MODES,
  distance,
  threeRRRBase,
  threeRRRElbows,
  threeRRRForward,
  threeRRRInverse,
  threeRRRInverseBranch,
  threeRRRJacobians,
  threeRRRLinesMeet,
  threeRRRLoopResidual,
  threeRRRPlatform,
  threeRRRWorkingModes,
  threeRRRWorkspace,
  type Pose,
  type ThreeRRRGeometry,
} from '../../../src/core';
import { anglesDistance, anglesOf, inverseCases, poseOf, reachableGeometryAndPose, unmatched } from './threeRRRTestUtils';

const g0 = inverseCases[0]?.geometry as ThreeRRRGeometry;
const pose0 = poseOf(inverseCases[0]?.pose ?? []);

describe('3RRR conventions (DESIGN.md §1)', () => {
  test('base joints, and the platform is equilateral with side h, centred on G, AB along φ', () => {
    expect(threeRRRBase(g0)).toEqual({ P: { x: 0, y: 0 }, Q: { x: g0.Qx, y: 0 }, R: { x: g0.Rx, y: g0.Ry } });
    const pose = { x: 0.3, y: -0.2, phi: 0.7 };
    const { A, B, C } = threeRRRPlatform(g0, pose);
    for (const [p, q] of [[A, B], [B, C], [C, A]] as const) expect(distance(p, q)).toBeCloseTo(g0.h, 14);
    expect((A.x + B.x + C.x) / 3).toBeCloseTo(pose.x, 14);
    expect((A.y + B.y + C.y) / 3).toBeCloseTo(pose.y, 14);
    expect(Math.atan2(B.y - A.y, B.x - A.x)).toBeCloseTo(pose.phi, 14);
    // C = G + r·e(φ + π/2)
    expect(C.x).toBeCloseTo(pose.x - (g0.h / Math.sqrt(3)) * Math.sin(pose.phi), 14);
  });

  test('elbows are at the crank tips', () => {
    const { D, E, F } = threeRRRElbows(g0, [0.1, 2, -1]);
    expect(D.x).toBeCloseTo(g0.a1 * Math.cos(0.1), 15);
    expect(E.y).toBeCloseTo(g0.a2 * Math.sin(2), 15);
    expect(F.x).toBeCloseTo(g0.Rx + g0.a3 * Math.cos(-1), 15);
    expect(distance(F, { x: g0.Rx, y: g0.Ry })).toBeCloseTo(g0.a3, 15);
  });
});

describe('threeRRRInverse', () => {
  test.each(inverseCases.map((c, i) => [i, c] as const))('reference case %i: eight solutions as a set to 1e-9', (_i, c) => {
    const solutions = threeRRRInverse(c.geometry, poseOf(c.pose));
    expect(solutions).toHaveLength(8);
    expect(unmatched(c.theta, solutions, anglesDistance, 1e-9)).toEqual([]);
    for (const s of solutions) for (const v of s) expect(v > -Math.PI && v <= Math.PI).toBe(true);
  });

  test.each(inverseCases.map((c, i) => [i, c] as const))(
    'reference case %i: solutions come in the documented order +++ … −−− and close the loops',
    (_i, c) => {
      const pose = poseOf(c.pose);
      threeRRRInverse(c.geometry, pose).forEach((theta, k) => {
        expect(threeRRRWorkingModes(c.geometry, theta, pose)).toEqual(THREE_RRR_WORKING_MODES[k]);
        expect(threeRRRInverseBranch(c.geometry, pose, THREE_RRR_WORKING_MODES[k] ?? [1, 1, 1])).toEqual(theta);
        expect(threeRRRLoopResidual(c.geometry, theta, pose)).toBeLessThan(1e-14);
      });
    },
  );

  test('random reachable poses: every branch closes the loops and has the requested working modes', () => {
    fc.assert(
      fc.property(reachableGeometryAndPose(), ({ g, pose }) => {
        const solutions = threeRRRInverse(g, pose);
        expect(solutions).toHaveLength(8);
        solutions.forEach((theta, k) => {
          expect(threeRRRLoopResidual(g, theta, pose)).toBeLessThan(1e-12);
          const { type1 } = threeRRRJacobians(g, theta, pose);
          // The mode sign is only meaningful away from a stretched or folded chain.
          if (Math.min(...type1.map(Math.abs)) > 1e-9) expect(threeRRRWorkingModes(g, theta, pose)).toEqual(THREE_RRR_WORKING_MODES[k]);
        });
      }),
      { numRuns: 500 },
    );
  });

  test.each<[string, Pose]>([
    ['far away', { x: 10, y: 10, phi: 0 }],
    ['inside the hole of chain 1', { x: 0.02, y: 0.02, phi: 0 }],
  ])('unreachable pose (%s) gives [] and a null branch, never NaN', (_name, pose) => {
    expect(threeRRRInverse(g0, pose)).toEqual([]);
    for (const modes of THREE_RRR_WORKING_MODES) {
      const s = threeRRRInverseBranch(g0, pose, modes);
      if (s) for (const v of s) expect(Number.isFinite(v)).toBe(true);
    }
    expect(threeRRRInverseBranch(g0, { x: 10, y: 10, phi: 0 }, [1, 1, 1])).toBeNull();
  });

  test('a stretched chain (tangency) still has its double solution', () => {
    const { A } = threeRRRPlatform(g0, pose0);
    const reach = Math.hypot(A.x, A.y);
    const g = { ...g0, a1: reach / 2, b1: reach / 2 };
    const solutions = threeRRRInverse(g, pose0);
    expect(solutions).toHaveLength(8);
    // Both working modes of chain 1 point the crank straight at A.
    for (const s of solutions) expect(s[0]).toBeCloseTo(Math.atan2(A.y, A.x), 6);
    expect(threeRRRInverse({ ...g, b1: reach / 2 - 1e-6 }, pose0)).toEqual([]);
  });
});

describe('error rules: non-finite numbers and lengths ≤ 0 throw a RangeError naming the field', () => {
  const theta0: [number, number, number] = anglesOf(inverseCases[0]?.theta[0] ?? []);
  const calls: [string, (g: ThreeRRRGeometry, theta: [number, number, number], pose: Pose) => unknown][] = [
    ['threeRRRInverse', (g, _t, p) => threeRRRInverse(g, p)],
    ['threeRRRInverseBranch', (g, _t, p) => threeRRRInverseBranch(g, p, [1, 1, 1])],
    ['threeRRRForward', (g, t) => threeRRRForward(g, t)],
    ['threeRRRJacobians', (g, t, p) => threeRRRJacobians(g, t, p)],
    ['threeRRRLinesMeet', (g, t, p) => threeRRRLinesMeet(g, t, p)],
    ['threeRRRLoopResidual', (g, t, p) => threeRRRLoopResidual(g, t, p)],
    ['threeRRRWorkingModes', (g, t, p) => threeRRRWorkingModes(g, t, p)],
    ['threeRRRWorkspace', (g, _t, p) => threeRRRWorkspace(g, p.phi)],
    ['threeRRRPlatform', (g, _t, p) => threeRRRPlatform(g, p)],
  ];
  const fields = Object.keys(g0) as (keyof ThreeRRRGeometry)[];
  const lengths = ['h', 'a1', 'b1', 'a2', 'b2', 'a3', 'b3'] as const;
  const bad = [Number.NaN, Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY];

  test.each(calls.flatMap(([name, call]) => fields.flatMap((f) => bad.map((v) => [name, f, v, call] as const))))(
    '%s with %s = %f',
    (_name, field, value, call) => {
      const g = { ...g0, [field]: value };
      expect(() => call(g, theta0, pose0)).toThrow(RangeError);
      expect(() => call(g, theta0, pose0)).toThrow(new RegExp(`^${field} must`));
    },
  );

  test.each(calls.flatMap(([name, call]) => lengths.flatMap((f) => [0, -0.5].map((v) => [name, f, v, call] as const))))(
    '%s with length %s = %f',
    (_name, field, value, call) => {
      expect(() => call({ ...g0, [field]: value }, theta0, pose0)).toThrow(new RegExp(`^${field} must be a length > 0`));
    },
  );

  test.each([
    ['threeRRRForward', 0, 'theta1'],
    ['threeRRRForward', 1, 'theta2'],
    ['threeRRRForward', 2, 'theta3'],
  ] as const)('%s with a non-finite input angle names %s', (_name, index, field) => {
    const theta: [number, number, number] = [...theta0];
    theta[index] = Number.NaN;
    expect(() => threeRRRForward(g0, theta)).toThrow(new RegExp(`^${field} must`));
    expect(() => threeRRRJacobians(g0, theta, pose0)).toThrow(new RegExp(`^${field} must`));
  });

  test.each(['x', 'y', 'phi'] as const)('a non-finite pose field %s is named', (field) => {
    const pose = { ...pose0, [field]: Number.POSITIVE_INFINITY };
    expect(() => threeRRRInverse(g0, pose)).toThrow(new RegExp(`^${field} must`));
    expect(() => threeRRRLoopResidual(g0, theta0, pose)).toThrow(new RegExp(`^${field} must`));
  });

  test('Qx, Rx, Ry may be zero or negative (they are coordinates, not lengths)', () => {
    expect(() => threeRRRInverse({ ...g0, Qx: 0, Rx: -1, Ry: 0 }, pose0)).not.toThrow();
  });
});
