// The 3-RPR's forward solver as the shared root tracker calls it (src/model/legsTriangleRoots.ts): legs (ρ1, ρ2, ρ3), B1's distances over the design's size, steps of 1/360 of the stroke (the 3RRR's 1° of a crank's turn).
import { threeRPRDesignSize, threeRPRForwardInto, type ThreeRPRGeometry } from '../../../core';
import { RootTracker, type LegsTriangleSolver } from '../../../model/legsTriangleRoots';

export const THREE_RPR_ROOT_SOLVER: LegsTriangleSolver<ThreeRPRGeometry> = {
  solve: threeRPRForwardInto,
  scale: threeRPRDesignSize,
  // Lengths: a change is the change itself.
  turn: (d) => d,
  step: (g) => (g.rmax - g.rmin) / 360,
};

/** The six 3-RPR forward roots, followed by continuity (slots keep their numbers). */
export class ThreeRPRRootTracker extends RootTracker<ThreeRPRGeometry> {
  constructor() {
    super(THREE_RPR_ROOT_SOLVER);
  }
}
