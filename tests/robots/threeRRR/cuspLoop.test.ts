// "Go around the cusp" without a page (issue 20 §1): the plan (which loop, which way round, the straight move to its start, or why not), the run on the lab's own model (continuity checked by the test's own follower on the forward solver), two loops back to the first solution, a stop, and the notice's words and numbers.
import { describe, expect, test } from 'vitest';
import { threeRRRConditionNumber, threeRRRForward, threeRRRJacobians, wrapAngle, type ThreeRRRCusp, type ThreeRRRGeometry } from '../../../src/core';
import { cuspRefusalMessage, cuspRunMessage, twoDigits } from '../../../src/lazy/cuspMessage';
import { APPROACH_STEP, planCuspRun, type Angles, type CuspPlan, type CuspRunPlan } from '../../../src/lazy/cuspPlan';
import { LOOP_MS, runCuspPlan, type CuspRunResult } from '../../../src/lazy/cuspRun';
import { sliceWords } from '../../../src/i18n/sliceWords';
import { THREE_RRR_SLICE } from '../../../src/robots/threeRRR/lazy/threeRRRSliceRobot';
import { ThreeRRRModel } from '../../../src/robots/threeRRR/model/ThreeRRRModel';
import { THREE_RRR_PRESETS } from '../../../src/robots/threeRRR/model/threeRRRPresets';
import type { Triple } from '../../../src/robots/threeRRR/model/threeRRRPosture';

const DEG = Math.PI / 180;
const preset = THREE_RRR_PRESETS.find((p) => p.id === 'cusp');
if (!preset) throw new Error('no cusp preset');
const CUSP = preset.state;
const G = CUSP.geometry;
const THETA3 = CUSP.theta[2];

/** A model of the cusp preset at (θ1, θ2) on the real root nearest φ (degrees). */
function modelAt(t1: number, t2: number, phiDeg: number): ThreeRRRModel {
  const m = new ThreeRRRModel(CUSP);
  m.apply({ theta: [t1, t2, THETA3], rootPhi: { re: phiDeg * DEG, im: 0 } });
  return m;
}

const planFor = (m: ThreeRRRModel): CuspPlan<ThreeRRRCusp> => planCuspRun(THREE_RRR_SLICE, m.state.geometry, m.state.theta, m.chosenRoot?.phi.re ?? NaN, m.chosenRoot?.real === true);

function expectRun(plan: CuspPlan<ThreeRRRCusp>): CuspRunPlan<ThreeRRRCusp> {
  if (plan.kind !== 'run') throw new Error(`planned ${plan.kind}, not a run`);
  return plan;
}

type Moved = { theta: Triple<number>; phi: number; slot: number };

/** Runs a plan on the model to its end with 60 fake frames a second; returns the result and every move the model made. */
function runToEnd(m: ThreeRRRModel, plan: CuspRunPlan<ThreeRRRCusp>, stopAfterMs = Infinity, frameMs = 1000 / 60): { run: CuspRunResult; moves: Moved[]; frames: number } {
  const queue: ((now: number) => void)[] = [];
  const moves: Moved[] = [];
  const ended: { result: CuspRunResult | null } = { result: null };
  const run = runCuspPlan(THREE_RRR_SLICE, plan, {
    model: m,
    frame: (task) => queue.push(task),
    move: (theta) => {
      m.setTheta(theta);
      moves.push({ theta: [...m.state.theta], phi: m.chosenRoot?.phi.re ?? NaN, slot: m.chosenSlot });
    },
    onStep: () => undefined,
    onLoopStart: () => undefined,
    onEnd: (r) => {
      ended.result = r;
    },
  });
  let now = 1000, frames = 0;
  while (queue.length > 0 && frames < 10_000) {
    const task = queue.shift() as (now: number) => void;
    if (now - 1000 >= stopAfterMs) {
      run.stop();
      // A frame already asked for does nothing once stopped.
      task(now);
      break;
    }
    task(now);
    now += frameMs;
    frames++;
  }
  if (!ended.result) throw new Error('the run did not end');
  return { run: ended.result, moves, frames };
}

/**
 * The test's own continuation on the forward solver: from the real root nearest φ0 at `from`, small steps along the
 * straight line to `to`, each step to the root nearest the last one in φ (complex plane) and G, halved until that
 * root is at most a fifth as far as the next nearest; `real`: real at every step.
 */
