// 3RRR condition number κ of diag(1, 1, L)·A⁻¹B, the velocity/force ellipses of G and the rotation-rate gain, from adj(A)·B (DESIGN.md §2–3, issue 12).
//
// Rows of A are ai = (wi.x, wi.y, cross(ρi, wi)) with wi = Vi − Di, ρi = Vi − G, and B = diag(bi), bi = cross(Di − Oi, wi)
// (threeRRRJacobian.ts). adj(A) has columns aj × ak ((i, j, k) cyclic), so adj(A)·B has columns ci = bi·(aj × ak):
// finite everywhere, J = A⁻¹B = adj(A)·B/det A. κ comes from M = diag(1, 1, L)·adj(A)·B by one-sided Jacobi; the
// platform's rotation rate is multiplied by the characteristic length L so κ is unchanged when the robot is scaled.
import { gainEllipses, type GainEllipses } from './gainEllipse';
import { jacobiSingularValues3 } from './singularValues';
import { assertAngles, assertPose, assertThreeRRRGeometry, platformRadius, threeRRRInternal, type Pose, type ThreeRRRGeometry } from './threeRRR';
import { assertPositiveLength } from './validate';
import type { Vec2 } from './vec';

/**
 * Layout of a posture's chain vectors, chain i at 6i: crank Di − Oi (x, y), distal bar wi = Vi − Di (x, y), platform
 * arm ρi = Vi − G (x, y). Filled by callers (from angles here, from inverse kinematics in the maps).
 */
export const CHAIN_VECTORS_LENGTH = 18;

/**
 * Layout written by threeRRRAdjugateColumns: [0, 9) the columns ci of adj(A)·B (stride 3, unscaled), [9] det A,
 * [10, 13) b1, b2, b3, [13, 16) the moment entries cross(ρi, wi) of A's rows.
 */
export const ADJUGATE_LENGTH = 16;

