// The 3-RPR lab's state and actions (issue 22): geometry, mode, the leg lengths or the pose, the chosen forward root; derives posture and workspace once per change.
//
// A prismatic leg has one inverse solution, so there are no working modes to choose or flip: in inverse mode the legs
// follow the platform, and only the forward problem has branches (the six assembly modes, followed by continuity as
// the 3RRR's). In forward mode each leg is held within its stroke [rmin, rmax]; a drag past an end stops there and the
// model says so (`strokeStop`).
import {
  angleOf,
  distance,
  threeRPRInStroke,
  threeRPRInverse,
  threeRPRShape,
  threeRPRWorkspace,
  wrapAngle,
  THREE_RPR_DEFAULT_GEOMETRY,
  THREE_RPR_PRESETS,
  cross,
  sub,
  type Arc,
  type Pose,
  type ThreeRPRGeometry,
  type Vec2,
} from '../../../core';
import { Emitter } from '../../../model/Emitter';
import type { KinematicsMode, LabChange } from '../../../model/labTypes';
import { lengthOk, offsetOk, POSITION_RANGE } from '../../../model/limits';
import type { LegsTriangleModel, TrackedRoot, Triple } from '../../../model/legsTriangleModel';
import { ThreeRPRRootTracker } from './threeRPRRoots';
import { closedPreset } from './threeRPRPresets';
import { threeRPRForwardPosture, threeRPRInversePosture, type ThreeRPRInputs, type ThreeRPRPosture } from './threeRPRPosture';

const DEFAULT_PRESET = THREE_RPR_PRESETS.find((p) => p.id === 'default') ?? THREE_RPR_PRESETS[0];

/** The default preset, opened on its real root nearest φ ≈ 70° (checked to close in the tests). */
export const THREE_RPR_DEFAULT: ThreeRPRInputs = DEFAULT_PRESET
  ? closedPreset(DEFAULT_PRESET)
  : { mode: 'fk', geometry: THREE_RPR_DEFAULT_GEOMETRY, rho: [1, 1, 1], target: { x: 0, y: 0, phi: 0 }, rootPhi: { re: 0, im: 0 } };

/** A leg held at an end of its stroke by the last change. */
export type StrokeStop = { leg: 0 | 1 | 2; end: 'min' | 'max'; at: number };

const finitePoint = (p: Vec2): boolean => Number.isFinite(p.x) && Number.isFinite(p.y);

export class ThreeRPRModel implements LegsTriangleModel<ThreeRPRGeometry> {
  readonly changed = new Emitter<LabChange>();
  private inputs: ThreeRPRInputs;
  private readonly tracker = new ThreeRPRRootTracker();
  private postureCache: ThreeRPRPosture | null = null;
  private workspaceKey: { g: ThreeRPRGeometry; phi: number } | null = null;
  private workspaceCache: Arc[] = [];
  /** The leg the last forward change stopped at an end of its stroke, or null. */
  strokeStop: StrokeStop | null = null;
  /**
   * True from a switch to inverse mode made while the forward posture was open (a complex root, a leg past its stroke)
   * until the robot next moves: inverse mode then starts from the last real posture, which the lab says.
   */
  startedFromLastReal = false;

  constructor(initial: ThreeRPRInputs = THREE_RPR_DEFAULT) {
    this.inputs = initial;
    this.resetRoots();
    this.settle();
  }

  get state(): Readonly<ThreeRPRInputs> {
    return this.inputs;
  }

  get posture(): ThreeRPRPosture {
    this.postureCache ??= this.inputs.mode === 'fk' ? threeRPRForwardPosture(this.inputs, this.tracker.chosenRoot) : threeRPRInversePosture(this.inputs);
    return this.postureCache;
  }

  /** The six forward roots by slot (forward mode; empty in inverse mode or for a degenerate design). */
  get roots(): readonly TrackedRoot[] {
    return this.inputs.mode === 'fk' ? this.tracker.roots : [];
  }

  get chosenSlot(): number {
    return this.tracker.chosen;
  }

  get chosenRoot(): TrackedRoot | null {
    return this.inputs.mode === 'fk' ? this.tracker.chosenRoot : null;
  }

  /** The chosen root is complex because it met another one at a singularity while followed (not tapped or loaded so). */
  get chosenTurnedComplex(): boolean {
    return this.inputs.mode === 'fk' && this.tracker.turnedComplex;
  }

  /** Boundary of the constant-orientation workspace of B1 at the drawn φ (three annuli); rebuilt only when the design or φ changed. */
  get workspace(): readonly Arc[] {
    const g = this.inputs.geometry;
    const phi = this.posture.phi;
    if (this.workspaceKey?.g !== g || this.workspaceKey.phi !== phi) {
      this.workspaceKey = { g, phi };
      this.workspaceCache = threeRPRWorkspace(g, phi);
    }
    return this.workspaceCache;
  }

