// 3-RPR velocity Jacobian ρ̇ = A·(ẋ, ẏ, φ̇) (twist at B1), its type-2 measure, κ, the ellipses of B1 and the leg forces that hold a load, on the shared 3×3 layout (planarJacobian3.ts).
//
// Leg i is ρi = |Bi − Ai|; differentiating, with the unit leg direction ui = (Bi − Ai)/ρi and vBi = vB1 + φ̇·k × (Bi − B1):
//   ρ̇i = ui·vBi = ui.x·ẋ + ui.y·ẏ + cross(Bi − B1, ui)·φ̇,
// so row i of A is (ui, cross(Bi − B1, ui)) and B = I: J = A⁻¹ maps ρ̇ to (ẋ, ẏ, φ̇). det A = 0 exactly when the three
// leg lines meet in one point or are parallel (type 2: the platform gains a freedom). The only kinematic type-1 of a
// prismatic leg is ρi = 0 (Bi on Ai), where ui and so row i are undefined; the stroke ends rmin, rmax are range
// limits of the actuators, not singularities.
import type { Pose } from '../legsTriangleForward';
import { ADJUGATE_LENGTH, adjugateOfRows, ellipsesOfAdjugate, jointEffortsOfAdjugate, kappaOfAdjugate, type Matrix3, type PlatformEllipses } from '../planarJacobian3';
import { assertFinite, assertPositiveLength } from '../validate';
import { assertLengths, assertThreeRPRGeometry, assertThreeRPRPose, threeRPRShape, type ThreeRPRGeometry } from './threeRPR';

/** Rows (ui.x, ui.y, cross(Bi − B1, ui)) of A, row i at 3i, and the leg lengths |Bi − Ai| of the pose at 9 + i. */
export const THREE_RPR_ROWS_LENGTH = 12;

/**
 * A's rows of the pose into `out` (THREE_RPR_ROWS_LENGTH): unit leg directions and their moments about B1, and the
 * legs' lengths. A leg of length 0 has the zero row (its direction is undefined): then det A = 0 and κ = Infinity.
 * Not validated; the platform's arms d1·e(φ), d3·e(φ + β) from (cos β, sin β) = (cb, sb).
 */
export function threeRPRRowsInto(g: ThreeRPRGeometry, cb: number, sb: number, x: number, y: number, phi: number, out: Float64Array): void {
  const c = Math.cos(phi), s = Math.sin(phi);
  // Arms Bi − B1.
  const a2x = g.d1 * c, a2y = g.d1 * s;
  const a3x = g.d3 * (c * cb - s * sb), a3y = g.d3 * (s * cb + c * sb);
  const legs = [x, y, x + a2x - g.A2x, y + a2y, x + a3x - g.A3x, y + a3y - g.A3y];
  const arms = [0, 0, a2x, a2y, a3x, a3y];
  for (let i = 0; i < 3; i++) {
    const wx = legs[2 * i] as number, wy = legs[2 * i + 1] as number;
    const n = Math.hypot(wx, wy);
    const ux = n > 0 ? wx / n : 0, uy = n > 0 ? wy / n : 0;
    out[3 * i] = ux;
    out[3 * i + 1] = uy;
    out[3 * i + 2] = (arms[2 * i] as number) * uy - (arms[2 * i + 1] as number) * ux;
    out[9 + i] = n;
  }
}

const rows = new Float64Array(THREE_RPR_ROWS_LENGTH);
const adjugate = new Float64Array(ADJUGATE_LENGTH);
const scratchRows = new Float64Array(THREE_RPR_ROWS_LENGTH);

/**
 * type2 of threeRPRJacobians (det A with unit leg directions over L) at B1 = (x, y), φ, allocation-free and not
 * validated: the platform's angle at B1 as (cb, sb) and L given, for the root followers that evaluate it every step.
 */
export function threeRPRType2At(g: ThreeRPRGeometry, cb: number, sb: number, L: number, x: number, y: number, phi: number): number {
  const r = scratchRows;
  threeRPRRowsInto(g, cb, sb, x, y, phi, r);
  const a = r[0] as number, b = r[1] as number, c = r[2] as number;
  const d = r[3] as number, e = r[4] as number, f = r[5] as number;
  const gx = r[6] as number, h = r[7] as number, i = r[8] as number;
  return (a * (e * i - f * h) - b * (d * i - f * gx) + c * (d * h - e * gx)) / L;
}

/** Validated rows of a posture (ρ checked as lengths; the pose sets the directions), into the module's scratch. */
function postureRows(g: ThreeRPRGeometry, rho: readonly [number, number, number], pose: Pose): void {
  assertThreeRPRGeometry(g);
  assertLengths(rho);
  assertThreeRPRPose(pose);
  const shape = threeRPRShape(g);
  threeRPRRowsInto(g, shape.at1.x, shape.at1.y, pose.x, pose.y, pose.phi, rows);
}

