// The pure logic of issue 13's path tool: a new path from the current posture, s → sample lookup, steps that stop at events, playback advance, and the series the plots draw.
import type { PathEvent, PathSample, PathShape, Vec2 } from '../core';
import type { PathDefinition } from './pathQuery';
import type { PathRobotSpec } from './pathRobot';

/** Seconds a path takes to play at 1×. */
export const PLAY_SECONDS = 6;
/** A step of the Step buttons, in s. */
export const STEP_S = 0.01;
/** Samples of a tracked path (1000 intervals). */
export const PATH_SAMPLES = 1001;
/** Samples of the draft tracked while a drag changes the path or the design (exact again when it ends). */
export const DRAFT_SAMPLES = 201;

export type NewShape = 'segment' | 'circle';

/**
 * A task shape starting at the robot's gripper `at`: a segment to a point `size` to the right, or a circle through `at`
 * whose centre is `size` to the right (counter-clockwise), so the student sees it and moves its handles.
 */
export function newTaskShape(kind: NewShape, at: Vec2, size: number): PathShape {
  const other = { x: at.x + size, y: at.y };
  return kind === 'segment' ? { kind: 'segment', from: { ...at }, to: other } : { kind: 'circle', centre: other, start: { ...at }, direction: 1 };
}

/** A joint segment from the current angles to each angle plus `delta` (radians), alternating sign so the cranks move apart. */
export function newJointPath(theta: readonly number[], delta: number): PathDefinition {
  return { mode: 'fk', path: { from: [...theta], to: theta.map((t, i) => t + (i % 2 === 0 ? delta : -delta)) } };
}

/** The index of the sample nearest to s (samples sorted by s, as trackedPath returns them); -1 when there are none. */
export function sampleIndexAt(samples: readonly Pick<PathSample, 's'>[], s: number): number {
  if (samples.length === 0) return -1;
  let lo = 0, hi = samples.length - 1;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if ((samples[mid] as { s: number }).s < s) lo = mid + 1;
    else hi = mid;
  }
  if (lo > 0 && Math.abs((samples[lo - 1] as { s: number }).s - s) <= Math.abs((samples[lo] as { s: number }).s - s)) return lo - 1;
  return lo;
}

/** The event within `width` of s (the nearest one), or null: the path bar names it while the scrubber is there. */
export function eventNear(events: readonly PathEvent[], s: number, width: number): PathEvent | null {
  let best: PathEvent | null = null;
  for (const e of events) if (Math.abs(e.s - s) <= width && (!best || Math.abs(e.s - s) < Math.abs(best.s - s))) best = e;
  return best;
}

/** One step of STEP_S forward (+1) or back (−1), stopping at the first event strictly on the way, clamped to [0, 1]. */
export function stepS(s: number, direction: 1 | -1, events: readonly { s: number }[]): number {
  const target = Math.min(1, Math.max(0, s + direction * STEP_S));
  let stop = target;
  for (const e of events) {
    const ahead = direction === 1 ? e.s > s + 1e-12 && e.s < stop : e.s < s - 1e-12 && e.s > stop;
    if (ahead) stop = e.s;
  }
  return stop;
}

/** Where playback is after `ms` more milliseconds at `speed`×, and whether it reached the end (s = 1). */
export function advanceS(s: number, ms: number, speed: number): { s: number; done: boolean } {
  const next = s + (Math.max(0, ms) * speed) / (PLAY_SECONDS * 1000);
  return next >= 1 ? { s: 1, done: true } : { s: next, done: false };
}

export type PlotSeries = { key: string; label: string; unit: 'deg' | 'length' | 'ratio'; values: (number | null)[] };

const DEG = 180 / Math.PI;

/**
 * What the plots draw over s: the joint variables in inverse mode, the pose in forward mode (φ for a robot with an
 * orientation), and 1/κ; null where the tracked posture does not close (a gap in the plot, never NaN).
 */
export function plotSeries(samples: readonly PathSample[], mode: 'ik' | 'fk', robot: PathRobotSpec): PlotSeries[] {
  const closed = (p: PathSample): boolean => p.reachable;
  const series: PlotSeries[] = [];
  if (mode === 'ik') {
    robot.joints.forEach((j, i) => {
      const scale = j.unit === 'deg' ? DEG : 1;
      series.push({ key: j.key, label: j.label, unit: j.unit, values: samples.map((p) => (closed(p) ? (p.theta[i] as number) * scale : null)) });
    });
  } else {
    series.push({ key: 'x', label: 'x', unit: 'length', values: samples.map((p) => (closed(p) ? p.pose.x : null)) });
    series.push({ key: 'y', label: 'y', unit: 'length', values: samples.map((p) => (closed(p) ? p.pose.y : null)) });
    if (robot.orientation) series.push({ key: 'phi', label: 'φ', unit: 'deg', values: samples.map((p) => (closed(p) ? (p.pose.phi ?? 0) * DEG : null)) });
  }
  series.push({ key: 'inverseKappa', label: '1/κ', unit: 'ratio', values: samples.map((p) => (p.measures ? p.measures.inverseKappa : null)) });
  return series;
}

