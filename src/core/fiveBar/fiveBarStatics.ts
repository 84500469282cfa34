// Five-bar statics: the motor torques that hold a force applied at P, τ = −Jᵀ·F with J = A⁻¹B (issue 12 point 4).
//
// Virtual work: the motors' work τ·δθ plus the load's F·δP is zero for every small motion, and δP = J·δθ, so
// τ = −Jᵀ·F = −Mᵀ·F/det A with M = adj(A)·B (fiveBarConditioning.ts). Mᵀ·F = (b11·cross(F, r2), b22·cross(r1, F)).
import { fiveBarPostureTerms } from './fiveBarConditioning';
import type { FiveBarGeometry } from './fiveBar';
import { ratioOrInfinity } from '../gainEllipse';
import { assertFinite } from '../validate';
import type { Vec2 } from '../vec';
import type { JointTorques } from '../statics';

/** A force on the gripper, in force units, components along +x and +y. */
export type ForceLoad = { Fx: number; Fy: number };


/**
 * τ = −Jᵀ·(Fx, Fy) at the posture (θ1, θ2, P): the torques the two motors apply to their cranks to hold the load.
 * Finite at a type-1 singularity (the stretched or folded chain carries the load along its line and its motor's
 * torque is 0); infinite at a type-2 singularity unless the load is along what the bars can hold. Never NaN.
 */
export function fiveBarJointTorques(g: FiveBarGeometry, theta1: number, theta2: number, p: Vec2, load: ForceLoad): JointTorques<[number, number]> {
  const { r1x, r1y, r2x, r2y, b11, b22, detA } = fiveBarPostureTerms(g, theta1, theta2, p);
  assertFinite(load.Fx, 'Fx');
  assertFinite(load.Fy, 'Fy');
  const tau1 = ratioOrInfinity(-b11 * (load.Fx * r2y - load.Fy * r2x), detA);
  const tau2 = ratioOrInfinity(-b22 * (r1x * load.Fy - r1y * load.Fx), detA);
  return { torques: [tau1, tau2], unbounded: !Number.isFinite(tau1) || !Number.isFinite(tau2) };
}