function followLine(g: ThreeRRRGeometry, theta3: number, from: Angles, to: Angles, phi0: number): { phi: number; x: number; y: number; real: boolean } {
  const roots = (t: Angles) => threeRRRForward(g, [t[0], t[1], theta3]);
  let last = roots(from).filter((r) => r.real).reduce((a, b) => (Math.abs(wrapAngle(b.phi.re - phi0)) < Math.abs(wrapAngle(a.phi.re - phi0)) ? b : a));
  const scale = Math.max(g.h, g.b1, g.b2, g.b3);
  let done = 0, h = 0.02, allReal = last.real;
  while (done < 1) {
    const next = Math.min(1, done + h);
    const at: Angles = [from[0] + next * (to[0] - from[0]), from[1] + next * (to[1] - from[1])];
    const ranked = roots(at)
      .map((r) => ({ r, d: Math.hypot(wrapAngle(r.phi.re - last.phi.re), r.phi.im - last.phi.im, (r.pose.x - last.pose.x) / scale, (r.pose.y - last.pose.y) / scale) }))
      .sort((a, b) => a.d - b.d);
    const [best, second] = ranked as [(typeof ranked)[number], (typeof ranked)[number]];
    if (best.d > 0.2 * second.d && h > 1e-9) {
      h /= 2;
      continue;
    }
    last = best.r;
    allReal &&= last.real;
    done = next;
    h = Math.min(0.02, 2 * h);
  }
  return { phi: last.phi.re, x: last.pose.x, y: last.pose.y, real: allReal };
}

