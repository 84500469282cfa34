// 3RRR geometry (base, platform, elbows), inverse kinematics with working-mode labels and loop closure (DESIGN.md §1–2, paper Fig. 4).
import { circleIntersectionPoints, intersectionPoints } from '../circleIntersection';
import type { Sign } from '../chains';
import type { Pose } from '../legsTriangleForward';
import { angleFrom, cross, signOf, sub, type Vec2 } from '../vec';
import { assertFinite, assertPositiveLength } from '../validate';

export type ThreeRRRGeometry = {
  Qx: number;
  Rx: number;
  Ry: number;
  h: number;
  a1: number;
  b1: number;
  a2: number;
  b2: number;
  a3: number;
  b3: number;
};
/** For the 3RRR the pose is the platform centre G = (x, y) and the orientation φ (direction of AB). */
export type { Pose };
/** Working mode of each chain: sign of cross(Di − Oi, Vi − Di) with O = P, Q, R and V = A, B, C. */
export type ThreeRRRWorkingModes = readonly [Sign, Sign, Sign];
export type ThreeRRRAngles = [number, number, number];

export const THREE_RRR_LENGTHS = ['h', 'a1', 'b1', 'a2', 'b2', 'a3', 'b3'] as const;
export const THREE_RRR_COORDINATES = ['Qx', 'Rx', 'Ry'] as const;

// Module-local handles on the checks: one lookup at load instead of one per field where imports are compiled to
// namespace property reads (test runners, dev servers: there the FK benchmark paid ~13 lookups per call for them).
const finite = assertFinite;
const positiveLength = assertPositiveLength;

/** Same checks as assertGeometry(g, THREE_RRR_LENGTHS, THREE_RRR_COORDINATES), spelled out so the hot paths see monomorphic property loads. */
export function assertThreeRRRGeometry(g: ThreeRRRGeometry): void {
  finite(g.Qx, 'Qx');
  finite(g.Rx, 'Rx');
  finite(g.Ry, 'Ry');
  positiveLength(g.h, 'h');
  positiveLength(g.a1, 'a1');
  positiveLength(g.b1, 'b1');
  positiveLength(g.a2, 'a2');
  positiveLength(g.b2, 'b2');
  positiveLength(g.a3, 'a3');
  positiveLength(g.b3, 'b3');
}

export function assertPose(pose: Pose): void {
  finite(pose.x, 'x');
  finite(pose.y, 'y');
  finite(pose.phi, 'phi');
}

export function assertAngles(theta: readonly [number, number, number]): void {
  finite(theta[0], 'theta1');
  finite(theta[1], 'theta2');
  finite(theta[2], 'theta3');
}

/** Platform circumradius r = h/√3. */
export const platformRadius = (g: ThreeRRRGeometry): number => g.h / Math.sqrt(3);

/** Base joints P = (0, 0), Q = (Qx, 0), R = (Rx, Ry). */
export function threeRRRBase(g: ThreeRRRGeometry): { P: Vec2; Q: Vec2; R: Vec2 } {
  assertThreeRRRGeometry(g);
  return { P: { x: 0, y: 0 }, Q: { x: g.Qx, y: 0 }, R: { x: g.Rx, y: g.Ry } };
}

// e(φ + 7π/6), e(φ − π/6), e(φ + π/2) by rotating e(φ) = (c, s): the vertex offsets of A, B, C from G over r.
const COS_30 = Math.sqrt(3) / 2;

/** A, B, C for G = (x, y), cos φ = c, sin φ = s, circumradius r; written as plain numbers so hot paths can inline. */
function vertices(x: number, y: number, c: number, s: number, r: number): { A: Vec2; B: Vec2; C: Vec2 } {
  return {
    // e(φ + 7π/6) = −e(φ + π/6) = (−(c·cos30 − s/2), −(s·cos30 + c/2))
    A: { x: x - r * (c * COS_30 - s / 2), y: y - r * (s * COS_30 + c / 2) },
    // e(φ − π/6) = (c·cos30 + s/2, s·cos30 − c/2)
    B: { x: x + r * (c * COS_30 + s / 2), y: y + r * (s * COS_30 - c / 2) },
    // e(φ + π/2) = (−s, c)
    C: { x: x - r * s, y: y + r * c },
  };
}