/** The least and greatest finite values of a series, or null when it has none. */
function finiteRange(values: readonly (number | null)[]): { min: number; max: number } | null {
  let min = Infinity, max = -Infinity;
  for (const v of values) {
    if (v === null || !Number.isFinite(v)) continue;
    if (v < min) min = v;
    if (v > max) max = v;
  }
  return min > max ? null : { min, max };
}

/**
 * The finite range of a series, or null when it has no value at all. A flat one (varying by less than a millionth of
 * its size: rounding noise, no line could show it) is widened by ½ each way so it has height.
 */
export function seriesRange(values: readonly (number | null)[]): { min: number; max: number } | null {
  const range = finiteRange(values);
  if (!range) return null;
  if (range.max - range.min < 1e-6 * Math.max(1, Math.abs(range.min), Math.abs(range.max))) return { min: range.min - 0.5, max: range.max + 0.5 };
  return range;
}

/** An axis of a plot: its range [min, max] (holding every value drawn), its tick values, and the decimals they need. */
export type PlotAxis = { min: number; max: number; ticks: number[]; digits: number };

/** Steps of 1, 2, 2.5 and 5 times a power of ten: ticks a reader adds up at a glance. */
const NICE_STEPS = [1, 2, 2.5, 5, 10];
/** Angle steps past 5°, so ±180° and the right angles are ticks. */
const DEGREE_STEPS = [10, 15, 30, 45, 90, 180, 360];

/** The tick step for `raw` units per interval, and the decimals its ticks need (2.5 → 1, 0.25 → 2, 20 → 0). */
function niceStep(raw: number, unit: PlotSeries['unit']): { step: number; digits: number } {
  if (unit === 'deg' && raw > 5) return { step: DEGREE_STEPS.find((k) => k >= raw) ?? 360, digits: 0 };
  const power = 10 ** Math.floor(Math.log10(raw));
  const k = NICE_STEPS.find((n) => n * power >= raw * (1 - 1e-12)) ?? 10;
  const step = k * power;
  return { step, digits: Math.max(0, (k === 2.5 ? 1 : 0) - Math.floor(Math.log10(step) + 1e-9)) };
}

/**
 * The value axis of a plot (issue 20 §5): every finite value lies inside [min, max], whose ends are ticks about
 * `intervals` steps of 1, 2, 2.5 or 5 (of 10°…90° for angles) apart; 1/κ (`ratio`) starts at 0, and ends at 1 at most
 * when its values do. Null when the series has no value at all.
 */
export function plotAxis(values: readonly (number | null)[], unit: PlotSeries['unit'], intervals = 3): PlotAxis | null {
  // 1/κ is measured from 0 (a singularity) up: a plot starting elsewhere would make a dip look like a singularity.
  const range = unit === 'ratio' ? finiteRange(values) : seriesRange(values);
  if (!range) return null;
  let { min: lo, max: hi } = range;
  if (unit === 'ratio') {
    lo = Math.min(0, lo);
    if (hi - lo < 1e-9) hi = lo + 1;
  }
  const { step, digits } = niceStep((hi - lo) / intervals, unit);
  // A value a rounding error past a tick (0.30000000000000004 for 0.3) does not add a step; the ends still hold it.
  const first = Math.floor(lo / step + 1e-9), last = Math.ceil(hi / step - 1e-9);
  const ticks = Array.from({ length: last - first + 1 }, (_, k) => (first + k) * step);
  if (unit === 'ratio' && hi <= 1) while ((ticks.at(-1) as number) > 1 + 1e-12) ticks.pop();
  const min = Math.min(lo, ticks[0] as number), max = Math.max(hi, ticks.at(-1) as number);
  ticks[0] = min;
  ticks[ticks.length - 1] = max;
  return { min, max, ticks, digits };
}

/** The s axis of every plot: s ∈ [0, 1] in quarters where the plot is wide enough for five labels, else halves. */
export const sTicks = (width: number): number[] => (width >= 200 ? [0, 0.25, 0.5, 0.75, 1] : [0, 0.5, 1]);

/** A typed end φ in degrees, with either decimal mark ("12,5", "−30"), or null when it is not a plain number. */
export function readEndPhi(text: string): number | null {
  const t = text.trim().replace('\u2212', '-').replace(',', '.');
  return /^[+-]?(\d+\.?\d*|\.\d+)$/.test(t) ? Number(t) : null;
}