describe('the plan', () => {
  test('at the cusp preset: the loop from where the robot is, counter-clockwise, to the other outer solution (README: −61.4° → −22.5°)', () => {
    const m = new ThreeRRRModel(CUSP);
    const plan = expectRun(planFor(m));
    expect(plan.loopFrom).toBe(0);
    expect(plan.direction).toBe(1);
    expect(plan.exchanged).toBe(true);
    expect(plan.startPhi / DEG).toBeCloseTo(-61.4, 1);
    expect(plan.endPhi / DEG).toBeCloseTo(-22.55, 2);
    expect(plan.loop.cusp.theta1 / DEG).toBeCloseTo(7.47, 2);
    expect(plan.loop.cusp.theta2 / DEG).toBeCloseTo(-153.82, 2);
    expect(plan.loop.radius / DEG).toBeCloseTo(8, 9);
  });

  test('on the solution the loop ends on, it goes round the other way (clockwise) and back to the first', () => {
    const m = new ThreeRRRModel(CUSP);
    const first = expectRun(planFor(m));
    const start = first.loop.points[0] as Angles;
    const second = expectRun(planFor(modelAt(start[0], start[1], first.endPhi / DEG)));
    expect(second.direction).toBe(-1);
    expect(Math.abs(wrapAngle(second.endPhi - first.startPhi))).toBeLessThan(1e-6);
  });

  test('the middle solution of the horn is refused (it would meet another one either way), the other one goes round as itself', () => {
    const m = new ThreeRRRModel(CUSP);
    const loop = expectRun(planFor(m)).loop;
    const start = loop.points[0] as Angles;
    const real = threeRRRForward(G, [start[0], start[1], THETA3]).filter((r) => r.real).map((r) => r.phi.re);
    const others = real.filter((p) => Math.abs(wrapAngle(p - loop.startPhi)) > 1e-6 && Math.abs(wrapAngle(p - loop.endPhi)) > 1e-6);
    expect(others).toHaveLength(2);
    const kinds = others.map((p) => planFor(modelAt(start[0], start[1], p / DEG)));
    const middle = kinds.find((k) => k.kind === 'middle');
    const itself = kinds.find((k) => k.kind === 'run');
    expect(middle).toBeDefined();
    expect(itself && expectRun(itself).exchanged).toBe(false);
    // The middle one lies between the two the cusp exchanges, about the cusp's φ.
    const around = (p: number): number => wrapAngle(p - loop.cusp.phi);
    const middlePhi = middle?.kind === 'middle' ? middle.startPhi : NaN;
    expect(Math.min(around(loop.startPhi), around(loop.endPhi))).toBeLessThan(around(middlePhi));
    expect(Math.max(around(loop.startPhi), around(loop.endPhi))).toBeGreaterThan(around(middlePhi));
  });

  test('a complex shown solution is refused', () => {
    const m = new ThreeRRRModel(CUSP);
    expect(planCuspRun(THREE_RRR_SLICE, G, m.state.theta, 1, false).kind).toBe('complex');
  });

  test('away from the start: a straight move of (θ1, θ2) in steps ≤ 0.25°, then the loop; by continuity, not the nearest φ at the start', () => {
    const start = expectRun(planFor(new ThreeRRRModel(CUSP))).loop.points[0] as Angles;
    const press: Angles = [start[0] - 10 * DEG, start[1]];
    const m = modelAt(press[0], press[1], -24.7);
    const pressPhi = m.chosenRoot?.phi.re ?? NaN;
    const plan = expectRun(planFor(m));
    expect(plan.loopFrom).toBeGreaterThan(30);
    const approach = plan.path.slice(0, plan.loopFrom + 1);
    expect(approach[0]).toEqual(press);
    expect(approach[approach.length - 1]).toEqual(start);
    for (let k = 1; k < approach.length; k++) {
      const [a, b] = [approach[k - 1] as Angles, approach[k] as Angles];
      expect(Math.max(Math.abs(b[0] - a[0]), Math.abs(b[1] - a[1]))).toBeLessThanOrEqual(APPROACH_STEP * (1 + 1e-12));
      // On the line: θ2 stays.
      expect(b[1]).toBeCloseTo(start[1], 12);
    }
    const own = followLine(G, THETA3, press, start, pressPhi);
    expect(Math.abs(wrapAngle(plan.startPhi - own.phi))).toBeLessThan(1e-9);
    // A fresh solve nearest the press's φ would have taken another solution there.
    const fresh = threeRRRForward(G, [start[0], start[1], THETA3]).filter((r) => r.real).reduce((a, b) => (Math.abs(wrapAngle(b.phi.re - pressPhi)) < Math.abs(wrapAngle(a.phi.re - pressPhi)) ? b : a));
    expect(Math.abs(wrapAngle(fresh.phi.re - plan.startPhi))).toBeGreaterThan(1 * DEG);
    // This one is not exchanged by the cusp: it comes back as itself.
    expect(plan.exchanged).toBe(false);
  });

  test('a solution that meets another on the straight move is refused there, with the vertex it fails at', () => {
    const m = modelAt(-130 * DEG, 120 * DEG, -17.9);
    expect(m.chosenRoot?.real).toBe(true);
    const plan = planFor(m);
    if (plan.kind !== 'unreachable') throw new Error(`planned ${plan.kind}`);
    expect(plan.failure).toBe('meets');
    const k = plan.approach.findIndex((p) => p === plan.failAt);
    expect(k).toBeGreaterThan(0);
    // Where it fails, the number of real solutions drops: the followed one met another and the pair left the real line.
    const realCount = (p: Angles): number => threeRRRForward(G, [p[0], p[1], THETA3]).filter((r) => r.real).length;
    expect(realCount(plan.approach[k] as Angles)).toBeLessThan(realCount(plan.approach[k - 1] as Angles));
  });

  test('where one crank first, then the other, does get there, the refusal suggests that drag (checked by the test’s own continuation)', () => {
    const m = modelAt(-130 * DEG, 100 * DEG, -12.04);
    const plan = planFor(m);
    if (plan.kind !== 'unreachable') throw new Error(`planned ${plan.kind}`);
    expect(plan.detour).toBe('theta1-first');
    const start = plan.loop.points[0] as Angles;
    const corner: Angles = [start[0], plan.press[1]];
    const leg1 = followLine(G, THETA3, plan.press, corner, m.chosenRoot?.phi.re ?? NaN);
    expect(leg1.real).toBe(true);
    const leg2 = followLine(G, THETA3, corner, start, leg1.phi);
    expect(leg2.real).toBe(true);
    const exchanged = [plan.loop.startPhi, plan.loop.endPhi].map((p) => Math.abs(wrapAngle(leg2.phi - p)));
    expect(Math.min(...exchanged)).toBeLessThan(1e-6);
    const text = cuspRefusalMessage({ words: sliceWords.en, locale: 'en' }, plan, m.chosenSlot);
    expect(text).toContain(`Drag θ1 to ${(start[0] / DEG).toFixed(1).replace('-', '−')}° first, then θ2 to ${(start[1] / DEG).toFixed(1).replace('-', '−')}°.`);
  });
});

