// Five-bar condition number κ and velocity/force ellipses at P, from M = adj(A)·B (DESIGN.md §2–3, issue 12).
//
// A·Ṗ = B·θ̇ with rows of A = (P − Bi)ᵀ and B = diag(bii), bii = cross(Bi − Ai, P − Bi) (fiveBarJacobian.ts), so
// J = A⁻¹B = M/det A with M = adj(A)·B = [[r2y·b11, −r1y·b22], [−r2x·b11, r1x·b22]] (ri = P − Bi). M is finite
// everywhere and has J's singular values times 1/|det A|, so the same κ; det M = det A·b11·b22 is a product of
// factors each computed directly, so σmin = |det M|/σmax keeps its relative accuracy near either singularity and is
// exactly 0 when one factor is (type 2: det A = 0; type 1: b11 or b22 = 0).
import { assertFiveBarGeometry, crankCross, fiveBarB1, fiveBarB2, type FiveBarGeometry } from './fiveBar';
import { gainEllipses, type GainEllipses } from '../gainEllipse';
import { gramLargestEigenvalue } from '../singularValues';
import { assertFinite } from '../validate';
import type { Vec2 } from '../vec';

/**
 * κ = σmax/σmin of J from ri = P − Bi, the crank vectors ci = Bi − Ai and qi = P − Ai: ≥ 1, Infinity exactly when
 * det A, b11 or b22 is 0. The kernel shared by fiveBarConditionNumber and the dexterity maps (plain numbers: no
 * allocation). qi only sharpens bii (see crankCross).
 */
export function fiveBarKappaOf(
  r1x: number, r1y: number, r2x: number, r2y: number,
  c1x: number, c1y: number, c2x: number, c2y: number,
  q1x: number, q1y: number, q2x: number, q2y: number,
): number {
  const b11 = crankCross(c1x, c1y, r1x, r1y, q1x, q1y);
  const b22 = crankCross(c2x, c2y, r2x, r2y, q2x, q2y);
  const detM = (r1x * r2y - r1y * r2x) * b11 * b22;
  if (detM === 0) return Infinity;
  // Gram matrix of M's columns b11·(r2y, −r2x) and b22·(−r1y, r1x): MᵀM, the same eigenvalues as MMᵀ.
  const p = b11 * b11 * (r2x * r2x + r2y * r2y);
  const r = b22 * b22 * (r1x * r1x + r1y * r1y);
  const q = -b11 * b22 * (r1x * r2x + r1y * r2y);
  // κ = σmax/σmin = σmax²/(σmax·σmin) = λmax/|det M|; rounding can put an isotropic posture a hair below 1.
  const kappa = gramLargestEigenvalue(p, q, r) / Math.abs(detM);
  return kappa < 1 ? 1 : kappa;
}

function assertPosture(g: FiveBarGeometry, theta1: number, theta2: number, p: Vec2): void {
  assertFiveBarGeometry(g);
  assertFinite(theta1, 'theta1');
  assertFinite(theta2, 'theta2');
  assertFinite(p.x, 'x');
  assertFinite(p.y, 'y');
}

/**
 * Condition number κ = σmax/σmin of J = A⁻¹B at the posture (θ1, θ2, P): 1 at an isotropic posture, growing toward
 * the singularities, Infinity exactly at one (σmin = 0: type 1, a chain stretched or folded, or type 2, B1P ∥ B2P).
 * P should close both loops; the formula is evaluated as given otherwise. Throws a RangeError naming a non-finite
 * input or a length ≤ 0.
 */
export function fiveBarConditionNumber(g: FiveBarGeometry, theta1: number, theta2: number, p: Vec2): number {
  assertPosture(g, theta1, theta2, p);
  const b1 = fiveBarB1(g, theta1);
  const b2 = fiveBarB2(g, theta2);
  return fiveBarKappaOf(p.x - b1.x, p.y - b1.y, p.x - b2.x, p.y - b2.y, b1.x, b1.y, b2.x - g.b, b2.y, p.x, p.y, p.x - g.b, p.y);
}

/** The terms of a posture that the ellipses and torques use: ri = P − Bi, bii, det A. */
export type FiveBarPostureTerms = { r1x: number; r1y: number; r2x: number; r2y: number; b11: number; b22: number; detA: number };

/** Validated posture terms (one small record: the per-frame functions share it). */
export function fiveBarPostureTerms(g: FiveBarGeometry, theta1: number, theta2: number, p: Vec2): FiveBarPostureTerms {
  assertPosture(g, theta1, theta2, p);
  const b1 = fiveBarB1(g, theta1);
  const b2 = fiveBarB2(g, theta2);
  const r1x = p.x - b1.x, r1y = p.y - b1.y;
  const r2x = p.x - b2.x, r2y = p.y - b2.y;
  return {
    r1x,
    r1y,
    r2x,
    r2y,
    b11: crankCross(b1.x, b1.y, r1x, r1y, p.x, p.y),
    b22: crankCross(b2.x - g.b, b2.y, r2x, r2y, p.x - g.b, p.y),
    detA: r1x * r2y - r1y * r2x,
  };
}

/**
 * Velocity ellipse {J·θ̇ : |θ̇| ≤ 1} and force ellipse {F : |Jᵀ·F| ≤ 1} of P, J = A⁻¹B unscaled (see GainEllipse and
 * GainEllipses for units and angles). The velocity ellipse is unbounded at a type-2 singularity (det A = 0), the
 * force ellipse at a type-1 singularity (b11 or b22 = 0: J loses rank, a force along the stretched chain needs no
 * torque). Finite-or-Infinity, never NaN.
 */
export function fiveBarEllipses(g: FiveBarGeometry, theta1: number, theta2: number, p: Vec2): GainEllipses {
  const { r1x, r1y, r2x, r2y, b11, b22, detA } = fiveBarPostureTerms(g, theta1, theta2, p);
  // Rows of M: (r2y·b11, −r1y·b22) and (−r2x·b11, r1x·b22); |m1 × m2| = |det M| = |det A·b11·b22|.
  const m11 = r2y * b11, m12 = -r1y * b22, m21 = -r2x * b11, m22 = r1x * b22;
  return gainEllipses(m11 * m11 + m12 * m12, m11 * m21 + m12 * m22, m21 * m21 + m22 * m22, Math.abs(b11 * b22), detA);
}