/** Platform vertices A = G + r·e(φ + 7π/6), B = G + r·e(φ − π/6), C = G + r·e(φ + π/2), r = h/√3. */
export function threeRRRPlatform(g: ThreeRRRGeometry, pose: Pose): { A: Vec2; B: Vec2; C: Vec2 } {
  assertThreeRRRGeometry(g);
  assertPose(pose);
  return vertices(pose.x, pose.y, Math.cos(pose.phi), Math.sin(pose.phi), platformRadius(g));
}

/** Elbows D = P + a1·e(θ1), E = Q + a2·e(θ2), F = R + a3·e(θ3). */
export function threeRRRElbows(g: ThreeRRRGeometry, theta: readonly [number, number, number]): { D: Vec2; E: Vec2; F: Vec2 } {
  assertThreeRRRGeometry(g);
  assertAngles(theta);
  return elbows(g, theta[0], theta[1], theta[2]);
}

function elbows(g: ThreeRRRGeometry, t1: number, t2: number, t3: number): { D: Vec2; E: Vec2; F: Vec2 } {
  return {
    D: { x: g.a1 * Math.cos(t1), y: g.a1 * Math.sin(t1) },
    E: { x: g.Qx + g.a2 * Math.cos(t2), y: g.a2 * Math.sin(t2) },
    F: { x: g.Rx + g.a3 * Math.cos(t3), y: g.Ry + g.a3 * Math.sin(t3) },
  };
}

/** The eight working-mode combinations in the fixed order +++, ++−, +−+, +−−, −++, −+−, −−+, −−− (chain 3 varies fastest). */
export const THREE_RRR_WORKING_MODES: readonly ThreeRRRWorkingModes[] = [
  [1, 1, 1],
  [1, 1, -1],
  [1, -1, 1],
  [1, -1, -1],
  [-1, 1, 1],
  [-1, 1, -1],
  [-1, -1, 1],
  [-1, -1, -1],
];

/** Inverse solution for the given working modes, or null when some chain cannot reach its platform vertex. */
export function threeRRRInverseBranch(g: ThreeRRRGeometry, pose: Pose, workingModes: ThreeRRRWorkingModes): ThreeRRRAngles | null {
  assertThreeRRRGeometry(g);
  assertPose(pose);
  const { A, B, C } = vertices(pose.x, pose.y, Math.cos(pose.phi), Math.sin(pose.phi), platformRadius(g));
  // The same arithmetic as threeRRRInverse, so a branch is bit-for-bit that entry of the eight.
  if (!chainAngles(0, 0, g.a1, A.x, A.y, g.b1, 0)) return null;
  if (!chainAngles(g.Qx, 0, g.a2, B.x, B.y, g.b2, 2)) return null;
  if (!chainAngles(g.Rx, g.Ry, g.a3, C.x, C.y, g.b3, 4)) return null;
  const pick = (chain: number, mode: Sign): number => chainPair[2 * chain + (mode === 1 ? 0 : 1)] as number;
  return [pick(0, workingModes[0]), pick(1, workingModes[1]), pick(2, workingModes[2])];
}

/**
 * All eight inverse solutions, in the order of THREE_RRR_WORKING_MODES (+++ … −−−), or [] when any chain cannot reach.
 * A chain at a tangency (stretched or folded) gives the same angle for both of its modes, so solutions repeat there.
 */
