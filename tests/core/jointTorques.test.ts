// Joint torques τ = −Jᵀ·load checked by virtual work against finite differences of the kinematics, a hand-worked sign case, the singular behaviour and bad input.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import {
  THREE_RRR_WORKING_MODES,
  angleDiff,
  fiveBarForwardBranch,
  fiveBarInverseBranch,
  fiveBarJacobians,
  fiveBarJointTorques,
  fiveBarTaskSingularCurves,
  ratioOrInfinity,
  threeRRRForward,
  threeRRRInverseBranch,
  threeRRRJacobians,
  threeRRRJointTorques,
  threeRRRWorkingModes,
  type Pose,
  type ThreeRRRAngles,
  type ThreeRRRGeometry,
} from '../../src/core';
import { angleArb, geometryArb, namedGeometries, uniformArb } from './fiveBar/fiveBarArbitraries';
import { fiveBarElbows, stretchedPosture, threeRRRCases, typeTwoPoints } from './conditionTestUtils';
import { reachableGeometryAndPose } from './threeRRR/threeRRRTestUtils';

// Property runs and reference grids take seconds, and more on a shared machine under load: well past the 5 s default.
const SLOW = { timeout: 60_000 };

// Loads of size 0.1–3 in any direction (not near 0, where the work terms would be rounding noise).
const loadArb = fc.tuple(uniformArb(0.1, 3), uniformArb(-Math.PI, Math.PI)).map(([size, angle]) => ({ Fx: size * Math.cos(angle), Fy: size * Math.sin(angle) }));

/**
 * d/ds at s = 0 of f by Richardson-extrapolated central differences (error O(h⁴) instead of O(h²), so a moderate step
 * keeps both the rounding ~ε/h and the truncation small), or null where f is undefined at a sample.
 */
function derivative(f: (s: number) => number[] | null, h: number): number[] | null {
  const samples = [h, -h, h / 2, -h / 2].map(f);
  const [a, b, c, d] = samples;
  if (!a || !b || !c || !d) return null;
  return a.map((_, i) => {
    const coarse = ((a[i] as number) - (b[i] as number)) / (2 * h);
    const fine = ((c[i] as number) - (d[i] as number)) / h;
    return (4 * fine - coarse) / 3;
  });
}

/** |Σ τi·θ'i + w·x'| over Σ of the terms' sizes: 0 when τ = −Jᵀ·w, for the joint rates θ' and task rates x'. */
function virtualWorkResidual(torques: readonly number[], thetaRate: readonly number[], load: readonly number[], taskRate: readonly number[]): number {
  const terms = [...torques.map((t, i) => t * (thetaRate[i] as number)), ...load.map((w, i) => w * (taskRate[i] as number))];
  return Math.abs(terms.reduce((s, t) => s + t, 0)) / terms.reduce((s, t) => s + Math.abs(t), 0);
}

/**
 * Far enough from both kinds of singularity (normalised measures, fiveBarJacobian.ts / threeRRRJacobian.ts) that the
 * kinematics is smooth over the step: near a stretched chain the inverse kinematics behaves like a square root and
 * near a type-2 singularity two forward branches come close.
 */
const clearOfSingularities = (j: { type2: number; type1: readonly number[] }): boolean =>
  Math.abs(j.type2) > 0.1 && j.type1.every((t) => Math.abs(t) > 0.1);

/**
 * Step of the finite differences and the residual allowed. Over 2500–5000 random postures per test the largest
 * residual measured was 1e-7 (five-bar 2e-8, 3RRR forward 1e-7, inverse 1.4e-8); a wrong τ leaves one of order 1.
 */
const STEP = 3e-5;
// Finite differences of the kinematics: an unseeded CI run reached 1.00000000000001e-6 on a thin 3RRR design.
const TOLERANCE = 2e-6;

