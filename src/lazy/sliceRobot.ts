// What a robot whose forward problem is three legs to a rigid triangle (the 3RRR, the 3-RPR) supplies to the shared joint-space slice and Go around the cusp (issue 22 S6): its core's slice, cusp, loop and root-follow functions in its own joint coordinates, the slice's box, and its names and words.
//
// Joint coordinates are the robot's own: the 3RRR's crank angles (θ1, θ2) at θ3, radians on the torus [−π, π]²; the
// 3-RPR's leg lengths (ρ1, ρ2) at ρ3 over the stroke's box [ρmin, ρmax]². The adapter is DOM-free (the part runs it
// in a worker too).
import type { Pose } from '../core';
import type { SliceRootFollowing } from '../core/sliceRootFollow';
import type { SliceTask } from '../core/sliceTask';
import type { Catalogue } from '../i18n/en';
import type { SliceWords } from '../i18n/sliceWords';
import type { Triple } from '../model/legsTriangleModel';

/** A point of the slice: the first two joints. */
export type Pair = readonly [number, number];

/** The slice's extent in joint coordinates. */
export type SliceBox = { xMin: number; xMax: number; yMin: number; yMax: number };

/** The whole slice: real-solution counts at the centres of an n × n grid over the box (entry j·n + i), curves and cusps. */
export type SliceData<C> = { n: number; counts: Uint8Array; curves: [number, number][][]; cusps: C[] };

/** The core's loop around a cusp, in joint coordinates (threeRRRCuspLoop, threeRPRCuspLoop). */
export type SliceCuspLoop<C> = {
  cusp: C;
  axis: [number, number];
  /** Its radius in joint units. */
  radius: number;
  /** Closed, counter-clockwise, first vertex = last = the start inside the horn. */
  points: [number, number][];
  startPhi: number;
  endPhi: number;
  minType2: number;
};

export type SliceRobot<G, C> = {
  /** True when the joints are angles (the slice wraps); false for a box whose edges are the joints' limits. */
  periodic: boolean;
  box: (g: G) => SliceBox;
  /** The six forward roots at (a, b) and the fixed joint into `out` (FORWARD_STRIDE layout): 6, or 0 when degenerate. */
  forwardInto: (g: G, a: number, b: number, fixed: number, out: Float64Array) => number;
  /** The slice at once (the worker's job): counts on the core's 128² grid, curves, cusps. */
  slice: (g: G, fixed: number) => SliceData<C>;
  /** The same as a resumable task, for pages where no worker runs (geometry copied when made). */
  sliceTask: (g: G, fixed: number) => SliceTask<SliceData<C>>;
  /** Where a cusp is in the slice. */
  cuspAt: (c: C) => Pair;
  nearestCusp: (g: G, fixed: number, a: number, b: number) => C | null;
  cuspLoop: (g: G, fixed: number, c: C) => SliceCuspLoop<C> | null;
  /** The core's follower of one real solution along a polyline of the slice. */
  followRoot: (g: G, fixed: number, path: readonly Pair[], phi0: number) => SliceRootFollowing;
  /** |det A| with normalised rows (signed), and κ, of a closed posture. */
  type2: (g: G, joints: Triple<number>, pose: Pose) => number;
  conditionNumber: (g: G, joints: Triple<number>, pose: Pose) => number;
  /** Largest step between two vertices of the straight move to a loop's start (a drag's pace). */
  approachStep: (g: G) => number;
  /** The slice point's handle name (its accessible name), e.g. 'θ1θ2'. */
  handleName: string;
  /** Axis names of the slice. */
  axisNames: { x: string; y: string };
  /** Tick labels: degrees of an angle (the joints in radians) or plain lengths. */
  ticks: 'angle' | 'length';
  /** The slice's and the cusp loop's words. */
  words: { en: SliceWords; es: SliceWords };
  /** The slice point's hint, from the page's catalogue or the robot's words (the 3RRR: "Drag to set both angles at once."). */
  dragHint: (text: Catalogue, language: 'en' | 'es') => string;
  /** A joint value as the notice says it, without unit (the words carry it): '−12.3' degrees, '0.777'. */
  jointText: (locale: string, v: number) => string;
  /** One key press's step of the slice point (fine: with Shift). */
  nudge: (g: G, fine: boolean) => number;
};
