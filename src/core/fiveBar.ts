// Five-bar forward and inverse kinematics with branch labels (DESIGN.md §1–2, paper §3).
import { circleIntersection } from './circleIntersection';
import { angleOf, cross, polar, sub, type Vec2 } from './vec';
import { assertFinite, assertGeometry } from './validate';

export type FiveBarGeometry = { b: number; L1: number; L2: number; L3: number; L4: number };
/** +1 / −1: the sign of a branch's defining cross product (0 counts as +1). */
export type Sign = 1 | -1;
export type WorkingModes = readonly [Sign, Sign];

export const FIVE_BAR_LENGTHS = ['L1', 'L2', 'L3', 'L4'] as const;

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
  const plus = circleIntersection(b1, g.L2, b2, g.L3, 1);
  const minus = plus && circleIntersection(b1, g.L2, b2, g.L3, -1);
  return plus && minus ? [plus, minus] : [];
}

/**
 * One chain's inverse solution: the angle of the crank from its base `a` (length `crank`) to the elbow,
 * for the working mode w = sign of cross(B − A, P − B). Since cross(B − A, P − B) = −cross(P − A, B − A),
 * w is the opposite side in circleIntersection(A, crank, P, distal).
 */
export function chainAngle(a: Vec2, crank: number, p: Vec2, distal: number, workingMode: Sign): number | null {
  const elbow = circleIntersection(a, crank, p, distal, workingMode === 1 ? -1 : 1);
  return elbow ? angleOf(a, elbow) : null;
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
  const theta1Plus = chainAngle(a1, g.L1, p, g.L2, 1);
  if (theta1Plus === null) return [];
  const theta2Plus = chainAngle(a2, g.L4, p, g.L3, 1);
  if (theta2Plus === null) return [];
  const theta1Minus = chainAngle(a1, g.L1, p, g.L2, -1) ?? theta1Plus;
  const theta2Minus = chainAngle(a2, g.L4, p, g.L3, -1) ?? theta2Plus;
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