describe('fiveBarJointTorques', SLOW, () => {
  test('virtual work: τ·δθ + F·δP = 0 for joint steps, δP from the forward kinematics (random postures and loads)', () => {
    let checked = 0;
    fc.assert(
      fc.property(geometryArb, angleArb, angleArb, fc.constantFrom(1, -1), angleArb, loadArb, (g, t1, t2, mode, direction, load) => {
        const p = fiveBarForwardBranch(g, t1, t2, mode);
        fc.pre(p !== null && clearOfSingularities(fiveBarJacobians(g, t1, t2, p)));
        const d1 = Math.cos(direction), d2 = Math.sin(direction);
        const rate = derivative((s) => {
          const q = fiveBarForwardBranch(g, t1 + s * d1, t2 + s * d2, mode);
          return q ? [q.x, q.y] : null;
        }, STEP);
        fc.pre(rate !== null);
        checked++;
        const { torques, unbounded } = fiveBarJointTorques(g, t1, t2, p, load);
        expect(unbounded).toBe(false);
        expect(virtualWorkResidual(torques, [d1, d2], [load.Fx, load.Fy], rate)).toBeLessThan(TOLERANCE);
      }),
      { numRuns: 800 },
    );
    expect(checked).toBeGreaterThan(200);
  });

  test('sign convention by hand: the symmetric posture holding a weight F = (0, −1) needs τ1 = +1 (counter-clockwise) and τ2 = −1', () => {
    // b = 4, bars √2, P = (2, 0), elbows (1, −1) and (3, −1): each distal bar is pushed toward its elbow and turns its
    // crank the other way (chain 1 clockwise), so motor 1 pushes counter-clockwise; chain 2 is the mirror image.
    const g = { b: 4, L1: Math.SQRT2, L2: Math.SQRT2, L3: Math.SQRT2, L4: Math.SQRT2 };
    const { torques, unbounded } = fiveBarJointTorques(g, -Math.PI / 4, (-3 * Math.PI) / 4, { x: 2, y: 0 }, { Fx: 0, Fy: -1 });
    expect(unbounded).toBe(false);
    expect(torques[0]).toBeCloseTo(1, 12);
    expect(torques[1]).toBeCloseTo(-1, 12);
  });

  test('finite at a type-1 singularity (P = 2·B1, L1 = L2): the stretched chain carries the load and its motor torque is 0', () => {
    const g = { b: 1, L1: 1, L2: 1, L3: 1.6, L4: 1.2 };
    const [b1] = fiveBarElbows(g, 0.3, 0);
    const p = { x: 2 * b1.x, y: 2 * b1.y };
    const theta = fiveBarInverseBranch(g, p, [1, 1]);
    if (!theta) throw new Error('chain 2 reaches P');
    for (const load of [{ Fx: 1, Fy: 0 }, { Fx: -0.3, Fy: 2 }]) {
      const { torques, unbounded } = fiveBarJointTorques(g, 0.3, theta[1], p, load);
      expect(unbounded).toBe(false);
      expect(Math.abs(torques[0])).toBe(0);
      expect(Number.isFinite(torques[1])).toBe(true);
    }
  });

  test('approaching a type-2 curve the torques grow like 1/δ; at det A = 0 the result is ±Infinity and flagged, never NaN', () => {
    const g = namedGeometries[1]?.[1];
    if (!g) throw new Error('named geometries');
    const curve = fiveBarTaskSingularCurves(g, [1, 1])[0];
    const a = curve?.points[10], b = curve?.points[11];
    if (!a || !b) throw new Error('the generic design has a ++ curve');
    const len = Math.hypot(b.x - a.x, b.y - a.y);
    const sizes = [1e-3, 1e-4, 1e-5].map((delta) => {
      const p = { x: a.x - (delta * (b.y - a.y)) / len, y: a.y + (delta * (b.x - a.x)) / len };
      const theta = fiveBarInverseBranch(g, p, [1, 1]);
      if (!theta) throw new Error('inside the workspace');
      const { torques } = fiveBarJointTorques(g, theta[0], theta[1], p, { Fx: 0.4, Fy: -1 });
      return Math.hypot(...torques);
    });
    expect((sizes[1] as number) / (sizes[0] as number)).toBeCloseTo(10, 0);
    expect((sizes[2] as number) / (sizes[1] as number)).toBeCloseTo(10, 0);
    // The division the torques end with, at det A = 0.
    expect(ratioOrInfinity(2, 0)).toBe(Infinity);
    expect(ratioOrInfinity(-2, -0)).toBe(-Infinity);
    expect(ratioOrInfinity(0, 0)).toBe(0);
  });

  test.each([
    ['Fx', { Fx: Number.NaN, Fy: 0 }],
    ['Fy', { Fx: 0, Fy: Infinity }],
  ])('bad %s → RangeError naming it', (field, load) => {
    const g = { b: 4, L1: 1.5, L2: 1.5, L3: 1.5, L4: 1.5 };
    expect(() => fiveBarJointTorques(g, 0, 0, { x: 2, y: 0 }, load)).toThrow(RangeError);
    expect(() => fiveBarJointTorques(g, 0, 0, { x: 2, y: 0 }, load)).toThrow(field);
    expect(() => fiveBarJointTorques({ ...g, L2: 0 }, 0, 0, { x: 2, y: 0 }, { Fx: 0, Fy: 0 })).toThrow('L2');
  });
});

