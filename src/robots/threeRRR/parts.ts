// The 3RRR's lazy parts, by name, added to the page's list of lazy parts (src/view/lazyParts.ts) so that loadPart knows their exports.
import type * as SlicePart from './lazy/slicePart';
import type * as TaskCurvesPart from './lazy/taskCurvesPart';
import type * as ThreeRRRPart from './threeRRRPart';

declare module '../../view/lazyParts' {
  interface LazyParts {
    taskCurves: typeof TaskCurvesPart;
    slice: typeof SlicePart;
    threeRRR: typeof ThreeRRRPart;
  }
}
