// Following a 3-RPR forward solution along a path of (ρ1, ρ2) at fixed ρ3, and the loop around a cusp of the ρ3 slice that changes the assembly mode without a singularity: the shared follower and loop (sliceRootFollow.ts, sliceCuspLoop.ts) on the stroke's box.
//
// Path coordinates are leg lengths here and the slice's normalised coordinates inside (threeRPRSliceScale), so the
// step rule is the 3RRR's: at most 1/1440 of the stroke between forward solves. The loop is a circle in (ρ1, ρ2) that
// must stay within the stroke; its radius is one of CUSP_LOOP_RADII times the stroke over 2π.
import type { SliceCusp } from '../sliceCusps';
import { nearestSliceCusp, sliceCuspAxis, sliceCuspLoop, type SliceCuspLoop } from '../sliceCuspLoop';
import { sliceFollowRoot, type SliceRootFollowing, type SliceType2 } from '../sliceRootFollow';
import { assertFinite } from '../validate';
import { assertThreeRPRGeometry, threeRPRDesignSize, threeRPRShape, type ThreeRPRGeometry } from './threeRPR';
import { threeRPRType2At } from './threeRPRJacobian';
import { threeRPRCuspsUnchecked, threeRPRSliceProblem, threeRPRSliceScale, type ThreeRPRCusp } from './threeRPRSlice';

/** A loop round a cusp of the slice, in the robot's joints. */
export type ThreeRPRCuspLoop = SliceCuspLoop<ThreeRPRCusp>;

/** The 3-RPR's type-2 measure as the followers ask for it (the pose's own legs; u, v not needed). */
function type2Of(g: ThreeRPRGeometry): SliceType2 {
  const shape = threeRPRShape(g);
  const cb = shape.at1.x, sb = shape.at1.y, L = shape.circumradius;
  return (_u, _v, x, y, phi) => threeRPRType2At(g, cb, sb, L, x, y, phi);
}

function assertSlice(g: ThreeRPRGeometry, rho3: number): void {
  assertThreeRPRGeometry(g);
  assertFinite(rho3, 'rho3');
  if (!(rho3 >= 0)) throw new RangeError(`rho3 must be a length ≥ 0 (got ${rho3})`);
}

/**
 * Follows the real forward solution nearest φ0 at path[0] along the polyline `path` of (ρ1, ρ2) at fixed ρ3 (the
 * stroke is not applied), refining the steps wherever another root comes near. RangeError for a bad geometry or ρ3,
 * a non-finite φ0, or a path with a non-finite length or no vertex.
 */
export function threeRPRFollowRoot(g: ThreeRPRGeometry, rho3: number, path: readonly (readonly [number, number])[], phi0: number): SliceRootFollowing {
  assertSlice(g, rho3);
  assertFinite(phi0, 'phi0');
  if (path.length === 0) throw new RangeError('path must have at least one vertex');
  path.forEach(([a, b], i) => {
    assertFinite(a, `path[${i}][0]`);
    assertFinite(b, `path[${i}][1]`);
  });
  const { toCoordinate } = threeRPRSliceScale(g);
  const uv = path.map(([a, b]): [number, number] => [toCoordinate(a), toCoordinate(b)]);
  return sliceFollowRoot(threeRPRSliceProblem(g, rho3), type2Of(g), threeRPRDesignSize(g), uv, phi0);
}

const toSlice = (g: ThreeRPRGeometry, c: ThreeRPRCusp): SliceCusp => {
  const { toCoordinate } = threeRPRSliceScale(g);
  return { u: toCoordinate(c.rho1), v: toCoordinate(c.rho2), phi: c.phi };
};

function assertCusp(c: ThreeRPRCusp): void {
  assertFinite(c.rho1, 'cusp.rho1');
  assertFinite(c.rho2, 'cusp.rho2');
  assertFinite(c.phi, 'cusp.phi');
}

/** The horn's axis at a cusp, a unit vector in (ρ1, ρ2) into the horn; null when the closure's gradient vanishes there. */
export function threeRPRCuspAxis(g: ThreeRPRGeometry, rho3: number, cusp: ThreeRPRCusp): [number, number] | null {
  assertSlice(g, rho3);
  assertCusp(cusp);
  return sliceCuspAxis(threeRPRSliceProblem(g, rho3), toSlice(g, cusp));
}

/**
 * The loop around a cusp of the slice at ρ3 that turns one outer solution of its horn into the other without a
 * singularity: the circle about the cusp, inside the stroke, of the largest radius (8° down to 0.25° of the stroke's
 * 2π) that crosses singular curves exactly twice and along which the outer solution stays real with |type2| ≥ 1e-3 and
 * comes back as the other outer solution; it starts on the horn's axis. Null when no radius does. RangeError for a bad
 * geometry, ρ3 or cusp.
 */
export function threeRPRCuspLoop(g: ThreeRPRGeometry, rho3: number, cusp: ThreeRPRCusp): ThreeRPRCuspLoop | null {
  assertSlice(g, rho3);
  assertCusp(cusp);
  const loop = sliceCuspLoop(threeRPRSliceProblem(g, rho3), type2Of(g), threeRPRDesignSize(g), toSlice(g, cusp));
  if (!loop) return null;
  const { toLength, perRadian } = threeRPRSliceScale(g);
  return {
    cusp: { rho1: cusp.rho1, rho2: cusp.rho2, phi: cusp.phi },
    axis: loop.axis,
    radius: loop.radius * perRadian,
    points: loop.points.map(([u, v]): [number, number] => [toLength(u), toLength(v)]),
    startPhi: loop.startPhi,
    endPhi: loop.endPhi,
    minType2: loop.minType2,
  };
}

/** The cusp of the ρ3 slice nearest (ρ1, ρ2), or null when the slice has none: the one "go around the cusp" goes round. */
export function threeRPRNearestCusp(g: ThreeRPRGeometry, rho3: number, rho1: number, rho2: number): ThreeRPRCusp | null {
  assertSlice(g, rho3);
  assertFinite(rho1, 'rho1');
  assertFinite(rho2, 'rho2');
  const { toCoordinate, toLength } = threeRPRSliceScale(g);
  const nearest = nearestSliceCusp(threeRPRCuspsUnchecked(g, rho3).map((c) => toSlice(g, c)), false, toCoordinate(rho1), toCoordinate(rho2));
  return nearest ? { rho1: toLength(nearest.u), rho2: toLength(nearest.v), phi: nearest.phi } : null;
}