/** adj(A)·B, det A, B and A's moment column from the chain vectors (allocation-free). */
export function threeRRRAdjugateColumns(v: Float64Array, out: Float64Array): void {
  // Rows a_i = (x_i, y_i, z_i) of A and the diagonal b_i of B.
  const x0 = v[2] as number, y0 = v[3] as number, z0 = (v[4] as number) * y0 - (v[5] as number) * x0;
  const x1 = v[8] as number, y1 = v[9] as number, z1 = (v[10] as number) * y1 - (v[11] as number) * x1;
  const x2 = v[14] as number, y2 = v[15] as number, z2 = (v[16] as number) * y2 - (v[17] as number) * x2;
  const b0 = (v[0] as number) * y0 - (v[1] as number) * x0;
  const b1 = (v[6] as number) * y1 - (v[7] as number) * x1;
  const b2 = (v[12] as number) * y2 - (v[13] as number) * x2;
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
 * κ of diag(1, 1, L)·adj(A)·B from the layout threeRRRAdjugateColumns wrote: ≥ 1, Infinity exactly when det A or a
 * bi is 0 (or Jacobi finds σmin = 0). Shared by threeRRRConditionNumber and the dexterity map.
 */
export function threeRRRKappaOf(adj: Float64Array, length: number): number {
  if (adj[9] === 0 || adj[10] === 0 || adj[11] === 0 || adj[12] === 0) return Infinity;
  for (let k = 0; k < 9; k++) jacobiColumns[k] = k % 3 === 2 ? (adj[k] as number) * length : (adj[k] as number);
  jacobiSingularValues3(jacobiColumns, singular);
  const min = singular[2] as number;
  if (min === 0) return Infinity;
  const kappa = (singular[0] as number) / min;
  return kappa < 1 ? 1 : kappa;
}

/** Chain vectors of a posture given by its crank angles and pose (not validated). */
function loadChainVectors(g: ThreeRRRGeometry, theta: readonly [number, number, number], pose: Pose, v: Float64Array): void {
  const { D, E, F } = threeRRRInternal.elbows(g, theta[0], theta[1], theta[2]);
  const { A, B, C } = threeRRRInternal.vertices(pose.x, pose.y, Math.cos(pose.phi), Math.sin(pose.phi), platformRadius(g));
  const chains = [
    [0, 0, D, A],
    [g.Qx, 0, E, B],
    [g.Rx, g.Ry, F, C],
  ] as const;
  for (let i = 0; i < 3; i++) {
    const [ox, oy, d, vertex] = chains[i] as (typeof chains)[number];
    loadChainVector(v, i, ox, oy, d, vertex, pose);
  }
}

/**
 * Chain i's vectors into `v` (crank, distal bar, platform arm): base (ox, oy), elbow d, platform vertex. Shared with
 * the path measures (threeRRRPaths.ts), which must give the same numbers bit for bit.
 */
export function loadChainVector(v: Float64Array, i: number, ox: number, oy: number, d: Vec2, vertex: Vec2, pose: Pose): void {
  v[6 * i] = d.x - ox;
  v[6 * i + 1] = d.y - oy;
  v[6 * i + 2] = vertex.x - d.x;
  v[6 * i + 3] = vertex.y - d.y;
  v[6 * i + 4] = vertex.x - pose.x;
  v[6 * i + 5] = vertex.y - pose.y;
}

const chainVectors = new Float64Array(CHAIN_VECTORS_LENGTH);

/** Validated adj(A)·B layout of a posture, in a scratch array that the next call overwrites. */
export function threeRRRPostureAdjugate(g: ThreeRRRGeometry, theta: readonly [number, number, number], pose: Pose, out: Float64Array): Float64Array {
  assertThreeRRRGeometry(g);
  assertAngles(theta);
  assertPose(pose);
  loadChainVectors(g, theta, pose, chainVectors);
  threeRRRAdjugateColumns(chainVectors, out);
  return out;
}

const adjugate = new Float64Array(ADJUGATE_LENGTH);

/**
 * Condition number κ = σmax/σmin of diag(1, 1, L)·A⁻¹B at the posture (θ, pose), L = h/√3 by default: 1 at an
 * isotropic posture, Infinity exactly at a singularity (type 1, a chain stretched or folded; type 2, lines DA, EB,
 * FC concurrent or parallel). Scale-free: scaling every length and the position of G leaves it unchanged (with L
 * scaled alike). Throws a RangeError naming a non-finite input or a length ≤ 0 (`length` included).
 */
export function threeRRRConditionNumber(g: ThreeRRRGeometry, theta: readonly [number, number, number], pose: Pose, length?: number): number {
  threeRRRPostureAdjugate(g, theta, pose, adjugate);
  const L = length ?? platformRadius(g);
  assertPositiveLength(L, 'length');
  return threeRRRKappaOf(adjugate, L);
}

/** The ellipses of G plus the platform's rotation-rate gain. */
export type ThreeRRREllipses = GainEllipses & {
  /**
   * |third row of J|: the largest |φ̇| per unit norm of θ̇ (radians per radian), Infinity at a type-2 singularity
   * (det A = 0; also in the measure-zero case where the gained freedom is a pure translation, whose bounded limit is
   * not worked out).
   */
  rotationGain: number;
};

/**
 * Velocity ellipse {J_t·θ̇ : |θ̇| ≤ 1} and force ellipse {F : |J_tᵀ·F| ≤ 1} of G, J_t the first two rows of the
 * unscaled J = A⁻¹B (units and angles: GainEllipse), and the rotation-rate gain. The velocity ellipse is unbounded at
 * a type-2 singularity; the force ellipse where J_t loses rank: at a type-1 singularity of one chain only when that
 * chain's distal line passes through G (otherwise holding a pure force still takes torque), always when two chains
 * are stretched or folded. Never NaN.
 */
export function threeRRREllipses(g: ThreeRRRGeometry, theta: readonly [number, number, number], pose: Pose): ThreeRRREllipses {
  const m = threeRRRPostureAdjugate(g, theta, pose, adjugate);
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
