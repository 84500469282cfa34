// Five-bar workspace boundary: the exact arcs of annulus(A1) ∩ annulus(A2) (DESIGN.md §3).
import { annulusIntersectionBoundary, type Annulus, type Arc } from '../annulusBoundary';
import { assertFiveBarGeometry, fiveBarA1, fiveBarA2, type FiveBarGeometry } from './fiveBar';

/** The two annuli P must lie in: chain 1 reaches |L1 − L2| … L1 + L2 from A1, chain 2 |L3 − L4| … L3 + L4 from A2. */
export function fiveBarAnnuli(g: FiveBarGeometry): [Annulus, Annulus] {
  return [
    { center: fiveBarA1(), inner: Math.abs(g.L1 - g.L2), outer: g.L1 + g.L2 },
    { center: fiveBarA2(g), inner: Math.abs(g.L3 - g.L4), outer: g.L3 + g.L4 },
  ];
}

/** Boundary arcs of the reachable set of P (every working mode together); [] when the annuli do not meet. */
export function fiveBarWorkspace(g: FiveBarGeometry): Arc[] {
  assertFiveBarGeometry(g);
  return annulusIntersectionBoundary(fiveBarAnnuli(g));
}