/** The real forward solution nearest to `pose` (in x, y and φ together), or null: the same assembly after a small joint step. */
function nearestAssembly(g: ThreeRRRGeometry, theta: ThreeRRRAngles, pose: Pose): Pose | null {
  const distance = (p: Pose): number => Math.hypot(p.x - pose.x, p.y - pose.y, angleDiff(p.phi, pose.phi) * g.h);
  let best: Pose | null = null;
  for (const root of threeRRRForward(g, theta)) {
    if (root.real && (!best || distance(root.pose) < distance(best))) best = root.pose;
  }
  return best;
}

describe('threeRRRJointTorques', SLOW, () => {
  const unitArb = uniformArb(-1, 1);
  const directionArb = fc.tuple(unitArb, unitArb, unitArb);

  test('virtual work: τ·δθ + F·δG + M·δφ = 0 for joint steps, δG, δφ from the forward kinematics (random postures and loads)', () => {
    let checked = 0;
    fc.assert(
      fc.property(reachableGeometryAndPose(), fc.integer({ min: 0, max: 7 }), directionArb, loadArb, unitArb, ({ g, pose }, k, d, force, M) => {
        const theta = threeRRRInverseBranch(g, pose, THREE_RRR_WORKING_MODES[k] ?? [1, 1, 1]);
        if (!theta) throw new Error('reachable by construction');
        if (!clearOfSingularities(threeRRRJacobians(g, theta, pose)) || Math.hypot(...d) < 0.1) return;
        const rate = derivative((s) => {
          const moved = nearestAssembly(g, [theta[0] + s * d[0], theta[1] + s * d[1], theta[2] + s * d[2]], pose);
          return moved ? [moved.x, moved.y, angleDiff(moved.phi, pose.phi)] : null;
        }, STEP);
        if (!rate) return;
        checked++;
        const { torques, unbounded } = threeRRRJointTorques(g, theta, pose, { ...force, M });
        expect(unbounded).toBe(false);
        expect(virtualWorkResidual(torques, d, [force.Fx, force.Fy, M], rate)).toBeLessThan(TOLERANCE);
      }),
      { numRuns: 500 },
    );
    expect(checked).toBeGreaterThan(150);
  });

  test('virtual work with the joint steps of small platform motions (inverse kinematics, random postures and loads)', () => {
    let checked = 0;
    fc.assert(
      fc.property(reachableGeometryAndPose(), fc.integer({ min: 0, max: 7 }), directionArb, loadArb, unitArb, ({ g, pose }, k, d, force, M) => {
        const modes = THREE_RRR_WORKING_MODES[k] ?? [1, 1, 1];
        const theta = threeRRRInverseBranch(g, pose, modes);
        if (!theta) throw new Error('reachable by construction');
        if (!clearOfSingularities(threeRRRJacobians(g, theta, pose)) || Math.hypot(...d) < 0.1) return;
        const thetaRate = derivative((s) => {
          const moved = threeRRRInverseBranch(g, { x: pose.x + s * d[0], y: pose.y + s * d[1], phi: pose.phi + s * d[2] }, modes);
          return moved ? moved.map((t, i) => angleDiff(t, theta[i] as number)) : null;
        }, STEP);
        if (!thetaRate) return;
        checked++;
        const { torques } = threeRRRJointTorques(g, theta, pose, { ...force, M });
        expect(virtualWorkResidual(torques, thetaRate, [force.Fx, force.Fy, M], d)).toBeLessThan(TOLERANCE);
      }),
      { numRuns: 500 },
    );
    expect(checked).toBeGreaterThan(300);
  });

  test.each([false, true])('finite at a type-1 singularity (chain 1 exactly stretched, chain 2 too: %s), that chain’s τ = 0', (two) => {
    const { g, theta, pose } = stretchedPosture(two);
    const { torques, unbounded } = threeRRRJointTorques(g, theta, pose, { Fx: 0.5, Fy: -1, M: 0.1 });
    expect(unbounded).toBe(false);
    expect(Math.abs(torques[0])).toBe(0);
    if (two) expect(Math.abs(torques[1])).toBe(0);
    expect(torques.every(Number.isFinite)).toBe(true);
  });

  test('approaching the type-2 locus the torques grow like 1/δ', () => {
    const c = threeRRRCases[0];
    if (!c) throw new Error('fixtures');
    const modes = threeRRRWorkingModes(c.g, c.theta, c.pose);
    const point = typeTwoPoints(c.g, c.pose.phi, modes)[0];
    if (!point) throw new Error('case 0 has a type-2 curve');
    const sizes = [1e-3, 1e-4, 1e-5].map((delta) => {
      const pose = { ...point.pose, x: point.pose.x + delta };
      const theta = threeRRRInverseBranch(c.g, pose, modes);
      if (!theta) throw new Error('inside the workspace');
      const { torques, unbounded } = threeRRRJointTorques(c.g, theta, pose, { Fx: 0.3, Fy: -1, M: 0.05 });
      expect(unbounded).toBe(false);
      return Math.hypot(...torques);
    });
    expect((sizes[1] as number) / (sizes[0] as number)).toBeCloseTo(10, 0);
    expect((sizes[2] as number) / (sizes[1] as number)).toBeCloseTo(10, 0);
  });

  test('linear in the load: τ(F, M) = τ(F, 0) + τ(0, M), and a pure moment needs torque', () => {
    const g = { Qx: 1.05433, Rx: 0.74181, Ry: 2.155515, h: 0.361502, a1: 1.245199, b1: 0.970823, a2: 0.945084, b2: 1.122056, a3: 1.003543, b3: 1.249103 };
    const theta: ThreeRRRAngles = [0.21031802658956023, 2.5721431819137024, -3.3029511137657335];
    const pose = { x: 0.79858, y: 1.303103, phi: 0.749374 };
    const both = threeRRRJointTorques(g, theta, pose, { Fx: 0.3, Fy: -0.8, M: 0.2 }).torques;
    const force = threeRRRJointTorques(g, theta, pose, { Fx: 0.3, Fy: -0.8, M: 0 }).torques;
    const moment = threeRRRJointTorques(g, theta, pose, { Fx: 0, Fy: 0, M: 0.2 }).torques;
    both.forEach((t, i) => {
      expect(t).toBeCloseTo((force[i] as number) + (moment[i] as number), 12);
    });
    expect(Math.hypot(...moment)).toBeGreaterThan(0);
  });

  test.each([
    ['Fx', { Fx: Number.NaN, Fy: 0, M: 0 }],
    ['Fy', { Fx: 0, Fy: -Infinity, M: 0 }],
    ['M', { Fx: 0, Fy: 0, M: Number.NaN }],
  ])('bad %s → RangeError naming it', (field, load) => {
    const g = { Qx: 1, Rx: 0.5, Ry: 1, h: 0.3, a1: 0.5, b1: 0.5, a2: 0.5, b2: 0.5, a3: 0.5, b3: 0.5 };
    const pose = { x: 0.5, y: 0.4, phi: 0 };
    expect(() => threeRRRJointTorques(g, [0, 1, 2], pose, load)).toThrow(RangeError);
    expect(() => threeRRRJointTorques(g, [0, 1, 2], pose, load)).toThrow(field);
    expect(() => threeRRRJointTorques(g, [0, Number.NaN, 2], pose, { Fx: 0, Fy: 0, M: 0 })).toThrow('theta2');
  });
});
