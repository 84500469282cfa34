// What "Go around the cusp" says in the lab's notice (issue 20 §1), in the numbers the student saw: the root and its φ before and after at the same joints (cranks or leg lengths), that det A kept its sign, and how close the path came to a singularity — or why nothing moved, or that it was stopped.
import { CUSP_LOOP_MIN_TYPE2 } from '../core/sliceCuspLoop';
import { wrapAngle } from '../core/vec';
import { fill } from '../i18n/en';
import type { SliceWords } from '../i18n/sliceWords';
import { formatFixed } from '../view/formatNumber';
import { SAME_SOLUTION, type CuspPlan, type CuspRunPlan } from './cuspPlan';
import type { CuspRunResult } from './cuspRun';

const DEG = Math.PI / 180;

/** The words and the number format of the lab's language; `jointText` says a joint value (degrees of a crank, degreesText, unless given). */
export type CuspSpeech = { words: SliceWords; locale: string; jointText?: (locale: string, v: number) => string };

/** Degrees with one decimal in the lab's format, a typographic minus. */
export const degreesText = (locale: string, radians: number): string => formatFixed(locale, wrapAngle(radians) / DEG, 1).replace('-', '−');

/** A positive number to two significant digits (0.015, 0.13, 0.50). */
export function twoDigits(locale: string, v: number): string {
  if (!(v > 0) || !Number.isFinite(v)) return formatFixed(locale, 0, 1);
  return formatFixed(locale, v, Math.min(8, Math.max(0, 1 - Math.floor(Math.log10(v)))));
}

/** The closest approach as the notice says it: 1/κ to two digits, and κ (whole above 10). */
function closest(locale: string, inverseKappa: number): { inverseKappa: string; kappa: string } {
  const kappa = 1 / inverseKappa;
  return { inverseKappa: twoDigits(locale, inverseKappa), kappa: kappa >= 10 ? formatFixed(locale, kappa, 0) : formatFixed(locale, kappa, 1) };
}

type Refusal = Extract<CuspPlan, { kind: 'complex' | 'unreachable' | 'middle' }>;

/** Why nothing moved: the shown root (slot `pressSlot`) cannot be taken round this cusp (the slice draws the loop, the way to it and where that fails). */
export function cuspRefusalMessage(say: CuspSpeech, plan: Refusal, pressSlot: number): string {
  const { words, locale } = say;
  const d = (r: number): string => degreesText(locale, r);
  const root = String(pressSlot + 1);
  if (plan.kind === 'complex') return fill(words.cuspComplex, { root });
  const start = plan.loop.points[0] as readonly [number, number];
  if (plan.kind === 'middle') return fill(words.cuspMiddle, { root, phi: d(plan.startPhi), phiA: d(plan.loop.startPhi), phiB: d(plan.loop.endPhi) });
  const joint = say.jointText ?? degreesText;
  const at = { t1: joint(locale, start[0]), t2: joint(locale, start[1]) };
  const detour = plan.detour === 'theta1-first' ? words.cuspDetourTheta1 : plan.detour === 'theta2-first' ? words.cuspDetourTheta2 : words.cuspDetourNone;
  const failure = plan.failure === 'meets' ? words.cuspFailureMeets : plan.failure === 'complex' ? words.cuspFailureComplex : words.cuspFailureNear;
  return fill(words.cuspUnreachable, { root, failure, detour: fill(detour, at) });
}

/** The two solutions the cusp exchanges, as numbered on screen at the loop's start (slot −1 where none is found). */
export type ExchangedRoots = { a: number; phiA: number; b: number; phiB: number };

/**
 * What the run did, from what was measured on the way (not from the plan): stopped; failed (the followed root turned
 * complex, det A changed sign or came below 0.001, or it lost its number); or a loop that brought it back as another
 * solution or as itself.
 */
export function cuspOutcome(run: CuspRunResult): 'stopped' | 'failed' | 'other' | 'itself' {
  if (run.outcome === 'stopped') return 'stopped';
  const turned = Math.abs(wrapAngle(run.endPhi - run.startPhi));
  if (!run.allReal || !run.signKept || !(run.minType2 >= CUSP_LOOP_MIN_TYPE2) || !Number.isFinite(turned) || run.endSlot !== run.startSlot) return 'failed';
  return turned > SAME_SOLUTION ? 'other' : 'itself';
}

/** The notice for a run: a loop is claimed only when one was made (cuspOutcome). */
export function cuspRunMessage(say: CuspSpeech, plan: CuspRunPlan, run: CuspRunResult, exchanged: ExchangedRoots): string {
  const { words, locale } = say;
  const d = (r: number): string => degreesText(locale, r);
  const outcome = cuspOutcome(run);
  if (outcome === 'stopped') return fill(words.cuspStopped, { root: String(run.endSlot + 1), phi: d(run.endPhi) });
  if (outcome === 'failed') return words.cuspLoopFailed;
  // After a straight move to the loop's start the notice also gives φ where the student pressed.
  const moved = plan.loopFrom > 0;
  const common = { root: String(run.endSlot + 1), phiPress: d(run.pressPhi), phiFrom: d(run.startPhi), phiTo: d(run.endPhi), ...closest(locale, run.minInverseKappa) };
  if (outcome === 'other') return fill(moved ? words.cuspLoopDoneMoved : words.cuspLoopDone, common);
  const slot = (s: number): string => (s >= 0 ? String(s + 1) : '?');
  return fill(moved ? words.cuspLoopItselfMoved : words.cuspLoopItself, { ...common, a: slot(exchanged.a), phiA: d(exchanged.phiA), b: slot(exchanged.b), phiB: d(exchanged.phiB) });
}
