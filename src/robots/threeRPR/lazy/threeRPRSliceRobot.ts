// The 3-RPR's adapter of the shared joint-space slice and cusp loop (src/lazy/sliceRobot.ts): the slice (ρ1, ρ2) at ρ3 over the stroke's box [ρmin, ρmax]², by the 3-RPR's core functions (issue 22 §2).
import { threeRPRCuspLoop, threeRPRFollowRoot, threeRPRNearestCusp } from '../../../core/threeRPR/threeRPRCuspLoop';
import { threeRPRForwardInto } from '../../../core/threeRPR/threeRPRForward';
import { threeRPRConditionNumber, threeRPRJacobians } from '../../../core/threeRPR/threeRPRJacobian';
import { threeRPRJointSlice, threeRPRJointSliceTask, type ThreeRPRCusp } from '../../../core/threeRPR/threeRPRSlice';
import type { ThreeRPRGeometry } from '../../../core/threeRPR/threeRPR';
import type { SliceRobot } from '../../../lazy/sliceRobot';
import { formatFixed } from '../../../view/formatNumber';
import { threeRPRSliceWords } from './threeRPRSliceWords';

/** The slice point's hint (the 3RRR's says "angles"). */
const THREE_RPR_DRAG_HINT = { en: 'Drag to set both leg lengths at once.', es: 'Arrastre para fijar a la vez las dos longitudes de las patas.' } as const;

export const THREE_RPR_SLICE: SliceRobot<ThreeRPRGeometry, ThreeRPRCusp> = {
  periodic: false,
  box: (g) => ({ xMin: g.rmin, xMax: g.rmax, yMin: g.rmin, yMax: g.rmax }),
  forwardInto: threeRPRForwardInto,
  slice: threeRPRJointSlice,
  sliceTask: threeRPRJointSliceTask,
  cuspAt: (c) => [c.rho1, c.rho2],
  nearestCusp: threeRPRNearestCusp,
  cuspLoop: threeRPRCuspLoop,
  followRoot: threeRPRFollowRoot,
  type2: (g, rho, pose) => threeRPRJacobians(g, rho, pose).type2,
  conditionNumber: (g, rho, pose) => threeRPRConditionNumber(g, rho, pose),
  // 0.25° of the stroke's 2π, as the 3RRR's 0.25° of its cranks' turn: the core's own step rule on the box.
  approachStep: (g) => (g.rmax - g.rmin) / 1440,
  handleName: 'ρ1ρ2',
  axisNames: { x: 'ρ1', y: 'ρ2' },
  ticks: 'length',
  words: threeRPRSliceWords,
  dragHint: (_text, language) => THREE_RPR_DRAG_HINT[language],
  // Lengths to three decimals, a typographic minus (none is negative in the stroke).
  jointText: (locale, v) => formatFixed(locale, v, 3).replace('-', '−'),
  nudge: (_g, fine) => (fine ? 0.001 : 0.01),
};