describe('the run on the lab model', () => {
  test('follows the plan vertex by vertex in about LOOP_MS, the slot kept, and ends where the plan said', () => {
    const m = new ThreeRRRModel(CUSP);
    const slot = m.chosenSlot;
    const plan = expectRun(planFor(m));
    const { run, moves, frames } = runToEnd(m, plan);
    expect(run.outcome).toBe('done');
    expect(frames * (1000 / 60)).toBeGreaterThan(LOOP_MS - 100);
    expect(frames * (1000 / 60)).toBeLessThan(LOOP_MS + 200);
    for (const v of plan.path.slice(1)) expect(moves.some((mv) => mv.theta[0] === wrapAngle(v[0]) && mv.theta[1] === wrapAngle(v[1]))).toBe(true);
    expect(moves.every((mv) => mv.slot === slot)).toBe(true);
    expect(run.startSlot).toBe(slot);
    expect(run.endSlot).toBe(slot);
    expect(Math.abs(wrapAngle(run.endPhi - plan.endPhi))).toBeLessThan(1e-9);
    expect(run.allReal).toBe(true);
    expect(run.signKept).toBe(true);
    expect(run.minType2).toBeGreaterThanOrEqual(1e-3);
    // 1/κ: the smallest of the postures passed, computed here from the model's own postures.
    expect(run.minInverseKappa).toBeGreaterThan(0);
    expect(run.minInverseKappa).toBeLessThan(1);
    const p = m.posture;
    if (!p.pose) throw new Error('no pose');
    expect(run.minInverseKappa).toBeLessThanOrEqual(1 / threeRRRConditionNumber(G, p.theta, p.pose));
    expect(Math.sign(threeRRRJacobians(G, p.theta, p.pose).type2)).toBe(run.type2Sign);
  });

  test('on a slow device (2 frames a second) the run slows down instead of skipping: 50 ms of run per frame, the same end', () => {
    const fast = runToEnd(new ThreeRRRModel(CUSP), expectRun(planFor(new ThreeRRRModel(CUSP))));
    const m = new ThreeRRRModel(CUSP);
    const slow = runToEnd(m, expectRun(planFor(m)), Infinity, 500);
    expect(slow.run.outcome).toBe('done');
    expect(slow.frames).toBeGreaterThanOrEqual(LOOP_MS / 50);
    expect(slow.frames).toBeLessThan(LOOP_MS / 50 + 3);
    expect(slow.frames).toBeLessThan(fast.frames);
    expect(slow.run.endSlot).toBe(fast.run.endSlot);
    expect(Math.abs(wrapAngle(slow.run.endPhi - fast.run.endPhi))).toBeLessThan(1e-9);
  });

  test('two loops bring the robot back to the solution it started on, at the same cranks, with the same number', () => {
    const m = new ThreeRRRModel(CUSP);
    const before = { theta: [...m.state.theta], phi: m.chosenRoot?.phi.re ?? NaN, slot: m.chosenSlot };
    const first = runToEnd(m, expectRun(planFor(m))).run;
    expect(Math.abs(wrapAngle(first.endPhi - before.phi))).toBeGreaterThan(10 * DEG);
    const second = expectRun(planFor(m));
    expect(second.loopFrom).toBe(0);
    expect(second.direction).toBe(-1);
    const again = runToEnd(m, second).run;
    expect(again.outcome).toBe('done');
    expect(Math.abs(wrapAngle((m.chosenRoot?.phi.re ?? NaN) - before.phi))).toBeLessThan(1e-9);
    expect(m.chosenSlot).toBe(before.slot);
    m.state.theta.forEach((v, i) => {
      expect(Math.abs(wrapAngle(v - (before.theta[i] as number)))).toBeLessThan(1e-9);
    });
  });

  test('on the straight move the model’s root is the test’s own continuation at every vertex', () => {
    const start = expectRun(planFor(new ThreeRRRModel(CUSP))).loop.points[0] as Angles;
    const press: Angles = [start[0] - 10 * DEG, start[1] + 4 * DEG];
    const m = modelAt(press[0], press[1], -24.7);
    const pressPhi = m.chosenRoot?.phi.re ?? NaN;
    const plan = expectRun(planFor(m));
    const { moves } = runToEnd(m, plan);
    const onApproach = moves.filter((mv) => Math.abs(mv.theta[1] - (press[1] + ((mv.theta[0] - press[0]) * (start[1] - press[1])) / (start[0] - press[0]))) < 1e-12);
    expect(onApproach.length).toBeGreaterThan(30);
    for (const mv of onApproach.filter((_, i) => i % 5 === 0)) {
      const own = followLine(G, THETA3, press, [mv.theta[0], mv.theta[1]], pressPhi);
      expect(Math.abs(wrapAngle(mv.phi - own.phi))).toBeLessThan(1e-9);
    }
  });

  test('stopped, it moves no more and says so', () => {
    const m = new ThreeRRRModel(CUSP);
    const plan = expectRun(planFor(m));
    const { run, moves } = runToEnd(m, plan, 2000);
    expect(run.outcome).toBe('stopped');
    const last = moves[moves.length - 1] as Moved;
    expect(m.state.theta).toEqual(last.theta);
    // Partway round: not at the start.
    expect(Math.hypot(wrapAngle(m.state.theta[0] - CUSP.theta[0]), wrapAngle(m.state.theta[1] - CUSP.theta[1]))).toBeGreaterThan(1 * DEG);
  });
});

