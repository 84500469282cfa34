// 3RRR forward kinematics: with θ fixed the elbows D, E, F are fixed and the platform hangs on three distal bars, the three-legs-to-a-triangle problem (legsTriangleForward.ts) with base D, E, F, legs b1, b2, b3 and an equilateral triangle ABC of side h.
//
// This file only states the 3RRR as that problem: V1 = A, V2 = B, V3 = C, so B − A = h·e(φ) and C − A = h·e(φ + π/3)
// (β = 60°), and the reported point is G = A + r·e(φ + π/6) with r = h/√3. The kernel's arithmetic on these values is
// the one this solver always did, so results are unchanged bit for bit.
import {
  FORWARD_FIELDS,
  FORWARD_STRIDE,
  LOOP_TOLERANCE,
  legsTriangle,
  legsTriangleInto,
  legsTriangleRoots,
  legsTriangleSextic,
  legsTriangleSolve,
  type ForwardRoot,
} from '../legsTriangleForward';
import { assertAngles, assertThreeRRRGeometry, type ThreeRRRGeometry } from './threeRRR';

export { FORWARD_FIELDS, FORWARD_STRIDE };
export type { ForwardRoot };

const COS_30 = Math.sqrt(3) / 2;
const INV_SQRT3 = 1 / Math.sqrt(3);
// A module-local handle on the problem record: one namespace lookup at load instead of one per field written where
// imports are compiled to namespace property reads (test runners, dev servers); a bundler makes it a plain reference.
const problem = legsTriangle;

/** Writes the kernel's problem from the geometry and the elbows D, E, F (relative to D, as the kernel works). */
function setProblem(g: ThreeRRRGeometry, t1: number, t2: number, t3: number): void {
  const dx = g.a1 * Math.cos(t1);
  const dy = g.a1 * Math.sin(t1);
  problem.dx = dx;
  problem.dy = dy;
  problem.ux = g.Qx + g.a2 * Math.cos(t2) - dx;
  problem.uy = g.a2 * Math.sin(t2) - dy;
  problem.vx = g.Rx + g.a3 * Math.cos(t3) - dx;
  problem.vy = g.Ry + g.a3 * Math.sin(t3) - dy;
  problem.b1 = g.b1;
  problem.b2 = g.b2;
  problem.b3 = g.b3;
  problem.s = g.h;
  problem.t = g.h;
  // C − A = h·e(φ + π/3), e(π/3) = (1/2, √3/2); G − A = r·e(φ + π/6) = r·(cos 30°·e(φ) + sin 30°·e(φ + π/2)).
  problem.cb = 0.5;
  problem.sb = COS_30;
  problem.r = g.h * INV_SQRT3;
  problem.rc = COS_30;
  problem.rs = 0.5;
  problem.tol = LOOP_TOLERANCE * Math.max(1, g.h, g.b1, g.b2, g.b3, g.a1, g.a2, g.a3);
}

/**
 * Raw forward kinematics, allocation-free: writes the six roots (sorted: real by φ, then complex) into `out`
 * (length ≥ 36, stride FORWARD_STRIDE, fields FORWARD_FIELDS) and returns 6, or 0 when the problem is degenerate
 * (the sextic vanishes identically: a continuum of assemblies, e.g. D = E = F with all bi = h/√3). Inputs are not
 * validated here; threeRRRForward does that.
 */
export function threeRRRForwardInto(g: ThreeRRRGeometry, theta1: number, theta2: number, theta3: number, out: Float64Array): number {
  setProblem(g, theta1, theta2, theta3);
  if (!legsTriangleSolve()) return 0;
  legsTriangleInto(out);
  return 6;
}

/**
 * All six roots of the forward sextic, with multiplicity, φ = π included: real assemblies first (sorted by φ), then the
 * complex roots (sorted by Re φ, Im φ). A root is `real` when its pose closes all three loops to 1e-9·max(1, longest
 * length); a real root has im = 0 and its exact pose. A complex root's pose holds the real parts of the complex
 * assembly (x, y from the complex Cramer solution, φ = Re φ). Returns [] only for a degenerate problem whose sextic
 * vanishes identically (a continuum of assemblies); never NaN.
 */
export function threeRRRForward(g: ThreeRRRGeometry, theta: readonly [number, number, number]): ForwardRoot[] {
  assertThreeRRRGeometry(g);
  assertAngles(theta);
  setProblem(g, theta[0], theta[1], theta[2]);
  if (!legsTriangleSolve()) return [];
  return legsTriangleRoots();
}

/**
 * The sextic itself, for inspection and tests: ascending coefficients in t = tan((φ − φ0)/2) at the given offset,
 * and the remainder of the exact division of the octic by 1 + t² relative to the size of its terms (~1e-16).
 */
export function threeRRRSextic(
  g: ThreeRRRGeometry,
  theta: readonly [number, number, number],
  phi0 = 0,
): { coefficients: number[]; remainder: number } {
  assertThreeRRRGeometry(g);
  assertAngles(theta);
  setProblem(g, theta[0], theta[1], theta[2]);
  return legsTriangleSextic(phi0);
}