/** adj(A)·B (B = I) of the rows in `r` into `out`: the layout of planarJacobian3. */
export function threeRPRAdjugateOfRows(r: Float64Array, out: Float64Array): void {
  adjugateOfRows(out, r[0] as number, r[1] as number, r[2] as number, 1, r[3] as number, r[4] as number, r[5] as number, 1, r[6] as number, r[7] as number, r[8] as number, 1);
}

/**
 * Jacobian of a posture: A with unit leg directions (J = A⁻¹, B = I), `detA` (a length, from the moments), `type2` =
 * det A over L (L the circumradius): the determinant of the rows (ui, cross(Bi − B1, ui)/L), scale-free, 0 exactly
 * where the leg lines concur or are parallel; `type1[i]` = ρi/L, 0 only when leg i has length 0 (its only kinematic
 * singularity, never a sign change). The directions come from the pose; `rho` is checked but not used.
 */
export function threeRPRJacobians(g: ThreeRPRGeometry, rho: readonly [number, number, number], pose: Pose): { A: Matrix3; detA: number; type2: number; type1: [number, number, number] } {
  postureRows(g, rho, pose);
  const L = threeRPRShape(g).circumradius;
  const A: Matrix3 = [
    [rows[0] as number, rows[1] as number, rows[2] as number],
    [rows[3] as number, rows[4] as number, rows[5] as number],
    [rows[6] as number, rows[7] as number, rows[8] as number],
  ];
  threeRPRAdjugateOfRows(rows, adjugate);
  const detA = adjugate[9] as number;
  return { A, detA, type2: detA / L, type1: [(rows[9] as number) / L, (rows[10] as number) / L, (rows[11] as number) / L] };
}

/**
 * Condition number κ = σmax/σmin of diag(1, 1, L)·J, J = A⁻¹ mapping ρ̇ to (ẋ, ẏ, φ̇) at B1, L = the platform's
 * circumradius by default: Infinity exactly at a type-2 singularity (det A = 0) or with a leg of length 0. Scale-free.
 * RangeError naming a bad geometry field, a non-finite or negative ρ, a non-finite pose or a length ≤ 0.
 */
export function threeRPRConditionNumber(g: ThreeRPRGeometry, rho: readonly [number, number, number], pose: Pose, length?: number): number {
  postureRows(g, rho, pose);
  const L = length ?? threeRPRShape(g).circumradius;
  assertPositiveLength(L, 'length');
  threeRPRAdjugateOfRows(rows, adjugate);
  return kappaOfAdjugate(adjugate, L);
}

/**
 * Velocity ellipse {J_t·ρ̇ : |ρ̇| ≤ 1} of B1 (semi-axes: B1's speed per unit norm of the leg rates, dimensionless),
 * force ellipse {F : |J_tᵀ·F| ≤ 1} (force at B1 per unit of leg force, dimensionless) and the rotation-rate gain
 * (radians per unit length of leg motion). Unbounded at a type-2 singularity; never NaN.
 */
export function threeRPREllipses(g: ThreeRPRGeometry, rho: readonly [number, number, number], pose: Pose): PlatformEllipses {
  postureRows(g, rho, pose);
  threeRPRAdjugateOfRows(rows, adjugate);
  return ellipsesOfAdjugate(adjugate);
}

/** A load on the platform: force (Fx, Fy) at B1 in force units and moment M about B1 (counter-clockwise), in length × force. */
export type PlatformLoad = { Fx: number; Fy: number; M: number };

/**
 * The statics of a prismatic actuator is a force: f = −Jᵀ·(Fx, Fy, M), the force each leg's actuator applies along
 * its leg (in the load's force unit; f > 0 pushes Bi away from Ai, f < 0 pulls) to hold the load. ±Infinity with
 * `unbounded` at a type-2 singularity for a load the platform cannot carry there; never NaN.
 */
export function threeRPRLegForces(
  g: ThreeRPRGeometry,
  rho: readonly [number, number, number],
  pose: Pose,
  load: PlatformLoad,
): { forces: [number, number, number]; unbounded: boolean } {
  postureRows(g, rho, pose);
  assertFinite(load.Fx, 'Fx');
  assertFinite(load.Fy, 'Fy');
  assertFinite(load.M, 'M');
  threeRPRAdjugateOfRows(rows, adjugate);
  const forces = jointEffortsOfAdjugate(adjugate, load.Fx, load.Fy, load.M);
  return { forces, unbounded: !forces.every(Number.isFinite) };
}
