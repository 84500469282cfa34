// Velocity and force ellipses of a translation Jacobian J_t = N/det A, from N (rows of adj(A)·B) without dividing by det A until the end.
//
// With J_t = N/det A (N = the translation rows of adj(A)·B, finite everywhere):
//   velocity ellipse {J_t·θ̇ : |θ̇| ≤ 1}: semi-axes σ1(J_t) ≥ σ2(J_t) along the left singular vectors u1, u2;
//   force ellipse {F : |J_tᵀ·F| ≤ 1}: semi-axes 1/σ2(J_t) along u2 and 1/σ1(J_t) along u1 (the same axes, swapped).
// σ1(J_t) = σ1(N)/|det A| is the one that blows up at a type-2 singularity. σ2(J_t) = |n1 × n2|/(σ1(N)·|det A|), and
// the caller passes |n1 × n2|/|det A| worked out in closed form (it is a polynomial: det A divides n1 × n2 exactly),
// so σ2(J_t) stays finite and exact at det A = 0 and the force ellipse's 1/σ2 blows up only where J_t loses rank.
import { gramLargestEigenvalue, gramMajorAngle } from './singularValues';

/**
 * An ellipse centred at the gripper: semi-axes `major` ≥ `minor` ≥ 0, the major axis at `angle` (radians in
 * (−π/2, π/2], counter-clockwise from +x). `unbounded` is true exactly when `major` is Infinity (the ellipse is an
 * infinite strip of half-width `minor` along `angle`, or the whole plane when `minor` is Infinity too). Never NaN.
 */
export type GainEllipse = { major: number; minor: number; angle: number; unbounded: boolean };

/**
 * Units: the velocity ellipse's semi-axes are model lengths per radian (gripper speed per unit norm of the joint
 * rates); the force ellipse's are force units per unit of torque (length × force), i.e. 1/length.
 */
export type GainEllipses = { velocity: GainEllipse; force: GainEllipse };

const HALF_PI = Math.PI / 2;

/**
 * The two ellipses of J_t = N/detA from N's row Gram matrix [[p, q], [q, r]] (p = |n1|², r = |n2|², q = n1·n2),
 * `minorNorm` = |n1 × n2|/|det A| (finite, from the caller's closed form) and det A.
 * At det A = 0 the velocity ellipse is unbounded (also in the measure-zero case N = 0 there, where the limit
 * depends on the approach); where N = 0 with det A ≠ 0 the gripper cannot move and the force ellipse is the plane.
 */
export function gainEllipses(p: number, q: number, r: number, minorNorm: number, detA: number): GainEllipses {
  const sigmaN = Math.sqrt(gramLargestEigenvalue(p, q, r));
  const angle = gramMajorAngle(p, q, r);
  const velocityMajor = detA === 0 ? Infinity : sigmaN / Math.abs(detA);
  const velocityMinor = sigmaN > 0 ? Math.min(minorNorm / sigmaN, velocityMajor) : 0;
  const forceMajor = velocityMinor > 0 ? 1 / velocityMinor : Infinity;
  const forceMinor = velocityMajor > 0 ? 1 / velocityMajor : Infinity;
  return {
    velocity: { major: velocityMajor, minor: velocityMinor, angle, unbounded: velocityMajor === Infinity },
    force: {
      major: forceMajor,
      minor: forceMinor,
      angle: angle > 0 ? angle - HALF_PI : angle + HALF_PI,
      unbounded: forceMajor === Infinity,
    },
  };
}

/** n/d for the torques and gains: ±Infinity (the sign of n) instead of NaN or a meaningless sign when d = 0, and 0 for 0/0. */
export function ratioOrInfinity(n: number, d: number): number {
  if (d !== 0) return n / d;
  if (n === 0) return 0;
  return n > 0 ? Infinity : -Infinity;
}
