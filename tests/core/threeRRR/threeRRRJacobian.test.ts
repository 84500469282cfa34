// 3RRR Jacobians A·ẋ = B·θ̇ checked by finite differences, the type-2 measure, and where the lines DA, EB, FC meet.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import {
  THREE_RRR_WORKING_MODES,
  angleDiff,
  det3,
  threeRRRForward,
  threeRRRInverseBranch,
  threeRRRJacobians,
  threeRRRLinesMeet,
  threeRRRLoopResidual,
  threeRRRPlatform,
  type Matrix3,
  type Pose,
  type ThreeRRRAngles,
  type ThreeRRRGeometry,
} from '../../../src/core';
import { anglesOf, forwardCases, reachableGeometryAndPose } from './threeRRRTestUtils';

const times = (m: Matrix3, v: readonly number[]): number[] => m.map((row) => row.reduce((s, a, j) => s + a * (v[j] as number), 0));
const maxDiff = (p: readonly number[], q: readonly number[]): number => Math.max(...p.map((v, i) => Math.abs(v - (q[i] as number))));
const shift = (pose: Pose, d: readonly number[], e: number): Pose => ({
  x: pose.x + e * (d[0] as number),
  y: pose.y + e * (d[1] as number),
  phi: pose.phi + e * (d[2] as number),
});

describe('threeRRRJacobians', () => {
  test('A·ẋ = B·θ̇ by central differences of the inverse kinematics of each branch (random postures)', () => {
    const direction = fc.tuple(...[0, 1, 2].map(() => fc.double({ min: -1, max: 1, noNaN: true })));
    let checked = 0;
    fc.assert(
      fc.property(reachableGeometryAndPose(), fc.integer({ min: 0, max: 7 }), direction, ({ g, pose }, k, d) => {
        const modes = THREE_RRR_WORKING_MODES[k] ?? [1, 1, 1];
        const theta = threeRRRInverseBranch(g, pose, modes);
        if (!theta) throw new Error('reachable by construction');
        const { A, B, type1 } = threeRRRJacobians(g, theta, pose);
        // Near a stretched chain IK is not differentiable; stay clear of it.
        if (Math.min(...type1.map(Math.abs)) < 0.05) return;
        const e = 1e-6;
        const plus = threeRRRInverseBranch(g, shift(pose, d, e), modes);
        const minus = threeRRRInverseBranch(g, shift(pose, d, -e), modes);
        if (!plus || !minus) return;
        checked++;
        const thetaDot = plus.map((v, i) => angleDiff(v, minus[i] as number) / (2 * e));
        const lhs = times(A, d);
        const rhs = times(B, thetaDot);
        // Central differences: O(e²) truncation, relative to the size of the terms.
        const scale = Math.max(1, ...lhs.map(Math.abs), ...rhs.map(Math.abs));
        expect(maxDiff(lhs, rhs)).toBeLessThan(1e-5 * scale);
      }),
      { numRuns: 1000 },
    );
    expect(checked).toBeGreaterThan(300);
  });

  test.each(forwardCases.map((c, i) => [i, c] as const))(
    'case %i: A·ẋ = B·θ̇ by central differences of the forward kinematics (every real assembly)',
    (_i, c) => {
      const g = c.geometry;
      const theta = anglesOf(c.theta);
      const dTheta = [0.3, -0.7, 0.5];
      const e = 1e-6;
      const at = (s: number): ThreeRRRAngles => [theta[0] + s * 0.3, theta[1] - s * 0.7, theta[2] + s * 0.5];
      for (const root of threeRRRForward(g, theta).filter((r) => r.real)) {
        const { A, B, type2 } = threeRRRJacobians(g, theta, root.pose);
        if (Math.abs(type2) < 1e-3) continue;
        // The same assembly at θ ± e·dθ is the real root nearest the current one.
        const near = (t: ThreeRRRAngles): Pose => {
          const best = threeRRRForward(g, t)
            .filter((r) => r.real)
            .sort((p, q) => Math.abs(angleDiff(p.phi.re, root.phi.re)) - Math.abs(angleDiff(q.phi.re, root.phi.re)))[0];
          if (!best) throw new Error('the assembly persists under a small motion');
          return best.pose;
        };
        const p = near(at(e));
        const m = near(at(-e));
        const xDot = [(p.x - m.x) / (2 * e), (p.y - m.y) / (2 * e), angleDiff(p.phi, m.phi) / (2 * e)];
        const lhs = times(A, xDot);
        const rhs = times(B, dTheta);
        expect(maxDiff(lhs, rhs)).toBeLessThan(1e-5 * Math.max(1, ...rhs.map(Math.abs)));
      }
    },
  );

  test('rows of A are (wi, cross(ri, wi)), B is diagonal, detA = det A, and type2 is scale-free', () => {
    const c = forwardCases[0];
    if (!c) throw new Error('fixtures');
    const theta = anglesOf(c.theta);
    const root = threeRRRForward(c.geometry, theta).find((r) => r.real);
    if (!root) throw new Error('case 0 has real roots');
    const j = threeRRRJacobians(c.geometry, theta, root.pose);
    expect(j.detA).toBeCloseTo(det3(j.A), 15);
    expect(j.B[0][1]).toBe(0);
    expect(j.B[2][0]).toBe(0);
    const { A: vertexA } = threeRRRPlatform(c.geometry, root.pose);
    const D = { x: c.geometry.a1 * Math.cos(theta[0]), y: c.geometry.a1 * Math.sin(theta[0]) };
    expect(j.A[0][0]).toBeCloseTo(vertexA.x - D.x, 14);
    expect(j.A[0][2]).toBeCloseTo((vertexA.x - root.pose.x) * (vertexA.y - D.y) - (vertexA.y - root.pose.y) * (vertexA.x - D.x), 14);
    expect(j.B[0][0]).toBeCloseTo(D.x * (vertexA.y - D.y) - D.y * (vertexA.x - D.x), 14);
    // Scaling every length by s scales det A by s⁴ and leaves type2 unchanged.
    const s = 3.7;
    const scaled = Object.fromEntries(Object.entries(c.geometry).map(([k, v]) => [k, v * s])) as ThreeRRRGeometry;
    const pose = { x: root.pose.x * s, y: root.pose.y * s, phi: root.pose.phi };
    const k = threeRRRJacobians(scaled, theta, pose);
    expect(k.detA / j.detA).toBeCloseTo(s ** 4, 9);
    expect(k.type2).toBeCloseTo(j.type2, 12);
  });
});