export function threeRRRInverse(g: ThreeRRRGeometry, pose: Pose): ThreeRRRAngles[] {
  assertThreeRRRGeometry(g);
  assertPose(pose);
  const { A, B, C } = vertices(pose.x, pose.y, Math.cos(pose.phi), Math.sin(pose.phi), platformRadius(g));
  // Both working modes of a chain from one circle–circle intersection; stop at the first chain that cannot reach.
  if (!chainAngles(0, 0, g.a1, A.x, A.y, g.b1, 0)) return [];
  if (!chainAngles(g.Qx, 0, g.a2, B.x, B.y, g.b2, 2)) return [];
  if (!chainAngles(g.Rx, g.Ry, g.a3, C.x, C.y, g.b3, 4)) return [];
  const p1 = chainPair[0] as number, m1 = chainPair[1] as number;
  const p2 = chainPair[2] as number, m2 = chainPair[3] as number;
  const p3 = chainPair[4] as number, m3 = chainPair[5] as number;
  return [
    [p1, p2, p3],
    [p1, p2, m3],
    [p1, m2, p3],
    [p1, m2, m3],
    [m1, p2, p3],
    [m1, p2, m3],
    [m1, m2, p3],
    [m1, m2, m3],
  ];
}

// Module-local handles on the shared intersection: one lookup at load instead of one per use where imports compile to
// namespace property reads (test runners, dev servers); a bundler makes them plain references anyway.
const intersect = circleIntersectionPoints;
const points = intersectionPoints;
const direction = angleFrom;

/** Crank angles (working mode +, then −) of the three chains, written by chainAngles. */
const chainPair = new Float64Array(6);

/**
 * Both crank angles of one chain, base (ax, ay), crank length `crank`, platform vertex (px, py), distal length
 * `distal`, into chainPair[at] (mode +) and chainPair[at + 1] (mode −); false when the vertex is out of reach.
 * One intersection for both modes. Mode + (cross(D − O, V − D) > 0) is the elbow on the right of base→vertex, the
 * side −1 point, as in chainAngle.
 */
function chainAngles(ax: number, ay: number, crank: number, px: number, py: number, distal: number, at: number): boolean {
  if (!intersect(ax, ay, crank, px, py, distal)) return false;
  chainPair[at] = direction(ax, ay, points[2] as number, points[3] as number);
  chainPair[at + 1] = direction(ax, ay, points[0] as number, points[1] as number);
  return true;
}

/** Working modes of a posture: sign of cross(Di − Oi, Vi − Di) for each chain (0 counts as +). */
export function threeRRRWorkingModes(g: ThreeRRRGeometry, theta: readonly [number, number, number], pose: Pose): ThreeRRRWorkingModes {
  assertThreeRRRGeometry(g);
  assertAngles(theta);
  assertPose(pose);
  const { D, E, F } = elbows(g, theta[0], theta[1], theta[2]);
  const { A, B, C } = vertices(pose.x, pose.y, Math.cos(pose.phi), Math.sin(pose.phi), platformRadius(g));
  return [
    signOf(cross(D, sub(A, D))),
    signOf(cross(sub(E, { x: g.Qx, y: 0 }), sub(B, E))),
    signOf(cross(sub(F, { x: g.Rx, y: g.Ry }), sub(C, F))),
  ];
}

/** Loop closure: max over the chains of | |Vi − Di| − bi |, 0 for an assembled posture (used to classify real roots). */
export function threeRRRLoopResidual(g: ThreeRRRGeometry, theta: readonly [number, number, number], pose: Pose): number {
  assertThreeRRRGeometry(g);
  assertAngles(theta);
  assertPose(pose);
  const { D, E, F } = elbows(g, theta[0], theta[1], theta[2]);
  const { A, B, C } = vertices(pose.x, pose.y, Math.cos(pose.phi), Math.sin(pose.phi), platformRadius(g));
  return Math.max(
    Math.abs(Math.hypot(A.x - D.x, A.y - D.y) - g.b1),
    Math.abs(Math.hypot(B.x - E.x, B.y - E.y) - g.b2),
    Math.abs(Math.hypot(C.x - F.x, C.y - F.y) - g.b3),
  );
}

/** Internal helpers shared with the forward solver, Jacobians and workspace (not re-validated). */
export const threeRRRInternal = { vertices, elbows };
