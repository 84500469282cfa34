// The 3RRR's joint-space slice at fixed θ3 as a SliceProblem: (u, v) = (θ1, θ2) on the torus, its closure and forward solver.
import type { SliceProblem } from '../sliceProblem';
import { threeRRRClosureDegeneracy, threeRRRClosureJet, threeRRRClosureScale } from './threeRRRClosure';
import { threeRRRForwardInto } from './threeRRRForward';
import type { ThreeRRRGeometry } from './threeRRR';

// Module-local handles on the imports called per grid node and per Newton step: one namespace lookup at load instead
// of one per call where imports are compiled to namespace property reads (test runners, dev servers).
const forward = threeRRRForwardInto;
const closureJet = threeRRRClosureJet;
const closureScale = threeRRRClosureScale;
const closureDegeneracy = threeRRRClosureDegeneracy;

/** The slice (g, θ3) (geometry read at each call: pass a copy when it may change). Inputs are not validated. */
export function threeRRRSliceProblem(g: ThreeRRRGeometry, theta3: number): SliceProblem {
  let key: string | null = null;
  return {
    // Built when a memo first asks (number to string is exact and round-trips, so equal keys are equal slices).
    get key() {
      key ??= `3rrr ${g.Qx} ${g.Rx} ${g.Ry} ${g.h} ${g.a1} ${g.b1} ${g.a2} ${g.b2} ${g.a3} ${g.b3} ${theta3}`;
      return key;
    },
    periodic: true,
    jet: (u, v, phi, out) => {
      closureJet(g, u, v, theta3, phi, out);
    },
    scale: (u, v) => closureScale(g, u, v, theta3),
    degeneracy: (u, v, phi) => closureDegeneracy(g, u, v, theta3, phi),
    forwardInto: (u, v, out) => forward(g, u, v, theta3, out),
  };
}
