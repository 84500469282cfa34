// "Go around the cusp" on the 3-RPR through the shared plan and run (issue 22 S6): from the `cusp` preset the loop of (ρ1, ρ2) at ρ3 = 1.2 takes the shown real solution back to the same leg lengths as the other solution the cusp exchanges, det A keeping its sign and 1/κ > 0 all along — each step checked against the core (inverse kinematics, Jacobian, condition number), not against stored numbers.
import { describe, expect, test } from 'vitest';
import {
  THREE_RPR_PRESETS,
  threeRPRConditionNumber,
  threeRPRForward,
  threeRPRInverse,
  threeRPRJacobians,
  wrapAngle,
  type ThreeRPRCusp,
  type ThreeRPRGeometry,
} from '../../../src/core';
import { CUSP_LOOP_MIN_TYPE2 } from '../../../src/core/sliceCuspLoop';
import { cuspOutcome, cuspRefusalMessage, cuspRunMessage } from '../../../src/lazy/cuspMessage';
import { planCuspRun, SAME_SOLUTION, type CuspPlan, type CuspRunPlan } from '../../../src/lazy/cuspPlan';
import { runCuspPlan, type CuspRunResult } from '../../../src/lazy/cuspRun';
import { Emitter } from '../../../src/model/Emitter';
import type { KinematicsMode, LabChange } from '../../../src/model/labTypes';
import type { LegsTriangleModel, TrackedRoot, Triple } from '../../../src/model/legsTriangleModel';
import { THREE_RPR_SLICE } from '../../../src/robots/threeRPR/lazy/threeRPRSliceRobot';
import { threeRPRSliceWords } from '../../../src/robots/threeRPR/lazy/threeRPRSliceWords';
import { ThreeRPRRootTracker } from '../../../src/robots/threeRPR/model/threeRPRRoots';

const preset = THREE_RPR_PRESETS.find((p) => p.id === 'cusp');
if (!preset) throw new Error('no cusp preset');
const G = preset.geometry;
const RHO3 = preset.rho[2];

/** The least a 3-RPR lab's model is for the shared views: the shared root tracker on the 3-RPR's solver, forward mode. */
class ForwardModel implements LegsTriangleModel<ThreeRPRGeometry> {
  readonly changed = new Emitter<LabChange>();
  readonly state: { mode: KinematicsMode; geometry: ThreeRPRGeometry };
  joints: Triple<number>;
  private readonly tracker = new ThreeRPRRootTracker();

  constructor(g: ThreeRPRGeometry, rho: Triple<number>, phi: number) {
    this.state = { mode: 'fk', geometry: g };
    this.joints = rho;
    this.tracker.reset(g, rho, { re: phi, im: 0 });
  }

  get roots(): readonly TrackedRoot[] {
    return this.tracker.roots;
  }

  get chosenSlot(): number {
    return this.tracker.chosen;
  }

  get chosenRoot(): TrackedRoot | null {
    return this.tracker.chosenRoot;
  }

  chooseRoot(slot: number): void {
    if (this.tracker.choose(slot)) this.changed.emit({ geometry: false, mode: true, posture: true });
  }

  setJoints(joints: Triple<number>): void {
    const from = this.joints;
    this.joints = joints;
    this.tracker.follow(this.state.geometry, from, joints);
    this.changed.emit({ geometry: false, mode: false, posture: true });
  }
}

const atPreset = (): ForwardModel => new ForwardModel(G, preset.rho, preset.phi);
const planFor = (m: ForwardModel): CuspPlan<ThreeRPRCusp> =>
  planCuspRun(THREE_RPR_SLICE, m.state.geometry, m.joints, m.chosenRoot?.phi.re ?? NaN, m.chosenRoot?.real === true);

function expectRun(plan: CuspPlan<ThreeRPRCusp>): CuspRunPlan<ThreeRPRCusp> {
  if (plan.kind !== 'run') throw new Error(`planned ${plan.kind}, not a run`);
  return plan;
}

type Step = { rho: Triple<number>; root: TrackedRoot | null; slot: number };

