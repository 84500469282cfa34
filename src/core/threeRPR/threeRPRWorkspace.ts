// 3-RPR constant-orientation workspace: the intersection of three annuli, drawn as exact arcs (DESIGN.md §3), on the shared annulus boundary.
//
// At fixed φ the arms Bi − B1 are fixed, so leg i is within its stroke exactly when |B1 − (Ai − (Bi − B1))| lies in
// [rmin, rmax]: B1 ranges over an annulus centred at Ai − (Bi − B1) (a disc when rmin = 0).
import { annulusIntersectionBoundary, type Annulus, type Arc } from '../annulusBoundary';
import { assertFinite } from '../validate';
import { assertThreeRPRGeometry, threeRPRInternal, threeRPRShape, type ThreeRPRGeometry } from './threeRPR';

/** The three annuli (legs 1, 2, 3) whose intersection is the set of B1 within the stroke at orientation φ. */
export function threeRPRWorkspaceAnnuli(g: ThreeRPRGeometry, phi: number): [Annulus, Annulus, Annulus] {
  assertThreeRPRGeometry(g);
  assertFinite(phi, 'phi');
  const { B2, B3 } = threeRPRInternal.vertices(g, threeRPRShape(g), 0, 0, phi);
  return [
    { center: { x: 0, y: 0 }, inner: g.rmin, outer: g.rmax },
    { center: { x: g.A2x - B2.x, y: -B2.y }, inner: g.rmin, outer: g.rmax },
    { center: { x: g.A3x - B3.x, y: g.A3y - B3.y }, inner: g.rmin, outer: g.rmax },
  ];
}

/** Boundary arcs of the constant-orientation workspace of B1 at φ (empty when the three annuli do not overlap). */
export function threeRPRWorkspace(g: ThreeRPRGeometry, phi: number): Arc[] {
  return annulusIntersectionBoundary(threeRPRWorkspaceAnnuli(g, phi));
}
