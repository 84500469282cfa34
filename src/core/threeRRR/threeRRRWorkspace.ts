// 3RRR constant-orientation workspace: the intersection of three annuli, drawn as exact arcs (DESIGN.md §3).
//
// At fixed φ the vertex offsets Vi − G are fixed, so chain i reaches exactly when |G − (Oi − (Vi − G))| lies in
// [|ai − bi|, ai + bi]: G ranges over an annulus centred at Oi − (Vi − G) (Gosselin & Angeles 1988 for the method).
import { annulusIntersectionBoundary, type Annulus, type Arc } from '../annulusBoundary';
import { assertThreeRRRGeometry, platformRadius, threeRRRInternal, type ThreeRRRGeometry } from './threeRRR';
import { assertFinite } from '../validate';

/** The three annuli (chains 1, 2, 3) whose intersection is the set of centres G reachable at orientation φ. */
export function threeRRRWorkspaceAnnuli(g: ThreeRRRGeometry, phi: number): [Annulus, Annulus, Annulus] {
  assertThreeRRRGeometry(g);
  assertFinite(phi, 'phi');
  const { A, B, C } = threeRRRInternal.vertices(0, 0, Math.cos(phi), Math.sin(phi), platformRadius(g));
  return [
    { center: { x: -A.x, y: -A.y }, inner: Math.abs(g.a1 - g.b1), outer: g.a1 + g.b1 },
    { center: { x: g.Qx - B.x, y: -B.y }, inner: Math.abs(g.a2 - g.b2), outer: g.a2 + g.b2 },
    { center: { x: g.Rx - C.x, y: g.Ry - C.y }, inner: Math.abs(g.a3 - g.b3), outer: g.a3 + g.b3 },
  ];
}

/** Boundary arcs of the constant-orientation workspace at φ (empty when the three annuli do not overlap). */
export function threeRRRWorkspace(g: ThreeRRRGeometry, phi: number): Arc[] {
  return annulusIntersectionBoundary(threeRRRWorkspaceAnnuli(g, phi));
}
