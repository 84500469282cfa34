// Shared helpers for the 3RRR and polynomial-root tests: set matching, angle distances, reference cases, fast-check arbitraries.
import fc from 'fast-check';
import fixtures from '../../fixtures/kinematics-cases.json';
import {
  angleDiff,
  threeRRRInternal,
  platformRadius,
  type Pose,
  type ThreeRRRAngles,
  type ThreeRRRGeometry,
} from '../../../src/core';

/** |a − b| modulo 2π. */
export const angleDistance = (a: number, b: number): number => Math.abs(angleDiff(a, b));

/** Largest angle distance between two angle triples. */
export const anglesDistance = (p: readonly number[], q: readonly number[]): number =>
  Math.max(...p.map((v, i) => angleDistance(v, q[i] as number)));

/**
 * Matches every expected item to a distinct actual item within tol; returns the expected items left unmatched.
 * Greedy is enough: the tolerances are far below the spacing of the items compared.
 */
export function unmatched<E, A>(expected: readonly E[], actual: readonly A[], distance: (e: E, a: A) => number, tol: number): E[] {
  const used = new Set<number>();
  return expected.filter((e) => {
    const k = actual.findIndex((a, i) => !used.has(i) && distance(e, a) <= tol);
    if (k < 0) return true;
    used.add(k);
    return false;
  });
}

export type ForwardCase = (typeof fixtures.threeRRR.forward)[number];
export const forwardCases: ForwardCase[] = fixtures.threeRRR.forward;
export const inverseCases = fixtures.threeRRR.inverse;
export const poseOf = (p: readonly number[]): Pose => ({ x: p[0] as number, y: p[1] as number, phi: p[2] as number });
export const anglesOf = (t: readonly number[]): ThreeRRRAngles => [t[0] as number, t[1] as number, t[2] as number];

const between = (min: number, max: number): fc.Arbitrary<number> => fc.double({ min, max, noNaN: true, noDefaultInfinity: true });

/**
 * A random geometry with a pose that every chain reaches: base, platform size, pose and cranks are drawn, then each
 * elbow is put at a random crank angle and the distal length bi is whatever |Vi − Di| that makes (kept ≥ 0.08).
 */
export const reachableGeometryAndPose = (phi?: number): fc.Arbitrary<{ g: ThreeRRRGeometry; pose: Pose }> =>
  fc
    .record({
      Qx: between(0.6, 1.4),
      Rx: between(-0.2, 1.2),
      Ry: between(0.6, 1.4),
      h: between(0.1, 0.5),
      a1: between(0.2, 0.8),
      a2: between(0.2, 0.8),
      a3: between(0.2, 0.8),
      x: between(0.2, 0.8),
      y: between(0.2, 0.7),
      phi: phi === undefined ? between(-Math.PI, Math.PI) : fc.constant(phi),
      e1: between(-Math.PI, Math.PI),
      e2: between(-Math.PI, Math.PI),
      e3: between(-Math.PI, Math.PI),
    })
    .map(({ Qx, Rx, Ry, h, a1, a2, a3, x, y, phi: p, e1, e2, e3 }) => {
      const partial = { Qx, Rx, Ry, h, a1, a2, a3, b1: 1, b2: 1, b3: 1 };
      const { A, B, C } = threeRRRInternal.vertices(x, y, Math.cos(p), Math.sin(p), platformRadius(partial));
      const { D, E, F } = threeRRRInternal.elbows(partial, e1, e2, e3);
      const g = { ...partial, b1: Math.hypot(A.x - D.x, A.y - D.y), b2: Math.hypot(B.x - E.x, B.y - E.y), b3: Math.hypot(C.x - F.x, C.y - F.y) };
      return { g, pose: { x, y, phi: p } };
    })
    .filter(({ g }) => Math.min(g.b1, g.b2, g.b3) >= 0.08);
