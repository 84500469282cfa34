// Follows one forward solution of the 3RRR along a path of crank angles by continuation (the shared follower, sliceRootFollow.ts, on the 3RRR's slice at θ3): the reference for "the robot follows its tracked root" (issue 11 §3).
//
// Each step solves the forward problem afresh and takes the root nearest the prediction, in the complex φ plane and in
// G; a step is taken only when that choice is unambiguous and otherwise halved, so the followed root never jumps to a
// neighbour however close the two come.
import { sliceFollowRoot, type SliceRootFollowing, type SliceType2 } from '../sliceRootFollow';
import { threeRRRJacobians } from './threeRRRJacobian';
import { threeRRRSliceProblem } from './threeRRRSliceProblem';
import { assertThreeRRRGeometry, type ThreeRRRGeometry } from './threeRRR';
import { assertFinite } from '../validate';

export type ThreeRRRRootFollowing = SliceRootFollowing;

/** The 3RRR's type-2 measure at (θ1, θ2, θ3) and pose: det A with normalised rows (threeRRRJacobians). */
export function threeRRRType2Of(g: ThreeRRRGeometry, theta3: number): SliceType2 {
  return (u, v, x, y, phi) => threeRRRJacobians(g, [u, v, theta3], { x, y, phi }).type2;
}

/**
 * Follows the real forward solution nearest φ0 at path[0] along the polyline `path` of (θ1, θ2) at fixed θ3.
 * RangeError for a bad geometry, non-finite θ3 or φ0, or a path with a non-finite angle or fewer than one vertex.
 */
export function threeRRRFollowRoot(g: ThreeRRRGeometry, theta3: number, path: readonly (readonly [number, number])[], phi0: number): ThreeRRRRootFollowing {
  assertThreeRRRGeometry(g);
  assertFinite(theta3, 'theta3');
  assertFinite(phi0, 'phi0');
  if (path.length === 0) throw new RangeError('path must have at least one vertex');
  path.forEach(([a, b], i) => {
    assertFinite(a, `path[${i}][0]`);
    assertFinite(b, `path[${i}][1]`);
  });
  return sliceFollowRoot(threeRRRSliceProblem(g, theta3), threeRRRType2Of(g, theta3), Math.max(g.h, g.b1, g.b2, g.b3), path, phi0);
}