/** A geometry and posture whose distal bars lie on given lines: elbow Di = Vi − bi·(unit direction of line i). */
function postureWithBars(
  pose: Pose,
  h: number,
  directions: (v: { x: number; y: number }, i: number) => { x: number; y: number },
): { g: ThreeRRRGeometry; theta: ThreeRRRAngles } {
  const probe = { Qx: 1, Rx: 0.5, Ry: 1, h, a1: 1, b1: 1, a2: 1, b2: 1, a3: 1, b3: 1 };
  const { A, B, C } = threeRRRPlatform(probe, pose);
  const bars = [0.3, 0.35, 0.4];
  const elbows = [A, B, C].map((v, i) => {
    const u = directions(v, i);
    const n = Math.hypot(u.x, u.y);
    return { x: v.x - ((bars[i] as number) * u.x) / n, y: v.y - ((bars[i] as number) * u.y) / n };
  });
  const bases = [{ x: 0, y: 0 }, { x: 1, y: 0 }, { x: 0.5, y: 1 }];
  const [D, E, F] = elbows as [{ x: number; y: number }, { x: number; y: number }, { x: number; y: number }];
  const len = (o: { x: number; y: number }, p: { x: number; y: number }): number => Math.hypot(p.x - o.x, p.y - o.y);
  const ang = (o: { x: number; y: number }, p: { x: number; y: number }): number => Math.atan2(p.y - o.y, p.x - o.x);
  const [P, Q, R] = bases as [{ x: number; y: number }, { x: number; y: number }, { x: number; y: number }];
  const g = { ...probe, a1: len(P, D), b1: bars[0] as number, a2: len(Q, E), b2: bars[1] as number, a3: len(R, F), b3: bars[2] as number };
  return { g, theta: [ang(P, D), ang(Q, E), ang(R, F)] };
}

