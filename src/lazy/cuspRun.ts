// "Go around the cusp" as it runs (issue 20 §1): drives the lab's model through a plan's vertices over a few seconds, measuring the followed solution (real, |det A| and its sign, 1/κ, by the robot's core: sliceRobot.ts) at every step, until the end or until it is stopped.
//
// Every move is model.setJoints, the same continuity tracking a drag uses, so the slots keep their numbers; the caller
// makes the whole run one gesture (one undo step) and stops it on any input.
import type { LegsTriangleModel } from '../model/legsTriangleModel';
import type { Angles, CuspRunPlan } from './cuspPlan';
import type { SliceRobot } from './sliceRobot';

/** Time for the loop itself (ms): slow enough to follow the discs and the robot. */
export const LOOP_MS = 5000;
/** The straight move to the loop's start takes the loop's pace, within these bounds (ms). */
const APPROACH_MS = { min: 700, max: 3000 };
/**
 * The most run time one frame advances (ms): a slow or busy device slows the run down instead of skipping through it,
 * so the student sees every part of the move (at least 14 frames of the shortest approach, 100 of the loop).
 */
const MAX_FRAME_MS = 50;

export type CuspRunResult = {
  /** 'done': the loop was completed; 'stopped': an input stopped it where it was. */
  outcome: 'done' | 'stopped';
  /** The followed solution at the press: its slot and φ. */
  pressSlot: number;
  pressPhi: number;
  /** At the loop's start (NaN and −1 when stopped before it). */
  startSlot: number;
  startPhi: number;
  /** Where the run ended (the loop's end, or where it was stopped). */
  endSlot: number;
  endPhi: number;
  /** The followed solution was real at every step. */
  allReal: boolean;
  /** Smallest |det A| (normalised rows) and 1/κ of the followed solution over every step, and whether det A kept the sign it had at the press. */
  minType2: number;
  minInverseKappa: number;
  type2Sign: 1 | -1 | 0;
  signKept: boolean;
};

export type CuspRunDeps<G> = {
  model: LegsTriangleModel<G>;
  /** The next animation frame (the page's requestAnimationFrame), with its time stamp (ms). */
  frame: (task: (now: number) => void) => void;
  /** Moves the joints (model.setJoints, told apart by the caller from the student's own changes). */
  move: (theta: [number, number, number]) => void;
  /** After each frame's moves (the slice's handle follows). */
  onStep: () => void;
  /** The loop's start was reached (marks its "before"). */
  onLoopStart: () => void;
  /** The run is over, either way. */
  onEnd: (result: CuspRunResult) => void;
};

/** Arc length of a polyline of the slice, cumulative per vertex. */
function cumulative(path: readonly Angles[]): number[] {
  const out = [0];
  for (let k = 1; k < path.length; k++) {
    const a = path[k - 1] as Angles, b = path[k] as Angles;
    out.push((out[k - 1] as number) + Math.hypot(b[0] - a[0], b[1] - a[1]));
  }
  return out;
}

/** Runs `plan` on the model from the next frame; returns stop(), which ends it where it is (no later move). */
export function runCuspPlan<G, C>(robot: SliceRobot<G, C>, plan: CuspRunPlan<C>, deps: CuspRunDeps<G>): { stop: () => void } {
  const { model } = deps;
  const g = model.state.geometry;
  const theta3 = model.joints[2];
  const path = plan.path;
  const lengths = cumulative(path);
  const loopStartLength = lengths[plan.loopFrom] as number;
  const total = lengths[lengths.length - 1] as number;
  // The loop in LOOP_MS; the move before it at the same pace, bounded.
  const pace = (total - loopStartLength) / LOOP_MS;
  const approachMs = plan.loopFrom === 0 ? 0 : Math.min(APPROACH_MS.max, Math.max(APPROACH_MS.min, loopStartLength / Math.max(pace, 1e-12)));
  const lengthAt = (ms: number): number =>
    ms < approachMs ? (loopStartLength * ms) / approachMs : Math.min(total, loopStartLength + ((total - loopStartLength) * (ms - approachMs)) / LOOP_MS);

  const press = model.chosenRoot;
  const result: CuspRunResult = {
    outcome: 'stopped',
    pressSlot: model.chosenSlot,
    pressPhi: press?.phi.re ?? Number.NaN,
    startSlot: -1,
    startPhi: Number.NaN,
    endSlot: model.chosenSlot,
    endPhi: press?.phi.re ?? Number.NaN,
    allReal: true,
    minType2: Infinity,
    minInverseKappa: Infinity,
    type2Sign: 0,
    signKept: true,
  };
  const measure = (): void => {
    const root = model.chosenRoot;
    result.endSlot = model.chosenSlot;
    result.endPhi = root?.phi.re ?? Number.NaN;
    if (root?.real !== true) {
      result.allReal = false;
      return;
    }
    // A real root's pose closes every loop: the posture drawn.
    const pose = root.pose;
    const joints = model.joints;
    const type2 = robot.type2(g, joints, pose);
    const sign = type2 > 0 ? 1 : type2 < 0 ? -1 : 0;
    if (result.type2Sign === 0) result.type2Sign = sign;
    else if (sign !== result.type2Sign) result.signKept = false;
    result.minType2 = Math.min(result.minType2, Math.abs(type2));
    result.minInverseKappa = Math.min(result.minInverseKappa, 1 / robot.conditionNumber(g, joints, pose));
  };
  measure();

  let over = false;
  let t0 = -1;
  /** The run's own clock (ms since its first frame), advanced by at most MAX_FRAME_MS per frame. */
  let runMs = 0;
  let lastNow = 0;
  /** Index of the last vertex the model was moved to. */
  let reached = 0;
  const moveTo = (a: Angles): void => {
    deps.move([a[0], a[1], theta3]);
    measure();
  };
  const passVertex = (k: number): void => {
    moveTo(path[k] as Angles);
    reached = k;
    if (k === plan.loopFrom) {
      result.startSlot = model.chosenSlot;
      result.startPhi = model.chosenRoot?.phi.re ?? Number.NaN;
      deps.onLoopStart();
    }
  };
  const finish = (outcome: CuspRunResult['outcome']): void => {
    if (over) return;
    over = true;
    result.outcome = outcome;
    deps.onEnd(result);
  };
  const frame = (now: number): void => {
    if (over) return;
    if (t0 < 0) {
      t0 = now;
      lastNow = now;
      // At the loop's start already: the "before" is the press.
      if (plan.loopFrom === 0) passVertex(0);
    }
    runMs += Math.min(MAX_FRAME_MS, Math.max(0, now - lastNow));
    lastNow = now;
    const s = lengthAt(runMs);
    // Through every vertex passed since the last frame (the planned polyline exactly), then to the point between two.
    while (reached + 1 < path.length && (lengths[reached + 1] as number) <= s) passVertex(reached + 1);
    if (reached + 1 < path.length) {
      const a = path[reached] as Angles, b = path[reached + 1] as Angles;
      const span = (lengths[reached + 1] as number) - (lengths[reached] as number);
      const u = span > 0 ? (s - (lengths[reached] as number)) / span : 0;
      if (u > 0) moveTo([a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1])]);
    }
    deps.onStep();
    if (reached === path.length - 1) finish('done');
    else deps.frame(frame);
  };
  deps.frame(frame);
  return {
    stop: () => {
      finish('stopped');
    },
  };
}