  setMode(mode: KinematicsMode): void {
    if (mode === this.inputs.mode) return;
    const p = this.posture;
    this.strokeStop = null;
    this.startedFromLastReal = mode === 'ik' && !p.pose;
    if (mode === 'ik') this.update({ mode, target: p.pose ?? this.inputs.target }, 'mode');
    else {
      this.inputs = { ...this.inputs, mode, rho: p.rho, rootPhi: { re: p.pose?.phi ?? this.inputs.target.phi, im: 0 } };
      this.resetRoots();
      this.update({}, 'mode');
    }
  }

  /**
   * Forward input; each length held within the stroke (strokeStop says which leg stopped at an end), the chosen root
   * followed by continuity from the previous lengths.
   */
  setRho(rho: Triple<number>): void {
    if (!rho.every(Number.isFinite)) return;
    const { rmin, rmax } = this.inputs.geometry;
    let stop: StrokeStop | null = null;
    const held = rho.map((r, i) => {
      if (r < rmin || r > rmax) stop = { leg: i as 0 | 1 | 2, end: r < rmin ? 'min' : 'max', at: r < rmin ? rmin : rmax };
      return Math.min(rmax, Math.max(rmin, r));
    }) as unknown as Triple<number>;
    this.strokeStop = stop;
    const from = this.inputs.rho;
    this.inputs = { ...this.inputs, rho: held };
    if (this.inputs.mode === 'fk') this.tracker.follow(this.inputs.geometry, from, held);
    this.update({}, 'posture');
  }

  /** The drawn posture's inputs (the shared p2 views' name for ρ). */
  get joints(): Triple<number> {
    return this.posture.rho;
  }

  setJoints(joints: Triple<number>): void {
    this.setRho(joints);
  }

  /** The drawn pose when the legs close within their stroke, else null. */
  get closedPose(): Pose | null {
    return this.posture.pose;
  }

  /** Leg `leg` set to `length` (the others kept). */
  setLeg(leg: 0 | 1 | 2, length: number): void {
    const r: [number, number, number] = [this.inputs.rho[0], this.inputs.rho[1], this.inputs.rho[2]];
    r[leg] = length;
    this.setRho(r);
  }

  /**
   * A forward path's sample shown (the path tool's scrubber): the legs set as a drag would set them (held in the
   * stroke), then the root nearest the sample's φ chosen, so the drawn assembly is the one the path tracked.
   */
  showPathSample(rho: Triple<number>, phi: { re: number; im: number }): void {
    if (this.inputs.mode !== 'fk' || !rho.every(Number.isFinite) || !Number.isFinite(phi.re) || !Number.isFinite(phi.im)) return;
    this.setRho(rho);
    let nearest = this.tracker.chosen, best = Infinity;
    for (const root of this.tracker.roots) {
      const d = Math.hypot(wrapAngle(root.phi.re - phi.re), root.phi.im - phi.im);
      if (d < best) {
        best = d;
        nearest = root.slot;
      }
    }
    if (nearest !== this.tracker.chosen) this.chooseRoot(nearest);
  }

  /** Shows forward root `slot` (a tap in the complex plane). */
  chooseRoot(slot: number): void {
    if (this.inputs.mode !== 'fk' || !this.tracker.choose(slot)) return;
    this.update({}, 'mode');
  }

  /** Inverse input: the platform pose (B1 and φ). */
  setTarget(pose: Pose): void {
    if (!Number.isFinite(pose.x) || !Number.isFinite(pose.y) || !Number.isFinite(pose.phi)) return;
    if (Math.abs(pose.x) > POSITION_RANGE.max || Math.abs(pose.y) > POSITION_RANGE.max) return;
    this.update({ target: { x: pose.x, y: pose.y, phi: wrapAngle(pose.phi) } }, 'posture');
  }

  /** The platform's centroid seen from B1 is at φ + this angle: the rotation handle sits there. */
  centroidAngle(): number {
    const s = threeRPRShape(this.inputs.geometry);
    // Centroid − B1 = (d1·e(0) + d3·e(β))/3 at φ = 0.
    const g = this.inputs.geometry;
    return Math.atan2(g.d3 * s.at1.y, g.d1 + g.d3 * s.at1.x);
  }

  /** Turns the platform about B1 so that its centroid points at `q` (the rotation handle in inverse mode). */
  rotateTowards(q: Vec2): void {
    const t = this.inputs.target;
    if (!finitePoint(q) || (q.x === t.x && q.y === t.y)) return;
    this.setTarget({ ...t, phi: angleOf(t, q) - this.centroidAngle() });
  }

  /** Rubber drag of A2 along the x axis: leg 2 stretches (A2x, ρ2), the platform stays. Returns false if refused. */
  moveA2(x: number): boolean {
    if (!offsetOk(x)) return false;
    return this.rubber({ ...this.inputs.geometry, A2x: x }, this.posture.phi);
  }

