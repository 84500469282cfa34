// The 3RRR's adapter of the shared joint-space slice and cusp loop (src/lazy/sliceRobot.ts): the slice (θ1, θ2) at θ3 on the torus of crank angles, by the 3RRR's core functions.
import { threeRRRCuspLoop, threeRRRNearestCusp } from '../../../core/threeRRR/threeRRRCuspLoop';
import { threeRRRCuspsUnchecked, type ThreeRRRCusp } from '../../../core/threeRRR/threeRRRCusps';
import { threeRRRConditionNumber } from '../../../core/threeRRR/threeRRRConditioning';
import { threeRRRForwardInto } from '../../../core/threeRRR/threeRRRForward';
import { threeRRRJacobians } from '../../../core/threeRRR/threeRRRJacobian';
import { threeRRRJointSingularCurves } from '../../../core/threeRRR/threeRRRJointSingular';
import { threeRRRJointSliceTask } from '../../../core/threeRRR/threeRRRJointSliceTask';
import { realCountGrid } from '../../../core/threeRRR/threeRRRRealCount';
import { threeRRRFollowRoot } from '../../../core/threeRRR/threeRRRRootFollow';
import type { ThreeRRRGeometry } from '../../../core/threeRRR/threeRRR';
import { sliceWords } from '../../../i18n/sliceWords';
import { degreesText } from '../../../lazy/cuspMessage';
import type { SliceBox, SliceRobot } from '../../../lazy/sliceRobot';

const PI = Math.PI;
const DEG = PI / 180;
/** The side of the count grid the curves are traced from (the core's JOINT_SEED_SIDE). */
const SIDE = 128;
const SQUARE: SliceBox = { xMin: -PI, xMax: PI, yMin: -PI, yMax: PI };

export const THREE_RRR_SLICE: SliceRobot<ThreeRRRGeometry, ThreeRRRCusp> = {
  periodic: true,
  box: () => SQUARE,
  forwardInto: threeRRRForwardInto,
  // The fine grid is the one the curves and cusps are traced from (solved once).
  slice: (g, theta3) => ({ n: SIDE, counts: realCountGrid(g, theta3, SIDE).counts.slice(), curves: threeRRRJointSingularCurves(g, theta3), cusps: threeRRRCuspsUnchecked(g, theta3) }),
  sliceTask: threeRRRJointSliceTask,
  cuspAt: (c) => [c.theta1, c.theta2],
  nearestCusp: threeRRRNearestCusp,
  cuspLoop: threeRRRCuspLoop,
  followRoot: threeRRRFollowRoot,
  type2: (g, theta, pose) => threeRRRJacobians(g, theta, pose).type2,
  conditionNumber: (g, theta, pose) => threeRRRConditionNumber(g, theta, pose),
  approachStep: () => 0.25 * DEG,
  handleName: 'θ1θ2',
  axisNames: { x: 'θ1', y: 'θ2' },
  ticks: 'angle',
  words: sliceWords,
  // The page's words, shared with the five-bar's θ1θ2 point.
  dragHint: (text) => text.hintDragBoth,
  jointText: degreesText,
  nudge: (_g, fine) => (fine ? 0.1 : 1) * DEG,
};
