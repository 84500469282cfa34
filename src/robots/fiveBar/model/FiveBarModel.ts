// The five-bar lab's state and actions (paper §3.2): geometry, mode, inputs and chosen branches; derives posture and curves once per change.
import {
  angleOf,
  cross,
  distance,
  fiveBarA2,
  fiveBarB1,
  fiveBarB2,
  fiveBarInverse,
  fiveBarJacobians,
  fiveBarJointSingularCurves,
  fiveBarTaskSingularCurves,
  fiveBarWorkspace,
  sub,
  wrapAngle,
  type Arc,
  type FiveBarGeometry,
  type FiveBarJacobians,
  type JointSingularCurve,
  type Sign,
  type TaskSingularCurve,
  type Vec2,
} from '../../../core';
import { Emitter } from '../../../model/Emitter';
import { fiveBarPosture, type FiveBarInputs, type FiveBarPosture } from './fiveBarPosture';
import type { KinematicsMode, LabChange } from '../../../model/labTypes';
import { FIVE_BAR_PRESETS } from './fiveBarPresets';
import type { Preset } from '../../../model/preset';
import { lengthOk, offsetOk, POSITION_RANGE } from '../../../model/limits';

export const FIVE_BAR_DEFAULT: FiveBarInputs = (FIVE_BAR_PRESETS[0] as Preset<FiveBarInputs>).state;

const sign = (v: number): Sign => (v < 0 ? -1 : 1);
const flip = (s: Sign): Sign => (s === 1 ? -1 : 1);

export class FiveBarModel {
  readonly changed = new Emitter<LabChange>();
  private inputs: FiveBarInputs;
  private postureCache: FiveBarPosture | null = null;
  private curveGeometry: FiveBarGeometry | null = null;
  private workspaceCache: Arc[] = [];
  private jointCurvesCache: JointSingularCurve[] = [];
  private readonly taskCurvesCache = new Map<string, TaskSingularCurve[]>();

  constructor(initial: FiveBarInputs = FIVE_BAR_DEFAULT) {
    this.inputs = initial;
    this.settle();
  }

  get state(): Readonly<FiveBarInputs> {
    return this.inputs;
  }

  get posture(): FiveBarPosture {
    this.postureCache ??= fiveBarPosture(this.inputs);
    return this.postureCache;
  }

  get jacobians(): FiveBarJacobians | null {
    const p = this.posture;
    return p.P ? fiveBarJacobians(this.inputs.geometry, p.theta[0], p.theta[1], p.P) : null;
  }

  /** All four inverse solutions of the current gripper position (the other branches, shown in p2). */
  get inverseSolutions(): readonly [number, number][] {
    const p = this.posture.P;
    return p ? fiveBarInverse(this.inputs.geometry, p) : [];
  }

  get workspace(): readonly Arc[] {
    this.refreshCurves();
    return this.workspaceCache;
  }

  get jointSingularCurves(): readonly JointSingularCurve[] {
    this.refreshCurves();
    return this.jointCurvesCache;
  }

  /**
   * True when forward angles give no real posture and p2 has a red curve they are beyond. The joint-space curves are
   * where the loop is about to open, so they bound the angles where it closes: without any, it closes for no angles.
   */
  get beyondSingularCurve(): boolean {
    return this.posture.reason === 'fk-unreachable' && this.jointSingularCurves.length > 0;
  }

  /** Task-space type-2 singular curves of the chosen working modes (shown in inverse mode). */
  get taskSingularCurves(): readonly TaskSingularCurve[] {
    this.refreshCurves();
    const wm = this.inputs.workingModes;
    const key = `${wm[0]}${wm[1]}`;
    let curves = this.taskCurvesCache.get(key);
    if (!curves) {
      curves = fiveBarTaskSingularCurves(this.inputs.geometry, wm);
      this.taskCurvesCache.set(key, curves);
    }
    return curves;
  }

  setMode(mode: KinematicsMode): void {
    if (mode === this.inputs.mode) return;
    const p = this.posture;
    if (mode === 'ik') {
      this.update({ mode, target: p.P ?? this.inputs.target, workingModes: p.workingModes ?? this.inputs.workingModes }, 'mode');
    } else {
      this.update({ mode, theta: p.theta, assemblyMode: p.assemblyMode ?? this.inputs.assemblyMode }, 'mode');
    }
  }

  /** Crank angles, kept in (−π, π] so that keyboard steps past ±180° still give a link that restores them. */
  setTheta(theta1: number, theta2: number): void {
    if (!Number.isFinite(theta1) || !Number.isFinite(theta2)) return;
    this.update({ theta: [wrapAngle(theta1), wrapAngle(theta2)] }, 'posture');
  }

  /** Inverse input; a point beyond the range a link accepts is not taken (the gripper stops at its edge). */
  setTarget(p: Vec2): void {
    if (!Number.isFinite(p.x) || !Number.isFinite(p.y)) return;
    if (Math.abs(p.x) > POSITION_RANGE.max || Math.abs(p.y) > POSITION_RANGE.max) return;
    this.update({ target: { x: p.x, y: p.y } }, 'posture');
  }

