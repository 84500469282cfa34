// 3RRR statics: the motor torques that hold a force and a moment applied to the platform at G, τ = −Jᵀ·(Fx, Fy, M) with J = A⁻¹B (issue 12 point 4).
//
// Virtual work: τ·δθ + F·δG + M·δφ = 0 for every small motion and (δG, δφ) = J·δθ, so τ = −Jᵀ·w with w = (Fx, Fy, M);
// Jᵀ = (adj(A)·B)ᵀ/det A, so τi = −ci·w/det A with ci the columns of adj(A)·B (threeRRRConditioning.ts).
import { ADJUGATE_LENGTH, threeRRRPostureAdjugate } from './threeRRRConditioning';
import type { JointTorques } from '../statics';
import { jointEffortsOfAdjugate } from '../planarJacobian3';
import type { Pose, ThreeRRRGeometry } from './threeRRR';
import { assertFinite } from '../validate';

/** A load on the platform: force (Fx, Fy) at G in force units and moment M about G, counter-clockwise positive, in length × force. */
export type WrenchLoad = { Fx: number; Fy: number; M: number };

const adjugate = new Float64Array(ADJUGATE_LENGTH);

/**
 * τ = −Jᵀ·(Fx, Fy, M) at the posture (θ, pose): the torques the three motors apply to their cranks (counter-clockwise
 * positive, length × force) to hold the load, J unscaled. Finite at a type-1 singularity (that chain's torque is 0);
 * ±Infinity with `unbounded` at a type-2 singularity (det A = 0) for a load the platform cannot carry there. Never NaN.
 */
export function threeRRRJointTorques(
  g: ThreeRRRGeometry,
  theta: readonly [number, number, number],
  pose: Pose,
  load: WrenchLoad,
): JointTorques<[number, number, number]> {
  const m = threeRRRPostureAdjugate(g, theta, pose, adjugate);
  assertFinite(load.Fx, 'Fx');
  assertFinite(load.Fy, 'Fy');
  assertFinite(load.M, 'M');
  const torques = jointEffortsOfAdjugate(m, load.Fx, load.Fy, load.M);
  return { torques, unbounded: !torques.every(Number.isFinite) };
}
