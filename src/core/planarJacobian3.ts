// The velocity Jacobian A·ẋ = B·q̇ of a planar 3-dof parallel robot (ẋ = (ẋ, ẏ, φ̇), B diagonal) as adj(A)·B: κ, 1/κ, the ellipses and the statics, shared by the 3RRR and the 3-RPR (DESIGN.md §2–3, issue 12).
//
// Each robot states its rows ai = (ai.x, ai.y, ai.z) of A and the diagonal bi of B; everything below works on the
// layout adjugateOfRows writes. adj(A) has columns aj × ak ((i, j, k) cyclic), so adj(A)·B has columns ci = bi·(aj × ak):
// finite everywhere, J = A⁻¹B = adj(A)·B/det A. κ comes from M = diag(1, 1, L)·adj(A)·B by one-sided Jacobi; the
// rotation rate is multiplied by the characteristic length L so κ is unchanged when the robot is scaled.
import { gainEllipses, ratioOrInfinity, type GainEllipses } from './gainEllipse';
import { jacobiSingularValues3, symmetricLargestEigenvalue3 } from './singularValues';

/** A 3×3 matrix as three rows. */
export type Matrix3 = [[number, number, number], [number, number, number], [number, number, number]];

/**
 * Layout written by adjugateOfRows: [0, 9) the columns ci of adj(A)·B (stride 3, unscaled), [9] det A, [10, 13) the
 * diagonal b1, b2, b3 of B, [13, 16) the moment entries ai.z of A's rows.
 */
export const ADJUGATE_LENGTH = 16;

/** adj(A)·B, det A, B and A's moment column from A's rows (xi, yi, zi) and B's diagonal bi (allocation-free). */
export function adjugateOfRows(
  out: Float64Array,
  x0: number,
  y0: number,
  z0: number,
  b0: number,
  x1: number,
  y1: number,
  z1: number,
  b1: number,
  x2: number,
  y2: number,
  z2: number,
  b2: number,
): void {
  // a1 × a2, a2 × a0, a0 × a1: the columns of adj(A).
  const px = y1 * z2 - z1 * y2, py = z1 * x2 - x1 * z2, pz = x1 * y2 - y1 * x2;
  const qx = y2 * z0 - z2 * y0, qy = z2 * x0 - x2 * z0, qz = x2 * y0 - y2 * x0;
  const rx = y0 * z1 - z0 * y1, ry = z0 * x1 - x0 * z1, rz = x0 * y1 - y0 * x1;
  out[0] = b0 * px;
  out[1] = b0 * py;
  out[2] = b0 * pz;
  out[3] = b1 * qx;
  out[4] = b1 * qy;
  out[5] = b1 * qz;
  out[6] = b2 * rx;
  out[7] = b2 * ry;
  out[8] = b2 * rz;
  out[9] = x0 * px + y0 * py + z0 * pz;
  out[10] = b0;
  out[11] = b1;
  out[12] = b2;
  out[13] = z0;
  out[14] = z1;
  out[15] = z2;
}

const jacobiColumns = new Float64Array(9);
const singular = new Float64Array(3);

/**
 * κ of diag(1, 1, L)·adj(A)·B from the layout adjugateOfRows wrote: ≥ 1, Infinity exactly when det A or a bi is 0
 * (or Jacobi finds σmin = 0).
 */
export function kappaOfAdjugate(adj: Float64Array, length: number): number {
  if (adj[9] === 0 || adj[10] === 0 || adj[11] === 0 || adj[12] === 0) return Infinity;
  for (let k = 0; k < 9; k++) jacobiColumns[k] = k % 3 === 2 ? (adj[k] as number) * length : (adj[k] as number);
  jacobiSingularValues3(jacobiColumns, singular);
  const min = singular[2] as number;
  if (min === 0) return Infinity;
  const kappa = (singular[0] as number) / min;
  return kappa < 1 ? 1 : kappa;
}

const largestEigenvalue = symmetricLargestEigenvalue3;

/**
 * 1/κ of diag(1, 1, L)·A⁻¹B from the layout adjugateOfRows wrote and the translation entries (xi, yi) of A's rows,
 * for the dexterity maps: 0 exactly where kappaOfAdjugate is Infinity (det A or a bi is 0). Computed as
 * |det A|/(σmax(M)·σmax(N)) with M = diag(1, 1, L)·adj(A)·B and N = B⁻¹·A·diag(1, 1, 1/L) = det A·M⁻¹: two largest
 * singular values, each the largest eigenvalue of a 3×3 Gram matrix in closed form. Only smallest eigenvalues of Gram
 * matrices lose digits (κ²), so this keeps ~1e-8 relative or better at 2.5× less cost than Jacobi.
 */
