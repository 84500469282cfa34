// What a robot's views may use of the page at run time (issue 21 §3): one module, so that a robot built as a lazy part shares the page's instances.
//
// A robot part (src/robots/<robot>/*Part.ts) is a classic script built on its own: every module it imported would be
// a copy of its own, with its own state — a second frame scheduler, a second set of panels, a second drag count, a
// second map of loaded parts. So robot view code imports the page's modules only through this one, which the part
// build leaves out (scripts/classicChunksPlugin.ts: `external`) and reads from the global the page sets
// (ROBOT_KIT_GLOBAL, main.ts). In dev, and in the page's own bundle, it is a plain module. Types may be imported
// from anywhere (they leave nothing in a build); worker-capable parts (slice, task curves) never import the kit.
export { CanvasPanel } from './CanvasPanel';
export { Handle } from './Handle';
export { handleSpec } from './handleTable';
export { addLegend } from './Legend';
export { baseGrounds, geometryHandles, grid, inputHandles, joints, openEnds, strokeArcs, strokePolylines, strokeSegments, axisFont } from './draw';
export { AID_DASH, BROKEN_DASH, NO_DASH, palette, SINGULAR_DASH } from './palette';
export { requestFrame } from './frameScheduler';
export { loadPart } from './lazyParts';
export { fiveBarUnreachable } from './chainWords';
export { fill } from '../i18n/en';

/** The global a robot part reads the kit from (the page sets it before it loads one). */
export const ROBOT_KIT_GLOBAL = '__mparolaKit';