describe('threeRRRLinesMeet', () => {
  const pose = { x: 0.5, y: 0.4, phi: 0.3 };

  test('bars pointing at G: the lines meet at G, spread 0 and det A = 0 (type-2 singular)', () => {
    const { g, theta } = postureWithBars(pose, 0.2, (v) => ({ x: v.x - pose.x, y: v.y - pose.y }));
    expect(threeRRRLoopResidual(g, theta, pose)).toBeLessThan(1e-14);
    const meet = threeRRRLinesMeet(g, theta, pose);
    expect(meet.point?.x).toBeCloseTo(pose.x, 12);
    expect(meet.point?.y).toBeCloseTo(pose.y, 12);
    expect(meet.spread).toBeLessThan(1e-12);
    expect(Math.abs(threeRRRJacobians(g, theta, pose).type2)).toBeLessThan(1e-12);
  });

  test('bars meeting at a point off the platform: the same, at that point', () => {
    const target = { x: 2, y: -1 };
    const { g, theta } = postureWithBars(pose, 0.2, (v) => ({ x: v.x - target.x, y: v.y - target.y }));
    const meet = threeRRRLinesMeet(g, theta, pose);
    expect(meet.point?.x).toBeCloseTo(target.x, 10);
    expect(meet.point?.y).toBeCloseTo(target.y, 10);
    expect(meet.spread).toBeLessThan(1e-12);
    expect(Math.abs(threeRRRJacobians(g, theta, pose).type2)).toBeLessThan(1e-12);
  });

  test('parallel bars: no finite meeting point, spread 0, det A = 0', () => {
    const { g, theta } = postureWithBars(pose, 0.2, () => ({ x: 0.6, y: 0.8 }));
    const meet = threeRRRLinesMeet(g, theta, pose);
    expect(meet.point).toBeNull();
    expect(meet.spread).toBeLessThan(1e-12);
    expect(Math.abs(threeRRRJacobians(g, theta, pose).type2)).toBeLessThan(1e-12);
  });

  test('a generic posture: the lines miss each other and det A ≠ 0; spread grows with |type2|', () => {
    const { g, theta } = postureWithBars(pose, 0.2, (_v, i) => [{ x: 1, y: 0.2 }, { x: -0.3, y: 1 }, { x: 0.5, y: -1 }][i] ?? { x: 1, y: 0 });
    const meet = threeRRRLinesMeet(g, theta, pose);
    expect(meet.point).not.toBeNull();
    expect(meet.spread).toBeGreaterThan(0.05);
    expect(Math.abs(threeRRRJacobians(g, theta, pose).type2)).toBeGreaterThan(0.05);
  });

  test('random postures: det A and the spread vanish together', () => {
    fc.assert(
      fc.property(reachableGeometryAndPose(), fc.integer({ min: 0, max: 7 }), ({ g, pose: p }, k) => {
        const theta = threeRRRInverseBranch(g, p, THREE_RRR_WORKING_MODES[k] ?? [1, 1, 1]);
        if (!theta) throw new Error('reachable by construction');
        const { type2 } = threeRRRJacobians(g, theta, p);
        const { point, spread } = threeRRRLinesMeet(g, theta, p);
        if (point && spread < 1e-9) expect(Math.abs(type2)).toBeLessThan(1e-6);
        if (Math.abs(type2) > 1e-3 && point) expect(spread).toBeGreaterThan(0);
      }),
      { numRuns: 500 },
    );
  });
});
