// Follows the six forward roots of the 3RRR by continuity (issue 3 §2): the shared tracker (model/rootTracker.ts) on the 3RRR's forward kernel.
//
// The cranks are angles (a change goes the short way round), the step is at most 1° of any crank, G is compared over
// the largest platform or distal bar, and a link rebuilds the slots from the order it carries (threeRRRRootOrder.ts).
import { threeRRRForwardInto, type ThreeRRRGeometry } from '../../../core';
import { ForwardRootTracker, type ForwardSolver } from '../../../model/rootTracker';
import { linkOrder } from './threeRRRRootOrder';

export { phiDistance } from '../../../model/rootTracker';

const THREE_RRR_SOLVER: ForwardSolver<ThreeRRRGeometry> = {
  solve: threeRRRForwardInto,
  scale: (g) => Math.max(g.h, g.b1, g.b2, g.b3),
  maxStep: () => Math.PI / 180,
  periodic: true,
  linkOrder,
};

export class RootTracker extends ForwardRootTracker<ThreeRRRGeometry> {
  constructor() {
    super(THREE_RRR_SOLVER);
  }
}
