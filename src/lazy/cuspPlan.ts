// "Go around the cusp", planned before anything moves (issue 20 §1): which loop, which way round, and the straight move of the slice's two joints (the 3RRR's (θ1, θ2), the 3-RPR's (ρ1, ρ2)) to its start, all followed from the solution on screen by the robot's core root follower (sliceRobot.ts), or why that solution cannot make it.
//
// The plan changes nothing: it follows the shown solution (by continuity, as a drag would) along the straight move to
// the loop's start and then round the loop, counter-clockwise first and clockwise if it must (a solution the cusp
// exchanges goes round one way only: the other way it meets the horn's middle solution). The animation (cuspRun.ts)
// then drives the model along exactly the planned vertices, so the lab's own tracker makes the same moves.
import { CUSP_LOOP_MIN_TYPE2 } from '../core/sliceCuspLoop';
import type { SliceRootFollowing } from '../core/sliceRootFollow';
import { wrapAngle } from '../core/vec';
import type { Triple } from '../model/legsTriangleModel';
import type { Pair, SliceCuspLoop, SliceRobot } from './sliceRobot';

const DEG = Math.PI / 180;
/** The 3RRR's largest step between two vertices of the straight move (radians): a drag's pace, well inside the follower's own steps (SliceRobot.approachStep). */
export const APPROACH_STEP = 0.25 * DEG;
/** Closer than this (joint units) the joints are at the loop's start already: no move. */
const AT_START = 1e-9;
/** Two ends of a turn closer than this (radians of φ) are the same solution. */
export const SAME_SOLUTION = 1e-3;

/** A point of the slice (named for the 3RRR's crank angles; the 3-RPR's are leg lengths). */
export type Angles = Pair;
/** How the followed solution failed on the way: it met another one (det A = 0), turned complex, or came within |det A| < 0.001. */
export type CuspFailure = 'meets' | 'complex' | 'near';
/** A drag that does get the shown solution to the loop's start: θ1 first then θ2, or θ2 first. */
export type CuspDetour = 'theta1-first' | 'theta2-first';

export type CuspPlan<C = unknown> =
  /** The slice has no cusp with a loop around it. */
  | { kind: 'none' }
  /** The shown solution is complex: there is no robot to take round. */
  | { kind: 'complex'; loop: SliceCuspLoop<C>; press: Angles }
  /** The shown solution cannot reach the loop's start along the straight move; `failAt` is the first vertex it fails at. */
  | { kind: 'unreachable'; loop: SliceCuspLoop<C>; press: Angles; approach: Angles[]; failAt: Angles; failure: CuspFailure; detour: CuspDetour | null }
  /** At the loop's start the followed solution meets another one whichever way round (the horn's middle solution). */
  | { kind: 'middle'; loop: SliceCuspLoop<C>; press: Angles; approach: Angles[]; startPhi: number }
  | CuspRunPlan<C>;

export type CuspRunPlan<C = unknown> = {
  kind: 'run';
  loop: SliceCuspLoop<C>;
  press: Angles;
  /** Every vertex the joints pass through: the straight move (from the press, when there is one), then the loop. */
  path: Angles[];
  /** Index in `path` of the loop's start (0 when the cranks were there already). */
  loopFrom: number;
  /** 1: counter-clockwise in the slice (the loop's own sense), −1: clockwise. */
  direction: 1 | -1;
  /** φ of the followed solution at the loop's start, and at its end (the same joints). */
  startPhi: number;
  endPhi: number;
  /** It comes back as another solution (one of the two the cusp exchanges), not as itself. */
  exchanged: boolean;
};

/** The straight move of the slice's point from `a` to `b` within the slice's box (a drag there cannot wrap), vertices ≤ `step` apart. */
export function straightMove(a: Angles, b: Angles, step = APPROACH_STEP): Angles[] {
  const d1 = b[0] - a[0], d2 = b[1] - a[1];
  const n = Math.max(1, Math.ceil(Math.max(Math.abs(d1), Math.abs(d2)) / step));
  const points: Angles[] = [];
  for (let k = 0; k < n; k++) points.push([a[0] + (d1 * k) / n, a[1] + (d2 * k) / n]);
  points.push([b[0], b[1]]);
  return points;
}

