// Tracks a robot along a sampled path and locates its events in s (issue 13 §2): the same sample loop and bisection for both robots and both modes.
import type { Sign } from './chains';
import { MAX_PATH_SAMPLES } from './paths';
import { assertFinite } from './validate';
import { signOf } from './vec';

/** P (five-bar: no φ) or the platform pose G, φ (3RRR; the real parts for a complex forward root). */
export type PathPose = { x: number; y: number; phi?: number };

/** Singularity measures of a closed posture (fiveBarJacobians / threeRRRJacobians) and its dexterity 1/κ ∈ [0, 1]. */
export type PathMeasures = { type1: readonly number[]; type2: number; inverseKappa: number };

/** The tracked posture at one s. */
export type PathSample = {
  s: number;
  /** Where the gripper or platform is: the path's target in inverse mode, the tracked solution in forward mode. */
  pose: PathPose;
  /** Crank angles in (−π, π]; where a chain cannot reach (inverse mode) its angle at the last sample it reached. */
  theta: readonly number[];
  /** All loops close. */
  reachable: boolean;
  /** Five-bar assembly mode: the tracked one in forward mode, the posture's in inverse mode; null when open or for the 3RRR. */
  assemblyMode: Sign | null;
  /** Working modes: the tracked ones in inverse mode, the posture's in forward mode; null when open in forward mode. */
  workingModes: readonly Sign[] | null;
  /** Im φ of the tracked 3RRR forward root (0 when real and for every other case). */
  phiIm: number;
  /** Null when the posture is open. */
  measures: PathMeasures | null;
};

export type PathEventKind = 'exit' | 'entry' | 'type1' | 'type2';

/**
 * `exit` / `entry`: the tracked posture stops / starts closing (the path leaves / enters the workspace, or a forward
 * solution meets another and turns complex); `type1` (with its `chain`, 0-based) and `type2`: a sign change of that
 * measure of the tracked posture. `sample` is the posture at `s` (on the closed side for exit and entry).
 */
export type PathEvent = { s: number; kind: PathEventKind; chain: number | null; sample: PathSample };

export type TrackedPath = { samples: PathSample[]; events: PathEvent[] };

/** The tracked posture at s, continued from `from` (a sample of the same path at a smaller s, or null at the start). */
export type PathSolver = (s: number, from: PathSample | null) => PathSample;

/** Events are bracketed to this width in s (the issue asks for 1e-9). */
export const EVENT_TOLERANCE = 1e-10;

/**
 * Samples the path at `parameters` (finite, non-decreasing: an imported file's s), each continued from the one before,
 * and finds its events. RangeError naming the first bad parameter, or for more than MAX_PATH_SAMPLES of them.
 */
export function trackedPath(solve: PathSolver, parameters: readonly number[]): TrackedPath {
  if (parameters.length > MAX_PATH_SAMPLES) throw new RangeError(`parameters must hold at most ${MAX_PATH_SAMPLES} values (got ${parameters.length})`);
  parameters.forEach((s, k) => {
    assertFinite(s, `parameters[${k}]`);
    if (k > 0 && s < (parameters[k - 1] as number)) throw new RangeError(`parameters[${k}] must not be less than parameters[${k - 1}]`);
  });
  const samples: PathSample[] = [];
  let previous: PathSample | null = null;
  for (const s of parameters) {
    previous = solve(s, previous);
    samples.push(previous);
  }
  return { samples, events: pathEvents(solve, samples) };
}

/** A predicate that holds at lo and not at hi (or the reverse), narrowed by bisection; the last closed side is kept. */
function bisect(solve: PathSolver, lo: PathSample, hi: number, same: (p: PathSample) => boolean): { lo: PathSample; hi: PathSample } {
  let a = lo;
  let b = solve(hi, lo);
  while (b.s - a.s > EVENT_TOLERANCE) {
    const mid = solve(0.5 * (a.s + b.s), a);
    if (same(mid)) a = mid;
    else b = mid;
  }
  return { lo: a, hi: b };
}

const measureSign = (m: PathMeasures | null, pick: (m: PathMeasures) => number): Sign | 0 => (m ? signOf(pick(m)) : 0);

/**
 * Events between consecutive samples: a change of `reachable`, and a sign change of a type-1 or type-2 measure between
 * two closed samples, each bisected on the continuous tracked posture (continued from the closed side). Two events of
 * one kind within one sample interval cancel and are not seen: sample finely enough for the path's features.
 */
export function pathEvents(solve: PathSolver, samples: readonly PathSample[]): PathEvent[] {
  const events: PathEvent[] = [];
  for (let k = 1; k < samples.length; k++) {
    const a = samples[k - 1] as PathSample, b = samples[k] as PathSample;
    if (a.reachable !== b.reachable) {
      const { lo, hi } = bisect(solve, a, b.s, (p) => p.reachable === a.reachable);
      const closed = a.reachable ? lo : hi;
      events.push({ s: closed.s, kind: a.reachable ? 'exit' : 'entry', chain: null, sample: closed });
      continue;
    }
    const ma = a.measures, mb = b.measures;
    if (!ma || !mb) continue;
    // Most sample pairs change nothing: compare the signs before building any closure.
    let changed = signOf(ma.type2) !== signOf(mb.type2);
    for (let i = 0; i < ma.type1.length && !changed; i++) changed = signOf(ma.type1[i] as number) !== signOf(mb.type1[i] as number);
    if (!changed) continue;
    const found: PathEvent[] = [];
    const probe = (kind: 'type1' | 'type2', chain: number | null, pick: (m: PathMeasures) => number): void => {
      const sign = measureSign(ma, pick);
      if (sign === measureSign(mb, pick)) return;
      // A measure changes sign only through 0 while the posture stays closed; if it opens in between, an exit/entry pair hides there.
      const { lo, hi } = bisect(solve, a, b.s, (p) => measureSign(p.measures, pick) === sign);
      const at = solve(0.5 * (lo.s + hi.s), lo);
      found.push({ s: at.s, kind, chain, sample: at });
    };
    ma.type1.forEach((_, i) => {
      probe('type1', i, (m) => m.type1[i] as number);
    });
    probe('type2', null, (m) => m.type2);
    events.push(...found.sort((p, q) => p.s - q.s));
  }
  return events;
}
