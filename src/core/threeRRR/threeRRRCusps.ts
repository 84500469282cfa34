// Cusps of the 3RRR joint-space slice: triple roots of the forward closure, where three real solutions meet (DESIGN.md §3), by the shared cusp search (sliceCusps.ts) on the 3RRR's slice.
//
// Along a traced curve of double roots ∂²f/∂φ² changes sign exactly where the curve's projection onto (θ1, θ2) turns
// back: a cusp, refined by Newton on f = ∂f/∂φ = ∂²f/∂φ² = 0 in (θ1, θ2, φ) with the exact Jacobian.
import { sliceCuspSteps, sliceCuspsUnchecked, type SliceCusp } from '../sliceCusps';
import type { JointSteps } from './threeRRRJointSingular';
import { threeRRRSliceProblem } from './threeRRRSliceProblem';
import { assertThreeRRRGeometry, type ThreeRRRGeometry } from './threeRRR';
import { assertFinite } from '../validate';

export type ThreeRRRCusp = { theta1: number; theta2: number; phi: number };

/** A slice cusp in the 3RRR's coordinates (u, v are θ1, θ2). */
export const threeRRRCuspOf = (c: SliceCusp): ThreeRRRCusp => ({ theta1: c.u, theta2: c.v, phi: c.phi });

/** Cusps of the slice, unvalidated inputs (shared by the cusp loop). */
export function threeRRRCuspsUnchecked(g: ThreeRRRGeometry, theta3: number): ThreeRRRCusp[] {
  return sliceCuspsUnchecked(threeRRRSliceProblem(g, theta3)).map(threeRRRCuspOf);
}

/** The steps of threeRRRCuspsUnchecked (run with runJointSteps): the slice's branches, then one Newton solve a step. */
export function* threeRRRCuspSteps(g: ThreeRRRGeometry, theta3: number): JointSteps<ThreeRRRCusp[]> {
  const cusps = yield* sliceCuspSteps(threeRRRSliceProblem({ ...g }, theta3));
  return cusps.map(threeRRRCuspOf);
}

/**
 * Cusps of the 3RRR joint-space slice at fixed θ3: the (θ1, θ2) where three real forward solutions meet, with φ the
 * triple root, found to ~1e-13 rad by Newton on f = ∂f/∂φ = ∂²f/∂φ² = 0 (every cusp on a traced singular curve).
 * Angles in (−π, π]; [] when the slice has none. RangeError for a bad geometry or a non-finite θ3.
 */
export function threeRRRCusps(g: ThreeRRRGeometry, theta3: number): ThreeRRRCusp[] {
  assertThreeRRRGeometry(g);
  assertFinite(theta3, 'theta3');
  return threeRRRCuspsUnchecked(g, theta3);
}
