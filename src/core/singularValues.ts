// Singular values of the small matrices behind the condition numbers: 2×2 Gram closed forms and a one-sided Jacobi SVD for 3×3 (DESIGN.md §3).
//
// Why not the eigenvalues of MᵀM for 3×3: forming MᵀM squares κ, so σmin comes out with an absolute error of
// ~√ε·σmax and κ = 1e6 keeps only ~4 digits. One-sided Jacobi (Hestenes 1958; Demmel & Veselić 1992 for its
// accuracy) rotates the columns of M itself until they are orthogonal; the column norms are then the singular
// values, with σmin accurate to ~ε·σmax, i.e. κ to ~ε·κ relative.

/**
 * Largest eigenvalue of the symmetric 2×2 matrix [[p, q], [q, r]] with p, r ≥ 0 (a Gram matrix): the square of the
 * largest singular value of the matrix whose rows (or columns) gave p = |row1|², r = |row2|², q = row1·row2.
 * A sum of non-negative terms, so it keeps full relative accuracy (no cancellation).
 */
export function gramLargestEigenvalue(p: number, q: number, r: number): number {
  return 0.5 * (p + r) + Math.hypot(0.5 * (p - r), q);
}

/**
 * Direction, in (−π/2, π/2] counter-clockwise from +x, of the eigenvector of [[p, q], [q, r]] for its largest
 * eigenvalue: the major axis of the image ellipse of a matrix with rows of Gram matrix [[p, q], [q, r]]. 0 for a
 * multiple of the identity, where every direction is one.
 */
export function gramMajorAngle(p: number, q: number, r: number): number {
  const angle = 0.5 * Math.atan2(2 * q, p - r);
  // atan2 gives (−π, π], halved (−π/2, π/2]; −π/2 only from atan2(−0, negative): fold it to +π/2.
  return angle === -Math.PI / 2 ? Math.PI / 2 : angle;
}

/**
 * Largest eigenvalue of the symmetric positive semi-definite 3×3 matrix [[a, d, e], [d, b, f], [e, f, c]] (a Gram
 * matrix, so its largest eigenvalue is σmax² of the matrix that gave it, with no squaring of κ: only the smallest
 * eigenvalue suffers from that). Closed form (Smith 1961, the trigonometric solution of the characteristic cubic on
 * the shifted matrix): relative error ~ε, up to ~√ε where the two largest eigenvalues (nearly) coincide, since the
 * formula passes through acos near −1 there. Cheap and branch-light, for the dexterity maps; κ itself uses Jacobi.
 */
export function symmetricLargestEigenvalue3(a: number, b: number, c: number, d: number, e: number, f: number): number {
  const q = (a + b + c) / 3;
  const aa = a - q, bb = b - q, cc = c - q;
  const p2 = (aa * aa + bb * bb + cc * cc + 2 * (d * d + e * e + f * f)) / 6;
  if (!(p2 > 0)) return q;
  const p = Math.sqrt(p2);
  // det((G − q)/p)/2, clamped against rounding: cos of 3× the angle of the largest root.
  const half = (aa * (bb * cc - f * f) - d * (d * cc - f * e) + e * (d * f - bb * e)) / (2 * p2 * p);
  const r = half < -1 ? -1 : half > 1 ? 1 : half;
  return q + 2 * p * Math.cos(Math.acos(r) / 3);
}

/** Sweeps after which Jacobi stops regardless (3×3 converges quadratically: 3–4 sweeps in practice). */
const MAX_SWEEPS = 16;
/** Columns count as orthogonal when |ci·cj| ≤ TOLERANCE·|ci|·|cj| (compared squared, without a square root). */
const TOLERANCE = 1e-15;
const TOLERANCE_SQUARED = TOLERANCE * TOLERANCE;
/**
 * A sweep whose rotations all had |tan θ| below this leaves the columns orthogonal to ~SETTLED² ≤ 1e-16 (quadratic
 * convergence), which moves no singular value by more than ~1e-32 relative: the checking sweep after it is skipped.
 */
const SETTLED = 1e-8;

/**
 * Singular values of the 3×3 matrix whose columns are (m[0], m[1], m[2]), (m[3], m[4], m[5]), (m[6], m[7], m[8]),
 * by one-sided Jacobi. Overwrites m with orthogonal columns (M·V); writes σmax to out[0], σmid to out[1] and σmin
 * to out[2]. Allocation-free. A zero column stays exactly zero (it is never rotated), so a matrix with a zero
 * column gets σmin = 0 exactly.
 */
export function jacobiSingularValues3(m: Float64Array, out: Float64Array): void {
  for (let sweep = 0; sweep < MAX_SWEEPS; sweep++) {
    const largest = Math.max(rotatePair(m, 0, 3), rotatePair(m, 0, 6), rotatePair(m, 3, 6));
    if (largest < SETTLED) break;
  }
  const s0 = columnNorm(m, 0);
  const s1 = columnNorm(m, 3);
  const s2 = columnNorm(m, 6);
  // Sort three numbers descending without an array.
  const hi = Math.max(s0, s1, s2);
  const lo = Math.min(s0, s1, s2);
  out[0] = hi;
  out[1] = s0 + s1 + s2 - hi - lo;
  out[2] = lo;
}

function columnNorm(m: Float64Array, i: number): number {
  const x = m[i] as number, y = m[i + 1] as number, z = m[i + 2] as number;
  return Math.sqrt(x * x + y * y + z * z);
}

/**
 * One Jacobi rotation making the columns starting at i and j orthogonal; returns |tan θ| of the rotation, 0 when
 * they already were orthogonal (to TOLERANCE). The rotation (Demmel & Veselić) picks the smaller angle, so it converges.
 */
function rotatePair(m: Float64Array, i: number, j: number): number {
  const xi = m[i] as number, yi = m[i + 1] as number, zi = m[i + 2] as number;
  const xj = m[j] as number, yj = m[j + 1] as number, zj = m[j + 2] as number;
  const alpha = xi * xi + yi * yi + zi * zi;
  const beta = xj * xj + yj * yj + zj * zj;
  const gamma = xi * xj + yi * yj + zi * zj;
  if (!(gamma * gamma > TOLERANCE_SQUARED * alpha * beta)) return 0;
  const zeta = (beta - alpha) / (2 * gamma);
  // zeta² may overflow for nearly orthogonal columns of very different sizes; then t = 0 and nothing turns.
  const t = (zeta >= 0 ? 1 : -1) / (Math.abs(zeta) + Math.sqrt(1 + zeta * zeta));
  const c = 1 / Math.sqrt(1 + t * t);
  const s = c * t;
  m[i] = c * xi - s * xj;
  m[i + 1] = c * yi - s * yj;
  m[i + 2] = c * zi - s * zj;
  m[j] = s * xi + c * xj;
  m[j + 1] = s * yi + c * yj;
  m[j + 2] = s * zi + c * zj;
  return Math.abs(t);
}