export function inverseKappaOfAdjugate(adj: Float64Array, rx0: number, ry0: number, rx1: number, ry1: number, rx2: number, ry2: number, L: number): number {
  const detA = adj[9] as number, b0 = adj[10] as number, b1 = adj[11] as number, b2 = adj[12] as number;
  if (detA === 0 || b0 === 0 || b1 === 0 || b2 === 0) return 0;
  // Columns of M: the columns of adj(A)·B with their rotation row scaled by L.
  const m0 = adj[0] as number, m1 = adj[1] as number, m2 = (adj[2] as number) * L;
  const m3 = adj[3] as number, m4 = adj[4] as number, m5 = (adj[5] as number) * L;
  const m6 = adj[6] as number, m7 = adj[7] as number, m8 = (adj[8] as number) * L;
  const sigmaM = Math.sqrt(
    largestEigenvalue(
      m0 * m0 + m1 * m1 + m2 * m2,
      m3 * m3 + m4 * m4 + m5 * m5,
      m6 * m6 + m7 * m7 + m8 * m8,
      m0 * m3 + m1 * m4 + m2 * m5,
      m0 * m6 + m1 * m7 + m2 * m8,
      m3 * m6 + m4 * m7 + m5 * m8,
    ),
  );
  // Rows of N: row i of A over bi, the moment entry also over L.
  const x0 = rx0 / b0, y0 = ry0 / b0, z0 = (adj[13] as number) / (b0 * L);
  const x1 = rx1 / b1, y1 = ry1 / b1, z1 = (adj[14] as number) / (b1 * L);
  const x2 = rx2 / b2, y2 = ry2 / b2, z2 = (adj[15] as number) / (b2 * L);
  const sigmaN = Math.sqrt(
    largestEigenvalue(
      x0 * x0 + y0 * y0 + z0 * z0,
      x1 * x1 + y1 * y1 + z1 * z1,
      x2 * x2 + y2 * y2 + z2 * z2,
      x0 * x1 + y0 * y1 + z0 * z1,
      x0 * x2 + y0 * y2 + z0 * z2,
      x1 * x2 + y1 * y2 + z1 * z2,
    ),
  );
  // σmin(M) = 1/σmax(M⁻¹) = |det A|/σmax(N); 1/κ ≤ 1 up to rounding.
  const value = Math.abs(detA) / (sigmaM * sigmaN);
  return value > 1 ? 1 : value;
}

/** The ellipses of the platform's reference point plus the platform's rotation-rate gain. */
export type PlatformEllipses = GainEllipses & {
  /**
   * |third row of J|: the largest |φ̇| per unit norm of q̇, Infinity at a type-2 singularity (det A = 0; also in the
   * measure-zero case where the gained freedom is a pure translation, whose bounded limit is not worked out).
   */
  rotationGain: number;
};

/**
 * Velocity ellipse {J_t·q̇ : |q̇| ≤ 1} and force ellipse {F : |J_tᵀ·F| ≤ 1} of the reference point, J_t the first two
 * rows of the unscaled J = A⁻¹B, and the rotation-rate gain, from the layout adjugateOfRows wrote. Never NaN.
 */
export function ellipsesOfAdjugate(m: Float64Array): PlatformEllipses {
  const c0x = m[0] as number, c0y = m[1] as number, c0z = m[2] as number;
  const c1x = m[3] as number, c1y = m[4] as number, c1z = m[5] as number;
  const c2x = m[6] as number, c2y = m[7] as number, c2z = m[8] as number;
  const detA = m[9] as number;
  const b0 = m[10] as number, b1 = m[11] as number, b2 = m[12] as number;
  // n1 × n2 (rows 1, 2 of adj(A)·B) = det A·(z0·b1·b2, z1·b0·b2, z2·b0·b1): det A divides it, so its norm over |det A|
  // is this polynomial, finite at det A = 0 (rows of adj A are det A·rows of A⁻¹, and ρ1 × ρ2 = column 3 of A/det A).
  const minorNorm = Math.hypot((m[13] as number) * b1 * b2, (m[14] as number) * b0 * b2, (m[15] as number) * b0 * b1);
  const ellipses = gainEllipses(
    c0x * c0x + c1x * c1x + c2x * c2x,
    c0x * c0y + c1x * c1y + c2x * c2y,
    c0y * c0y + c1y * c1y + c2y * c2y,
    minorNorm,
    detA,
  );
  const rotationGain = detA === 0 ? Infinity : Math.hypot(c0z, c1z, c2z) / Math.abs(detA);
  return { velocity: ellipses.velocity, force: ellipses.force, rotationGain };
}

/**
 * The joint efforts e = −Jᵀ·(Fx, Fy, M) that hold a wrench on the platform, from the layout adjugateOfRows wrote:
 * ei = −ci·w/det A (virtual work: e·δq + F·δp + M·δφ = 0 with (δp, δφ) = J·δq). ±Infinity for a component the
 * platform cannot carry at det A = 0, 0 for 0/0; never NaN.
 */
export function jointEffortsOfAdjugate(m: Float64Array, Fx: number, Fy: number, M: number): [number, number, number] {
  const detA = m[9] as number;
  const effort = (k: number): number => ratioOrInfinity(-((m[k] as number) * Fx + (m[k + 1] as number) * Fy + (m[k + 2] as number) * M), detA);
  return [effort(0), effort(3), effort(6)];
}
