// 3RRR condition number κ of diag(1, 1, L)·A⁻¹B, the velocity/force ellipses of G and the rotation-rate gain, from adj(A)·B (DESIGN.md §2–3, issue 12).
//
// Rows of A are ai = (wi.x, wi.y, cross(ρi, wi)) with wi = Vi − Di, ρi = Vi − G, and B = diag(bi), bi = cross(Di − Oi, wi)
// (threeRRRJacobian.ts). adj(A) has columns aj × ak ((i, j, k) cyclic), so adj(A)·B has columns ci = bi·(aj × ak):
// finite everywhere, J = A⁻¹B = adj(A)·B/det A. κ comes from M = diag(1, 1, L)·adj(A)·B by one-sided Jacobi; the
// platform's rotation rate is multiplied by the characteristic length L so κ is unchanged when the robot is scaled.
// The 3×3 work itself is shared with the 3-RPR (planarJacobian3.ts); this file states the 3RRR's rows and B.
import { ADJUGATE_LENGTH, adjugateOfRows, ellipsesOfAdjugate, kappaOfAdjugate, type PlatformEllipses } from '../planarJacobian3';
import { assertAngles, assertPose, assertThreeRRRGeometry, platformRadius, threeRRRInternal, type Pose, type ThreeRRRGeometry } from './threeRRR';
import { assertPositiveLength } from '../validate';
import type { Vec2 } from '../vec';

/**
 * Layout of a posture's chain vectors, chain i at 6i: crank Di − Oi (x, y), distal bar wi = Vi − Di (x, y), platform
 * arm ρi = Vi − G (x, y). Filled by callers (from angles here, from inverse kinematics in the maps).
 */
export const CHAIN_VECTORS_LENGTH = 18;

/**
 * Layout written by threeRRRAdjugateColumns (planarJacobian3.ts): [0, 9) the columns ci of adj(A)·B (stride 3,
 * unscaled), [9] det A, [10, 13) b1, b2, b3, [13, 16) the moment entries cross(ρi, wi) of A's rows.
 */
export { ADJUGATE_LENGTH };

/** adj(A)·B, det A, B and A's moment column from the chain vectors (allocation-free). */
export function threeRRRAdjugateColumns(v: Float64Array, out: Float64Array): void {
  // Rows a_i = (x_i, y_i, z_i) of A and the diagonal b_i of B.
  const x0 = v[2] as number, y0 = v[3] as number, z0 = (v[4] as number) * y0 - (v[5] as number) * x0;
  const x1 = v[8] as number, y1 = v[9] as number, z1 = (v[10] as number) * y1 - (v[11] as number) * x1;
  const x2 = v[14] as number, y2 = v[15] as number, z2 = (v[16] as number) * y2 - (v[17] as number) * x2;
  const b0 = (v[0] as number) * y0 - (v[1] as number) * x0;
  const b1 = (v[6] as number) * y1 - (v[7] as number) * x1;
  const b2 = (v[12] as number) * y2 - (v[13] as number) * x2;
  adjugateOfRows(out, x0, y0, z0, b0, x1, y1, z1, b1, x2, y2, z2, b2);
}

/**
 * κ of diag(1, 1, L)·adj(A)·B from the layout threeRRRAdjugateColumns wrote: ≥ 1, Infinity exactly when det A or a
 * bi is 0 (or Jacobi finds σmin = 0). Shared by threeRRRConditionNumber and the dexterity map.
 */
export function threeRRRKappaOf(adj: Float64Array, length: number): number {
  return kappaOfAdjugate(adj, length);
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

/** The ellipses of G plus the platform's rotation-rate gain (PlatformEllipses: rotationGain is |third row of J| in radians per radian). */
export type ThreeRRREllipses = PlatformEllipses;

/**
 * Velocity ellipse {J_t·θ̇ : |θ̇| ≤ 1} and force ellipse {F : |J_tᵀ·F| ≤ 1} of G, J_t the first two rows of the
 * unscaled J = A⁻¹B (units and angles: GainEllipse), and the rotation-rate gain. The velocity ellipse is unbounded at
 * a type-2 singularity; the force ellipse where J_t loses rank: at a type-1 singularity of one chain only when that
 * chain's distal line passes through G (otherwise holding a pure force still takes torque), always when two chains
 * are stretched or folded. Never NaN.
 */
export function threeRRREllipses(g: ThreeRRRGeometry, theta: readonly [number, number, number], pose: Pose): ThreeRRREllipses {
  return ellipsesOfAdjugate(threeRRRPostureAdjugate(g, theta, pose, adjugate));
}