describe('the notice', () => {
  const en = { words: sliceWords.en, locale: 'en' };
  const es = { words: sliceWords.es, locale: 'es' };

  test('after the loop: the root, φ before and after at the same cranks, that det A kept its sign, and 1/κ with κ', () => {
    const m = new ThreeRRRModel(CUSP);
    const plan = expectRun(planFor(m));
    const { run } = runToEnd(m, plan);
    const exchanged = { a: 0, phiA: plan.loop.startPhi, b: 3, phiB: plan.loop.endPhi };
    const text = cuspRunMessage(en, plan, run, exchanged);
    expect(text).toContain(`root ${String(run.endSlot + 1)} is at`);
    expect(text).toContain(`φ = ${(run.endPhi / DEG).toFixed(1).replace('-', '−')}°, not ${(run.startPhi / DEG).toFixed(1).replace('-', '−')}°`);
    const kappa = 1 / run.minInverseKappa;
    expect(text).toContain(`det A kept its sign, closest approach to a singularity 1/κ = ${twoDigits('en', run.minInverseKappa)} (κ ≈ ${kappa >= 10 ? kappa.toFixed(0) : kappa.toFixed(1)})`);
    expect(text).toContain('two other solutions');
    const spanish = cuspRunMessage(es, plan, run, exchanged);
    expect(spanish).toContain(`${(run.endPhi / DEG).toFixed(1).replace('-', '−').replace('.', ',')}°`);
    expect(spanish).toContain('otras dos soluciones');
  });

  test('a stop claims no loop; a measured run that met trouble claims none either', () => {
    const m = new ThreeRRRModel(CUSP);
    const plan = expectRun(planFor(m));
    const { run } = runToEnd(m, plan, 1500);
    const exchanged = { a: 0, phiA: plan.loop.startPhi, b: 3, phiB: plan.loop.endPhi };
    const stopped = cuspRunMessage(en, plan, run, exchanged);
    expect(stopped).toMatch(/^Stopped before the loop was complete/);
    expect(stopped).not.toContain('another real assembly');
    const troubled = cuspRunMessage(en, plan, { ...run, outcome: 'done', startPhi: plan.startPhi, startSlot: run.endSlot, allReal: false }, exchanged);
    expect(troubled).toBe(sliceWords.en.cuspLoopFailed);
  });

  test('coming back as itself names the two the cusp exchanges; a refusal names where it fails and the drag to try', () => {
    const start = expectRun(planFor(new ThreeRRRModel(CUSP))).loop.points[0] as Angles;
    const m = modelAt(start[0] - 10 * DEG, start[1], -24.7);
    const plan = expectRun(planFor(m));
    const { run } = runToEnd(m, plan);
    const text = cuspRunMessage(en, plan, run, { a: 1, phiA: plan.loop.startPhi, b: 4, phiB: plan.loop.endPhi });
    expect(text).toMatch(/^Root \d, from φ = −?[\d.]+° straight to the ring and round, came back as itself \(φ = −?[\d.]+°\): det A kept its sign, 1\/κ ≥ [\d.]+ \(κ ≤ \d+\)\./);
    expect(text).toContain(`roots 2 (φ = ${(plan.loop.startPhi / DEG).toFixed(1).replace('-', '−')}°) and 5 (φ = ${(plan.loop.endPhi / DEG).toFixed(1).replace('-', '−')}°)`);

    const far = modelAt(-130 * DEG, 120 * DEG, -17.9);
    const refused = planFor(far);
    if (refused.kind !== 'unreachable') throw new Error(refused.kind);
    const words = cuspRefusalMessage(en, refused, far.chosenSlot);
    expect(words).toMatch(/^Nothing moved: root \d would meet another solution \(det A = 0\) at the cross, on the straight way \(dashed\) to the loop’s start\. /);
    // Neither one-crank-first drag gets there from here: the drag to try goes round the curve.
    expect(refused.detour).toBeNull();
    expect(words).toContain(sliceWords.en.cuspDetourNone);
    expect(cuspRefusalMessage(es, refused, far.chosenSlot)).toMatch(/^No se movió nada: /);
  });

  test('twoDigits gives two significant digits in the lab’s format', () => {
    expect(twoDigits('en', 0.01534)).toBe('0.015');
    expect(twoDigits('en', 0.1303)).toBe('0.13');
    expect(twoDigits('es', 0.5)).toBe('0,50');
  });
});