const good = (f: SliceRootFollowing): boolean => f.tracked && f.real && f.minType2 >= CUSP_LOOP_MIN_TYPE2;
const failureOf = (f: SliceRootFollowing): CuspFailure => (!f.tracked ? 'meets' : !f.real ? 'complex' : 'near');
const lastPhi = (f: SliceRootFollowing): number => f.phi[f.phi.length - 1] as number;

/**
 * The plan for the solution at φ = `phi` (real or not) shown at the joints `theta`: the loop about the cusp nearest
 * the slice's point, reached by a straight move and gone round the way that keeps the followed solution real with
 * |det A| ≥ 0.001 all along, or the reason it cannot be.
 */
export function planCuspRun<G, C>(robot: SliceRobot<G, C>, g: G, theta: Triple<number>, phi: number, real: boolean): CuspPlan<C> {
  const [t1, t2, theta3] = theta;
  const cusp = robot.nearestCusp(g, theta3, t1, t2);
  const loop = cusp ? robot.cuspLoop(g, theta3, cusp) : null;
  if (!loop) return { kind: 'none' };
  const press: Angles = [t1, t2];
  if (!real) return { kind: 'complex', loop, press };
  const start = loop.points[0] as Angles;
  const gap = robot.periodic ? Math.hypot(wrapAngle(start[0] - t1), wrapAngle(start[1] - t2)) : Math.hypot(start[0] - t1, start[1] - t2);
  const atStart = gap < AT_START;
  const step = robot.approachStep(g);
  const approach = atStart ? [] : straightMove(press, start, step);
  let startPhi = phi;
  if (!atStart) {
    const followed = robot.followRoot(g, theta3, approach, phi);
    if (!good(followed)) {
      // The first vertex where it fails: every prefix of a good move is good, so a bisection finds it.
      let lo = 0, hi = approach.length - 1, failed = followed;
      while (hi - lo > 1) {
        const mid = (lo + hi) >> 1;
        const f = robot.followRoot(g, theta3, approach.slice(0, mid + 1), phi);
        if (good(f)) lo = mid;
        else {
          hi = mid;
          failed = f;
        }
      }
      return { kind: 'unreachable', loop, press, approach, failAt: approach[hi] as Angles, failure: failureOf(failed), detour: detourTo(robot, g, theta3, press, loop, phi, step) };
    }
    startPhi = lastPhi(followed);
  }
  const counter: Angles[] = loop.points;
  for (const direction of [1, -1] as const) {
    const points = direction === 1 ? counter : [...counter].reverse();
    const round = robot.followRoot(g, theta3, points, startPhi);
    if (!good(round)) continue;
    const endPhi = lastPhi(round);
    const path = atStart ? points : [...approach.slice(0, -1), ...points];
    return { kind: 'run', loop, press, path, loopFrom: atStart ? 0 : approach.length - 1, direction, startPhi, endPhi, exchanged: Math.abs(wrapAngle(endPhi - startPhi)) > SAME_SOLUTION };
  }
  return { kind: 'middle', loop, press, approach, startPhi };
}

/** A two-leg drag (one joint, then the other) on which the solution at φ stays real and arrives as one the cusp exchanges; null if neither does. */
function detourTo<G, C>(robot: SliceRobot<G, C>, g: G, theta3: number, press: Angles, loop: SliceCuspLoop<C>, phi: number, step: number): CuspDetour | null {
  const start = loop.points[0] as Angles;
  const legs: [CuspDetour, Angles][] = [
    ['theta1-first', [start[0], press[1]]],
    ['theta2-first', [press[0], start[1]]],
  ];
  for (const [detour, corner] of legs) {
    const path = [...straightMove(press, corner, step).slice(0, -1), ...straightMove(corner, start, step)];
    const f = robot.followRoot(g, theta3, path, phi);
    const end = lastPhi(f);
    const exchanged = Math.abs(wrapAngle(end - loop.startPhi)) < SAME_SOLUTION || Math.abs(wrapAngle(end - loop.endPhi)) < SAME_SOLUTION;
    if (good(f) && exchanged) return detour;
  }
  return null;
}