  /**
   * A tap on P in forward mode. With the loop open there is no assembly to flip: flipping the hidden sign would only
   * surprise the student when the loop closes again, so nothing changes. Returns whether it flipped.
   */
  flipAssemblyMode(): boolean {
    if (!this.posture.closed) return false;
    this.update({ assemblyMode: flip(this.inputs.assemblyMode) }, 'mode');
    return true;
  }

  flipWorkingMode(chain: 0 | 1): void {
    const wm = this.inputs.workingModes;
    this.update({ workingModes: chain === 0 ? [flip(wm[0]), wm[1]] : [wm[0], flip(wm[1])] }, 'mode');
  }

  /** Rubber drag of A2 along the x axis: the bar A2B2 stretches, B2 and everything else stay. Returns false if refused. */
  moveA2(x: number): boolean {
    if (!offsetOk(x)) return false;
    const g = this.inputs.geometry;
    const B2 = this.posture.B2;
    const A2 = { x, y: 0 };
    const L4 = distance(A2, B2);
    if (!lengthOk(L4)) return false;
    return this.rubber({ ...g, b: x, L4 }, [this.posture.theta[0], angleOf(A2, B2)]);
  }

  /** Rubber drag of B1: L1 and L2 stretch so A1, B2 and P stay where they are. */
  moveB1(q: Vec2): boolean {
    const P = this.anchor();
    const L1 = Math.hypot(q.x, q.y);
    const L2 = distance(q, P);
    if (!lengthOk(L1) || !lengthOk(L2)) return false;
    return this.rubber({ ...this.inputs.geometry, L1, L2 }, [Math.atan2(q.y, q.x), this.posture.theta[1]]);
  }

  /** Rubber drag of B2: L4 and L3 stretch so A2, B1 and P stay where they are. */
  moveB2(q: Vec2): boolean {
    const g = this.inputs.geometry;
    const A2 = fiveBarA2(g);
    const P = this.anchor();
    const L4 = distance(q, A2);
    const L3 = distance(q, P);
    if (!lengthOk(L4) || !lengthOk(L3)) return false;
    return this.rubber({ ...g, L3, L4 }, [this.posture.theta[0], angleOf(A2, q)]);
  }

  /** A way back to exactly this state (the parameter sheet undoes an impossible typed value with it, unrounded). */
  checkpoint(): () => void {
    const inputs = this.inputs;
    return () => {
      this.apply(inputs);
    };
  }

  /** Replaces inputs wholesale (URL, typed values, presets); the caller has validated them. */
  apply(patch: Partial<FiveBarInputs>): void {
    this.update(patch, 'all');
  }

  /** Where the gripper is, or was when the loop last closed: the point rubber drags keep fixed. */
  private anchor(): Vec2 {
    return this.posture.P ?? this.inputs.target;
  }

  private rubber(geometry: FiveBarGeometry, theta: [number, number]): boolean {
    const P = this.anchor();
    const B1 = fiveBarB1(geometry, theta[0]);
    const B2 = fiveBarB2(geometry, theta[1]);
    const closed = this.posture.closed;
    // Re-read the branch labels from the stretched posture so the gripper stays exactly where it was.
    const assemblyMode = closed ? sign(cross(sub(B2, B1), sub(P, B1))) : this.inputs.assemblyMode;
    const workingModes: [Sign, Sign] = closed
      ? [sign(cross(B1, sub(P, B1))), sign(cross(sub(B2, fiveBarA2(geometry)), sub(P, B2)))]
      : [this.inputs.workingModes[0], this.inputs.workingModes[1]];
    this.update({ geometry, theta, target: P, assemblyMode, workingModes }, 'all');
    return true;
  }

  private update(patch: Partial<FiveBarInputs>, kind: 'posture' | 'mode' | 'all'): void {
    const geometryChanged = patch.geometry !== undefined && patch.geometry !== this.inputs.geometry;
    const wmChanged = patch.workingModes !== undefined;
    this.inputs = { ...this.inputs, ...patch };
    this.settle();
    if (geometryChanged) this.taskCurvesCache.clear();
    this.changed.emit({
      geometry: geometryChanged,
      mode: kind !== 'posture' || wmChanged,
      posture: true,
    });
  }

  /** Records the last closed posture in the state, so the robot resumes from it after a "broken" stretch. */
  private settle(): void {
    this.postureCache = null;
    const p = this.posture;
    if (this.inputs.mode === 'fk' && p.P) this.inputs = { ...this.inputs, target: p.P };
    if (this.inputs.mode === 'ik') this.inputs = { ...this.inputs, theta: p.theta };
  }

  private refreshCurves(): void {
    const g = this.inputs.geometry;
    if (this.curveGeometry === g) return;
    this.curveGeometry = g;
    this.workspaceCache = fiveBarWorkspace(g);
    this.jointCurvesCache = fiveBarJointSingularCurves(g);
    this.taskCurvesCache.clear();
  }
}
