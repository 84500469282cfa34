// A closed path of the cranks around a cusp of the 3RRR joint-space slice that changes the assembly mode without a singularity (Innocenti & Parenti-Castelli 1998; issue 11 §3): the shared loop (sliceCuspLoop.ts) on the 3RRR's slice at θ3.
//
// The loop is the circle about the cusp, started on the horn's axis and run counter-clockwise, of the largest radius in
// CUSP_LOOP_RADII for which the outer solution, followed by continuation, crosses singular curves exactly twice, stays
// real with |type2| ≥ 1e-3 and comes back as the other outer solution.
import { nearestSliceCusp, sliceCuspAxis, sliceCuspLoop, type SliceCuspLoop } from '../sliceCuspLoop';
import type { SliceCusp } from '../sliceCusps';
import { threeRRRCuspOf, threeRRRCuspsUnchecked, type ThreeRRRCusp } from './threeRRRCusps';
import { threeRRRType2Of } from './threeRRRRootFollow';
import { threeRRRSliceProblem } from './threeRRRSliceProblem';
import { assertThreeRRRGeometry, type ThreeRRRGeometry } from './threeRRR';
import { assertFinite } from '../validate';

export { CUSP_LOOP_MIN_TYPE2, CUSP_LOOP_RADII } from '../sliceCuspLoop';

/** A loop round a cusp of the slice, in the robot's joints. */
export type ThreeRRRCuspLoop = SliceCuspLoop<ThreeRRRCusp>;

const sliceCuspOf = (c: ThreeRRRCusp): SliceCusp => ({ u: c.theta1, v: c.theta2, phi: c.phi });

/** The horn's axis at a cusp: ⟂ ∇θ f, on the side where (∇θ f′ · axis)·f‴ < 0. Null when ∇θ f vanishes. */
export function threeRRRCuspAxis(g: ThreeRRRGeometry, theta3: number, cusp: ThreeRRRCusp): [number, number] | null {
  assertThreeRRRGeometry(g);
  assertFinite(theta3, 'theta3');
  return sliceCuspAxis(threeRRRSliceProblem(g, theta3), sliceCuspOf(cusp));
}

/**
 * The loop around a cusp of the slice at θ3 that turns one outer solution of its horn into the other without a
 * singularity: the circle about the cusp of the largest radius in CUSP_LOOP_RADII (8° down to 0.25°) that crosses
 * singular curves exactly twice and along which the outer solution, followed by continuation, stays real with
 * |type2| ≥ 1e-3 and comes back as the other outer solution; it starts on the horn's axis. Null when no radius does.
 * RangeError for a bad geometry, θ3 or cusp.
 */
export function threeRRRCuspLoop(g: ThreeRRRGeometry, theta3: number, cusp: ThreeRRRCusp): ThreeRRRCuspLoop | null {
  assertThreeRRRGeometry(g);
  assertFinite(theta3, 'theta3');
  assertFinite(cusp.theta1, 'cusp.theta1');
  assertFinite(cusp.theta2, 'cusp.theta2');
  assertFinite(cusp.phi, 'cusp.phi');
  const loop = sliceCuspLoop(threeRRRSliceProblem(g, theta3), threeRRRType2Of(g, theta3), Math.max(g.h, g.b1, g.b2, g.b3), sliceCuspOf(cusp));
  return loop ? { ...loop, cusp: threeRRRCuspOf(loop.cusp) } : null;
}

/** The cusp of the slice nearest (θ1, θ2) (angles modulo 2π), or null when the slice has none: the one "go around the cusp" goes round. */
export function threeRRRNearestCusp(g: ThreeRRRGeometry, theta3: number, theta1: number, theta2: number): ThreeRRRCusp | null {
  assertThreeRRRGeometry(g);
  assertFinite(theta3, 'theta3');
  assertFinite(theta1, 'theta1');
  assertFinite(theta2, 'theta2');
  const nearest = nearestSliceCusp(threeRRRCuspsUnchecked(g, theta3).map(sliceCuspOf), true, theta1, theta2);
  return nearest ? threeRRRCuspOf(nearest) : null;
}
