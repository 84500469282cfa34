// The pure logic of issue 13's path tool: a new path from the current posture, s → sample lookup, steps that stop at events, playback advance, and the series the plots draw.
import type { PathEvent, PathSample, PathShape, Vec2 } from '../core';
import type { PathDefinition } from './pathQuery';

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
 * What the plots draw over s: the crank angles in inverse mode, the pose in forward mode (φ for the 3RRR), and 1/κ;
 * null where the tracked posture does not close (a gap in the plot, never NaN).
 */
export function plotSeries(samples: readonly PathSample[], mode: 'ik' | 'fk', robot: 'five-bar' | '3rrr'): PlotSeries[] {
  const closed = (p: PathSample): boolean => p.reachable;
  const series: PlotSeries[] = [];
  if (mode === 'ik') {
    const count = robot === '3rrr' ? 3 : 2;
    for (let i = 0; i < count; i++) {
      series.push({ key: `theta${String(i + 1)}`, label: `θ${String(i + 1)}`, unit: 'deg', values: samples.map((p) => (closed(p) ? (p.theta[i] as number) * DEG : null)) });
    }
  } else {
    series.push({ key: 'x', label: 'x', unit: 'length', values: samples.map((p) => (closed(p) ? p.pose.x : null)) });
    series.push({ key: 'y', label: 'y', unit: 'length', values: samples.map((p) => (closed(p) ? p.pose.y : null)) });
    if (robot === '3rrr') series.push({ key: 'phi', label: 'φ', unit: 'deg', values: samples.map((p) => (closed(p) ? (p.pose.phi ?? 0) * DEG : null)) });
  }
  series.push({ key: 'inverseKappa', label: '1/κ', unit: 'ratio', values: samples.map((p) => (p.measures ? p.measures.inverseKappa : null)) });
  return series;
}

/** The finite range of a series (a flat one widened so it has height), or null when it has no value at all. */
export function seriesRange(values: readonly (number | null)[]): { min: number; max: number } | null {
  let min = Infinity, max = -Infinity;
  for (const v of values) {
    if (v === null || !Number.isFinite(v)) continue;
    if (v < min) min = v;
    if (v > max) max = v;
  }
  if (min > max) return null;
  if (max - min < 1e-9) return { min: min - 0.5, max: max + 0.5 };
  return { min, max };
}