  /** Rubber drag of A3: leg 3 stretches (A3x, A3y, ρ3). */
  moveA3(q: Vec2): boolean {
    if (!offsetOk(q.x) || !offsetOk(q.y)) return false;
    return this.rubber({ ...this.inputs.geometry, A3x: q.x, A3y: q.y }, this.posture.phi);
  }

  /** Rubber drag of B2: B1 and B3 stay, so d1 and d2 change, φ turns to B1→B2, and leg 2 stretches. */
  moveB2(q: Vec2): boolean {
    if (!finitePoint(q)) return false;
    const p = this.posture;
    if (!(cross(sub(q, p.B1), sub(p.B3, p.B1)) > 0)) return false;
    return this.rubber({ ...this.inputs.geometry, d1: distance(p.B1, q), d2: distance(q, p.B3) }, angleOf(p.B1, q));
  }

  /** Rubber drag of B3: B1 and B2 stay, so d2 and d3 change and leg 3 stretches. */
  moveB3(q: Vec2): boolean {
    if (!finitePoint(q)) return false;
    const p = this.posture;
    if (!(cross(sub(p.B2, p.B1), sub(q, p.B1)) > 0)) return false;
    return this.rubber({ ...this.inputs.geometry, d2: distance(p.B2, q), d3: distance(q, p.B1) }, p.phi);
  }

  /** A way back to exactly this state, the tracked roots included. */
  checkpoint(): () => void {
    const inputs = this.inputs;
    const restoreRoots = this.tracker.snapshot();
    return () => {
      this.inputs = inputs;
      restoreRoots();
      this.strokeStop = null;
      this.update({}, 'all', true);
    };
  }

  /**
   * Replaces inputs wholesale (URL, typed values, presets); the caller has validated them. `slotsInLinkOrder` (a link's
   * `roots`) numbers the roots as the link's lab did; `followLegs` (a typed ρ: only the legs changed, in forward mode)
   * follows the roots from the lengths before as a drag would, so none is renumbered; else they are numbered afresh.
   */
  apply(patch: Partial<ThreeRPRInputs>, slotsInLinkOrder: readonly number[] | null = null, followLegs = false): void {
    const from = this.inputs.rho;
    const follow = followLegs && this.inputs.mode === 'fk' && patch.mode !== 'ik';
    this.inputs = { ...this.inputs, ...patch };
    this.strokeStop = null;
    if (follow) this.tracker.follow(this.inputs.geometry, from, this.inputs.rho);
    else this.resetRoots(slotsInLinkOrder);
    this.update({}, 'all', true);
  }

  /**
   * Stretches the robot: the new design keeps the drawn platform where it is (B1 and φ), the legs take the lengths that
   * reach it. Refused when a length leaves its range, the platform is no triangle, or (forward mode) a leg would leave
   * its stroke.
   */
  private rubber(geometry: ThreeRPRGeometry, phi: number): boolean {
    const { d1, d2, d3 } = geometry;
    if (!lengthOk(d1) || !lengthOk(d2) || !lengthOk(d3)) return false;
    if (!(d1 < d2 + d3 && d2 < d1 + d3 && d3 < d1 + d2)) return false;
    const p = this.posture;
    const drawn: Pose = { x: p.B1.x, y: p.B1.y, phi };
    const rho = threeRPRInverse(geometry, drawn);
    const fk = this.inputs.mode === 'fk';
    if (fk && !threeRPRInStroke(geometry, rho)) return false;
    this.strokeStop = null;
    if (fk) {
      this.inputs = { ...this.inputs, geometry, rho, target: p.closed ? drawn : this.inputs.target, rootPhi: { re: phi, im: this.tracker.chosenRoot?.phi.im ?? 0 } };
      this.tracker.follow(geometry, rho, rho);
    } else this.inputs = { ...this.inputs, geometry, target: drawn };
    this.update({}, 'all', true);
    return true;
  }

  private resetRoots(slotsInLinkOrder: readonly number[] | null = null): void {
    const s = this.inputs;
    if (s.mode === 'fk') this.tracker.reset(s.geometry, s.rho, s.rootPhi, slotsInLinkOrder);
  }

  private update(patch: Partial<ThreeRPRInputs>, kind: 'posture' | 'mode' | 'all', geometryChanged = false): void {
    if (kind !== 'mode') this.startedFromLastReal = false;
    this.inputs = { ...this.inputs, ...patch };
    this.settle();
    this.changed.emit({ geometry: geometryChanged, mode: kind !== 'posture', posture: true });
  }

  /** Records the chosen root and the last closed pose in the state (forward), or the legs' lengths (inverse). */
  private settle(): void {
    this.postureCache = null;
    const p = this.posture;
    if (this.inputs.mode === 'fk') {
      const root = this.tracker.chosenRoot;
      this.inputs = { ...this.inputs, rootPhi: root?.phi ?? this.inputs.rootPhi, ...(p.pose ? { target: p.pose } : {}) };
    } else this.inputs = { ...this.inputs, rho: p.rho };
  }
}
