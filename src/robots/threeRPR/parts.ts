// The 3-RPR's lazy parts, by name, added to the page's list of lazy parts (src/view/lazyParts.ts) so that loadPart knows their exports.
import type * as TaskCurvesPart from './lazy/taskCurvesPart';
import type * as SlicePart from './lazy/threeRPRSlicePart';
import type * as ThreeRPRPart from './threeRPRPart';

declare module '../../view/lazyParts' {
  interface LazyParts {
    threeRPR: typeof ThreeRPRPart;
    threeRPRTaskCurves: typeof TaskCurvesPart;
    threeRPRSlice: typeof SlicePart;
  }
}