/** Runs a plan to its end at 60 fake frames a second; every move the model made. */
function runToEnd(m: ForwardModel, plan: CuspRunPlan<ThreeRPRCusp>): { run: CuspRunResult; steps: Step[] } {
  const queue: ((now: number) => void)[] = [];
  const steps: Step[] = [];
  const ended: { result: CuspRunResult | null } = { result: null };
  runCuspPlan(THREE_RPR_SLICE, plan, {
    model: m,
    frame: (task) => queue.push(task),
    move: (rho) => {
      m.setJoints(rho);
      steps.push({ rho: [...m.joints], root: m.chosenRoot, slot: m.chosenSlot });
    },
    onStep: () => undefined,
    onLoopStart: () => undefined,
    onEnd: (r) => {
      ended.result = r;
    },
  });
  let now = 1000;
  for (let frames = 0; queue.length > 0 && frames < 10_000; frames++) {
    (queue.shift() as (now: number) => void)(now);
    now += 1000 / 60;
  }
  if (!ended.result) throw new Error('the run did not end');
  return { run: ended.result, steps };
}

/** The real forward solutions at (ρ1, ρ2, ρ3) from the core, by φ. */
const realPhis = (rho: Triple<number>): number[] => threeRPRForward(G, [rho[0], rho[1], rho[2]]).filter((r) => r.real).map((r) => r.phi.re);
const hasRealAt = (rho: Triple<number>, phi: number): boolean => realPhis(rho).some((p) => Math.abs(wrapAngle(p - phi)) < 1e-6);

