// Five-bar forward and inverse kinematics with branch labels (DESIGN.md §1–2, paper §3).
import { circleIntersection, circleIntersectionPoints, intersectionPoints } from '../circleIntersection';
import { angleFrom, cross, polar, sub, type Vec2 } from '../vec';
import { assertFinite, assertGeometry } from '../validate';
import { chainAngle, type Sign } from '../chains';

export type FiveBarGeometry = { b: number; L1: number; L2: number; L3: number; L4: number };
export type WorkingModes = readonly [Sign, Sign];

export const FIVE_BAR_LENGTHS = ['L1', 'L2', 'L3', 'L4'] as const;

// Module-local handles on the shared intersection: one lookup at load instead of one per use where imports compile to
// namespace property reads (test runners, dev servers); a bundler makes them plain references anyway.
const intersect = circleIntersectionPoints;
const points = intersectionPoints;
const direction = angleFrom;

export function assertFiveBarGeometry(g: FiveBarGeometry): void {
  assertGeometry(g, FIVE_BAR_LENGTHS, ['b']);
}

export const fiveBarA1 = (): Vec2 => ({ x: 0, y: 0 });
export const fiveBarA2 = (g: FiveBarGeometry): Vec2 => ({ x: g.b, y: 0 });
export const fiveBarB1 = (g: FiveBarGeometry, theta1: number): Vec2 => polar({ x: 0, y: 0 }, g.L1, theta1);
export const fiveBarB2 = (g: FiveBarGeometry, theta2: number): Vec2 => polar({ x: g.b, y: 0 }, g.L4, theta2);

/** Forward solution for one assembly mode (sign of cross(B2 − B1, P − B1)), or null when the loop cannot close. */
export function fiveBarForwardBranch(g: FiveBarGeometry, theta1: number, theta2: number, assemblyMode: Sign): Vec2 | null {
  return circleIntersection(fiveBarB1(g, theta1), g.L2, fiveBarB2(g, theta2), g.L3, assemblyMode);
}

/** All forward solutions: [assembly mode +, assembly mode −], or [] when unreachable. */
export function fiveBarForward(g: FiveBarGeometry, theta1: number, theta2: number): Vec2[] {
  assertFiveBarGeometry(g);
  assertFinite(theta1, 'theta1');
  assertFinite(theta2, 'theta2');
  // B1 and B2 once for both branches: the trigonometry is most of the cost.
  const b1 = fiveBarB1(g, theta1);
  const b2 = fiveBarB2(g, theta2);
  // Both assembly modes from one intersection (the same numbers circleIntersection gives for each side).
  if (!intersect(b1.x, b1.y, g.L2, b2.x, b2.y, g.L3)) return [];
  return [
    { x: points[0] as number, y: points[1] as number },
    { x: points[2] as number, y: points[3] as number },
  ];
}

/** Inverse solution for the given working modes [w1, w2], or null when P is out of reach of either chain. */
export function fiveBarInverseBranch(g: FiveBarGeometry, p: Vec2, workingModes: WorkingModes): [number, number] | null {
  const theta1 = chainAngle(fiveBarA1(), g.L1, p, g.L2, workingModes[0]);
  const theta2 = chainAngle(fiveBarA2(g), g.L4, p, g.L3, workingModes[1]);
  return theta1 === null || theta2 === null ? null : [theta1, theta2];
}

/** The four working-mode combinations, in the order ++, +−, −+, −−. */
export const FIVE_BAR_WORKING_MODES: readonly WorkingModes[] = [
  [1, 1],
  [1, -1],
  [-1, 1],
  [-1, -1],
];

/** All inverse solutions (θ1, θ2) for the working modes ++, +−, −+, −−, or [] when P is unreachable. */
export function fiveBarInverse(g: FiveBarGeometry, p: Vec2): [number, number][] {
  assertFiveBarGeometry(g);
  assertFinite(p.x, 'x');
  assertFinite(p.y, 'y');
  // Each chain's two angles once (not once per combination), in the order of FIVE_BAR_WORKING_MODES.
  const a1 = fiveBarA1();
  const a2 = fiveBarA2(g);
  // Both modes of a chain from one intersection; mode + is the side −1 elbow (see chainAngle), the same numbers.
  if (!intersect(a1.x, a1.y, g.L1, p.x, p.y, g.L2)) return [];
  const theta1Plus = direction(a1.x, a1.y, points[2] as number, points[3] as number);
  const theta1Minus = direction(a1.x, a1.y, points[0] as number, points[1] as number);
  if (!intersect(a2.x, a2.y, g.L4, p.x, p.y, g.L3)) return [];
  const theta2Plus = direction(a2.x, a2.y, points[2] as number, points[3] as number);
  const theta2Minus = direction(a2.x, a2.y, points[0] as number, points[1] as number);
  return [
    [theta1Plus, theta2Plus],
    [theta1Plus, theta2Minus],
    [theta1Minus, theta2Plus],
    [theta1Minus, theta2Minus],
  ];
}

/** Assembly mode of a posture: sign of cross(B2 − B1, P − B1). */
export function fiveBarAssemblyMode(g: FiveBarGeometry, theta1: number, theta2: number, p: Vec2): Sign {
  const b1 = fiveBarB1(g, theta1);
  return cross(sub(fiveBarB2(g, theta2), b1), sub(p, b1)) < 0 ? -1 : 1;
}

/** Working modes of a posture: sign of cross(Bi − Ai, P − Bi) for each chain. */
export function fiveBarWorkingModes(g: FiveBarGeometry, theta1: number, theta2: number, p: Vec2): WorkingModes {
  const a2 = fiveBarA2(g);
  const b1 = fiveBarB1(g, theta1);
  const b2 = fiveBarB2(g, theta2);
  const w1 = cross(b1, sub(p, b1));
  const w2 = cross(sub(b2, a2), sub(p, b2));
  return [w1 < 0 ? -1 : 1, w2 < 0 ? -1 : 1];
}

/**
 * cross(c, r) for a chain with crank c = B − A and distal bar r = P − B, from whichever of r and q = P − A is shorter:
 * c × r = c × q exactly (c × c = 0), and the shorter vector's products round less. Near a folded chain (P near A) q
 * is the shorter one, and c × r from r lost its leading digits to cancellation (κ off by 2e-9 on a design with bars of
 * 3 and 0.05, where issue 12 asks 1e-9).
 */
export function crankCross(cx: number, cy: number, rx: number, ry: number, qx: number, qy: number): number {
  return rx * rx + ry * ry <= qx * qx + qy * qy ? cx * ry - cy * rx : cx * qy - cy * qx;
}