describe('Go around the cusp on the 3-RPR (cusp preset)', () => {
  test('the plan is a loop within the stroke that exchanges two real solutions at the same leg lengths', () => {
    const m = atPreset();
    expect(m.chosenRoot?.real).toBe(true);
    const plan = expectRun(planFor(m));
    expect(plan.exchanged).toBe(true);
    expect(Math.abs(wrapAngle(plan.endPhi - plan.startPhi))).toBeGreaterThan(SAME_SOLUTION);
    const start = plan.path[plan.loopFrom] as readonly [number, number];
    const end = plan.path[plan.path.length - 1] as readonly [number, number];
    expect(end[0]).toBeCloseTo(start[0], 12);
    expect(end[1]).toBeCloseTo(start[1], 12);
    // Both are real solutions of the core's forward problem there, and their poses give back the legs (round trip).
    const rho: Triple<number> = [start[0], start[1], RHO3];
    for (const phi of [plan.startPhi, plan.endPhi]) {
      expect(hasRealAt(rho, phi)).toBe(true);
      const root = threeRPRForward(G, [rho[0], rho[1], rho[2]]).find((r) => r.real && Math.abs(wrapAngle(r.phi.re - phi)) < 1e-6);
      if (!root) throw new Error('no root');
      const back = threeRPRInverse(G, root.pose);
      for (let i = 0; i < 3; i++) expect(Math.abs((back[i] as number) - (rho[i] as number))).toBeLessThan(1e-9);
    }
    // Every vertex within the stroke, and the straight move (if any) in steps of at most 1/1440 of it.
    const box = THREE_RPR_SLICE.box(G);
    for (const [a, b] of plan.path) {
      expect(a).toBeGreaterThanOrEqual(box.xMin);
      expect(a).toBeLessThanOrEqual(box.xMax);
      expect(b).toBeGreaterThanOrEqual(box.yMin);
      expect(b).toBeLessThanOrEqual(box.yMax);
    }
    const step = THREE_RPR_SLICE.approachStep(G);
    for (let k = 1; k <= plan.loopFrom; k++) {
      const a = plan.path[k - 1] as readonly [number, number], b = plan.path[k] as readonly [number, number];
      expect(Math.max(Math.abs(b[0] - a[0]), Math.abs(b[1] - a[1]))).toBeLessThanOrEqual(step * (1 + 1e-12));
    }
  });

  test('run on the model, the tracked root comes back at the same ρ as the other solution: real, det A of one sign, 1/κ > 0 at every step', () => {
    const m = atPreset();
    const pressSlot = m.chosenSlot;
    const plan = expectRun(planFor(m));
    const { run, steps } = runToEnd(m, plan);
    expect(run.outcome).toBe('done');
    expect(cuspOutcome(run)).toBe('other');
    expect(run.allReal).toBe(true);
    expect(run.signKept).toBe(true);
    expect(run.minType2).toBeGreaterThanOrEqual(CUSP_LOOP_MIN_TYPE2);
    expect(run.minInverseKappa).toBeGreaterThan(0);
    // The tracked root keeps its number; the lab ends where the loop started, on the other solution.
    expect(run.startSlot).toBe(pressSlot);
    expect(run.endSlot).toBe(pressSlot);
    expect(Math.abs(wrapAngle(run.startPhi - plan.startPhi))).toBeLessThan(1e-6);
    expect(Math.abs(wrapAngle(run.endPhi - plan.endPhi))).toBeLessThan(1e-6);
    const start = plan.path[plan.loopFrom] as readonly [number, number];
    expect(m.joints[0]).toBe(start[0]);
    expect(m.joints[1]).toBe(start[1]);
    expect(m.joints[2]).toBe(RHO3);
    // At the same leg lengths the solution it started the loop on is still there, as another root.
    const other = m.roots.find((r) => r.real && r.slot !== pressSlot && Math.abs(wrapAngle(r.phi.re - run.startPhi)) < 1e-6);
    expect(other).toBeDefined();
    // Each step measured independently with the core: the pose closes the legs, det A keeps the sign it had, κ finite.
    expect(steps.length).toBeGreaterThan(100);
    let sign = 0;
    let minInverseKappa = Infinity;
    for (const s of steps) {
      expect(s.slot).toBe(pressSlot);
      expect(s.root?.real).toBe(true);
      if (!s.root) continue;
      const back = threeRPRInverse(G, s.root.pose);
      for (let i = 0; i < 3; i++) expect(Math.abs((back[i] as number) - (s.rho[i] as number))).toBeLessThan(1e-8);
      const { type2 } = threeRPRJacobians(G, s.rho, s.root.pose);
      const now = Math.sign(type2);
      if (sign === 0) sign = now;
      expect(now).toBe(sign);
      const kappa = threeRPRConditionNumber(G, s.rho, s.root.pose);
      expect(Number.isFinite(kappa)).toBe(true);
      minInverseKappa = Math.min(minInverseKappa, 1 / kappa);
    }
    expect(minInverseKappa).toBeGreaterThan(0);
    expect(minInverseKappa).toBeCloseTo(run.minInverseKappa, 12);
  });

  test('a second loop from where the first ended brings the robot back to the solution it started on', () => {
    const m = atPreset();
    const first = runToEnd(m, expectRun(planFor(m))).run;
    const second = expectRun(planFor(m));
    expect(second.loopFrom).toBe(0);
    const again = runToEnd(m, second).run;
    expect(cuspOutcome(again)).toBe('other');
    expect(Math.abs(wrapAngle(again.endPhi - first.startPhi))).toBeLessThan(1e-6);
    expect(again.signKept).toBe(true);
  });

  test('the notice speaks of leg lengths and the numbers the student saw; a complex root is refused, nothing moves', () => {
    const m = atPreset();
    const plan = expectRun(planFor(m));
    const { run } = runToEnd(m, plan);
    const say = { words: threeRPRSliceWords.en, locale: 'en', jointText: THREE_RPR_SLICE.jointText };
    const exchanged = { a: run.endSlot, phiA: plan.loop.startPhi, b: -1, phiB: plan.loop.endPhi };
    const text = cuspRunMessage(say, plan, run, exchanged);
    expect(text).toMatch(/leg lengths/);
    // The preset stands at the loop's start: no straight move first, so the notice opens with the outcome (not "Root n, from φ = …").
    expect(plan.loopFrom).toBe(0);
    expect(text).toMatch(/^Same leg lengths, another real assembly/);
    expect(text).toContain(`root ${String(run.endSlot + 1)} is at φ`);
    expect(text).toContain(`not ${(plan.loop.startPhi * 180 / Math.PI).toFixed(1)}°`);
    expect(text).toContain(`${(run.endPhi * 180 / Math.PI).toFixed(1)}°`);
    const spanish = cuspRunMessage({ ...say, words: threeRPRSliceWords.es, locale: 'es' }, plan, run, exchanged);
    expect(spanish).toMatch(/longitudes de las patas/);
    // A complex root: refused, nothing moved.
    const refused = planCuspRun(THREE_RPR_SLICE, G, m.joints, 1, false);
    expect(refused.kind).toBe('complex');
    if (refused.kind === 'complex') expect(cuspRefusalMessage(say, refused, 2)).toMatch(/^Nothing moved: root 3 is complex/);
  });
});
