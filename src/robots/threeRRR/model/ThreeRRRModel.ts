// The 3RRR lab's state and actions (paper §4.2): geometry, mode, inputs, the chosen forward root and working modes; derives posture and curves once per change.
import {
  angleOf,
  cross,
  distance,
  signOf,
  sub,
  threeRRRForwardInto,
  threeRRRInverseBranch,
  threeRRRJacobians,
  threeRRRLinesMeet,
  threeRRRWorkspace,
  wrapAngle,
  type Arc,
  type Pose,
  type Sign,
  type ThreeRRRGeometry,
  type Vec2,
} from '../../../core';
import { Emitter } from '../../../model/Emitter';
import type { KinematicsMode, LabChange } from '../../../model/labTypes';
import { lengthOk, offsetOk, POSITION_RANGE } from '../../../model/limits';
import type { LegsTriangleModel } from '../../../model/legsTriangleModel';
import { RootTracker, type LegsTriangleSolver } from '../../../model/legsTriangleRoots';
import {
  threeRRRForwardPosture,
  threeRRRInversePosture,
  type ThreeRRRInputs,
  type ThreeRRRPosture,
  type TrackedRoot,
  type Triple,
} from './threeRRRPosture';

const DEFAULT_GEOMETRY: ThreeRRRGeometry = { Qx: 2, Rx: 1, Ry: 1.75, h: 0.7, a1: 0.8, b1: 0.8, a2: 0.8, b2: 0.8, a3: 0.8, b3: 0.8 };
const DEFAULT_POSE: Pose = { x: 1, y: 0.6, phi: (10 * Math.PI) / 180 };
const DEFAULT_MODES: Triple<Sign> = [1, 1, 1];

/** A near-equilateral base with a visible workspace; the default pose has two real assemblies (checked in the tests). */
export const THREE_RRR_DEFAULT: ThreeRRRInputs = {
  mode: 'fk',
  geometry: DEFAULT_GEOMETRY,
  theta: threeRRRInverseBranch(DEFAULT_GEOMETRY, DEFAULT_POSE, DEFAULT_MODES) ?? [0, 0, 0],
  target: DEFAULT_POSE,
  rootPhi: { re: DEFAULT_POSE.phi, im: 0 },
  workingModes: DEFAULT_MODES,
};

/** |type2| of the chosen real solution below this draws the lines DA, EB, FC and where they (nearly) meet. */
export const SINGULARITY_AID_THRESHOLD = 0.3;

export type SingularityAid = {
  /** D→A, E→B, F→C: the lines along the distal bars. */
  lines: Triple<readonly [Vec2, Vec2]>;
  /** Their least-squares meeting point (null when they are parallel). */
  point: Vec2 | null;
  type2: number;
};

/** The 3RRR's forward solver as the root tracker calls it: cranks (θ1, θ2, θ3), distances over the largest bar. */
const ROOT_SOLVER: LegsTriangleSolver<ThreeRRRGeometry> = {
  solve: threeRRRForwardInto,
  scale: (g) => Math.max(g.h, g.b1, g.b2, g.b3),
};

const flip = (s: Sign): Sign => (s === 1 ? -1 : 1);
const finitePoint = (p: Vec2): boolean => Number.isFinite(p.x) && Number.isFinite(p.y);

export class ThreeRRRModel implements LegsTriangleModel<ThreeRRRGeometry> {
  readonly changed = new Emitter<LabChange>();
  /**
   * True from a switch to inverse mode made while the forward posture was open (a complex root) until the robot next
   * moves: inverse mode then starts from the last real posture, which the lab says.
   */
  startedFromLastReal = false;
  private inputs: ThreeRRRInputs;
  private readonly tracker = new RootTracker(ROOT_SOLVER);
  private postureCache: ThreeRRRPosture | null = null;
  private workspaceKey: { g: ThreeRRRGeometry; phi: number } | null = null;
  private workspaceCache: Arc[] = [];
  private aidCache: { posture: ThreeRRRPosture; aid: SingularityAid | null } | null = null;

  constructor(initial: ThreeRRRInputs = THREE_RRR_DEFAULT) {
    this.inputs = initial;
    this.resetRoots();
    this.settle();
  }

  get state(): Readonly<ThreeRRRInputs> {
    return this.inputs;
  }

  get posture(): ThreeRRRPosture {
    this.postureCache ??= this.inputs.mode === 'fk'
      ? threeRRRForwardPosture(this.inputs, this.tracker.chosenRoot)
      : threeRRRInversePosture(this.inputs);
    return this.postureCache;
  }

  /** The six forward roots by slot (forward mode; empty in inverse mode or for a degenerate design). */
  get roots(): readonly TrackedRoot[] {
    return this.inputs.mode === 'fk' ? this.tracker.roots : [];
  }

  /** Slot of the chosen forward root. */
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

  /** The cranks of the drawn posture (the shared p2 views' joints). */
  get joints(): Triple<number> {
    return this.posture.theta;
  }

  setJoints(joints: Triple<number>): void {
    this.setTheta(joints);
  }

  /** Boundary of the constant-orientation workspace at the drawn φ; rebuilt only when the design or φ changed. */
  get workspace(): readonly Arc[] {
    const g = this.inputs.geometry;
    const phi = this.posture.phi;
    if (this.workspaceKey?.g !== g || this.workspaceKey.phi !== phi) {
      this.workspaceKey = { g, phi };
      this.workspaceCache = threeRRRWorkspace(g, phi);
    }
    return this.workspaceCache;
  }

  /** Lines DA, EB, FC and their meeting point when the drawn real solution is close to a type-2 singularity. */
  get singularityAid(): SingularityAid | null {
    const p = this.posture;
    if (this.aidCache?.posture === p) return this.aidCache.aid;
    let aid: SingularityAid | null = null;
    if (p.pose) {
      const g = this.inputs.geometry;
      const { type2 } = threeRRRJacobians(g, p.theta, p.pose);
      if (Math.abs(type2) < SINGULARITY_AID_THRESHOLD) {
        aid = { lines: [[p.D, p.A], [p.E, p.B], [p.F, p.C]], point: threeRRRLinesMeet(g, p.theta, p.pose).point, type2 };
      }
    }
    this.aidCache = { posture: p, aid };
    return aid;
  }

  setMode(mode: KinematicsMode): void {
    if (mode === this.inputs.mode) return;
    const p = this.posture;
    this.startedFromLastReal = mode === 'ik' && !p.pose;
    if (mode === 'ik') {
      this.update({ mode, target: p.pose ?? this.inputs.target, workingModes: p.workingModes ?? this.inputs.workingModes }, 'mode');
    } else {
      this.inputs = { ...this.inputs, mode, theta: p.theta, rootPhi: { re: p.pose?.phi ?? this.inputs.target.phi, im: 0 } };
      this.resetRoots();
      this.update({}, 'mode');
    }
  }

  /** Forward input; the chosen root is followed by continuity from the previous angles. */
  setTheta(theta: Triple<number>): void {
    if (!theta.every(Number.isFinite)) return;
    const from = this.inputs.theta;
    // Kept in (−π, π], so keyboard steps past ±180° still give a link that restores them.
    this.inputs = { ...this.inputs, theta: [wrapAngle(theta[0]), wrapAngle(theta[1]), wrapAngle(theta[2])] };
    if (this.inputs.mode === 'fk') this.tracker.follow(this.inputs.geometry, from, this.inputs.theta);
    this.update({}, 'posture');
  }

  /**
   * A sample of a tracked path (issue 13): the cranks at `theta`, followed from the current angles so the slots keep
   * their numbers, and the chosen root the one nearest the sample's φ (real and imaginary parts), so a scrub that jumps
   * along the path shows the path's root, never a neighbour's.
   */
  showPathSample(theta: Triple<number>, phi: { re: number; im: number }): void {
    if (this.inputs.mode !== 'fk' || !theta.every(Number.isFinite) || !Number.isFinite(phi.re) || !Number.isFinite(phi.im)) return;
    const from = this.inputs.theta;
    this.inputs = { ...this.inputs, theta: [wrapAngle(theta[0]), wrapAngle(theta[1]), wrapAngle(theta[2])] };
    this.tracker.follow(this.inputs.geometry, from, this.inputs.theta);
    let nearest = this.tracker.chosen, best = Infinity;
    for (const root of this.tracker.roots) {
      const d = Math.hypot(wrapAngle(root.phi.re - phi.re), root.phi.im - phi.im);
      if (d < best) {
        best = d;
        nearest = root.slot;
      }
    }
    this.tracker.choose(nearest);
    this.update({}, 'posture');
  }

  /** Shows forward root `slot` (a tap in the complex plane). */
  chooseRoot(slot: number): void {
    if (this.inputs.mode !== 'fk' || !this.tracker.choose(slot)) return;
    this.update({}, 'mode');
  }

  /** Inverse input: the platform pose. */
  setTarget(pose: Pose): void {
    if (!Number.isFinite(pose.x) || !Number.isFinite(pose.y) || !Number.isFinite(pose.phi)) return;
    if (Math.abs(pose.x) > POSITION_RANGE.max || Math.abs(pose.y) > POSITION_RANGE.max) return;
    this.update({ target: { x: pose.x, y: pose.y, phi: wrapAngle(pose.phi) } }, 'posture');
  }

  /** Rotates the platform about G so that B points at `q` (the B handle in inverse mode). */
  rotateTowards(q: Vec2): void {
    const t = this.inputs.target;
    if (!finitePoint(q) || (q.x === t.x && q.y === t.y)) return;
    // B sits at angle φ − π/6 seen from G.
    this.setTarget({ ...t, phi: angleOf(t, q) + Math.PI / 6 });
  }

  flipWorkingMode(chain: 0 | 1 | 2): void {
    const wm = this.inputs.workingModes;
    this.update({ workingModes: [chain === 0 ? flip(wm[0]) : wm[0], chain === 1 ? flip(wm[1]) : wm[1], chain === 2 ? flip(wm[2]) : wm[2]] }, 'mode');
  }

  /** Rubber drag of Q along the x axis: QE stretches (Qx, a2), E and everything else stay. Returns false if refused. */
  moveQ(x: number): boolean {
    if (!offsetOk(x)) return false;
    const E = this.posture.E;
    const Q = { x, y: 0 };
    const a2 = distance(Q, E);
    if (!lengthOk(a2)) return false;
    const t = this.posture.theta;
    return this.rubber({ ...this.inputs.geometry, Qx: x, a2 }, [t[0], angleOf(Q, E), t[2]]);
  }

  /** Rubber drag of R: RF stretches (Rx, Ry, a3), F stays. */
  moveR(q: Vec2): boolean {
    if (!offsetOk(q.x) || !offsetOk(q.y)) return false;
    const F = this.posture.F;
    const a3 = distance(q, F);
    if (!lengthOk(a3)) return false;
    const t = this.posture.theta;
    return this.rubber({ ...this.inputs.geometry, Rx: q.x, Ry: q.y, a3 }, [t[0], t[1], angleOf(q, F)]);
  }

  /** Rubber drag of elbow D, E or F: both bars of that chain stretch so the base joint and the platform stay. */
  moveElbow(chain: 0 | 1 | 2, q: Vec2): boolean {
    if (!finitePoint(q)) return false;
    const p = this.posture;
    const base = [p.P, p.Q, p.R][chain] as Vec2;
    const vertex = [p.A, p.B, p.C][chain] as Vec2;
    const a = distance(base, q);
    const b = distance(q, vertex);
    if (!lengthOk(a) || !lengthOk(b)) return false;
    const g = this.inputs.geometry;
    const geometry = chain === 0 ? { ...g, a1: a, b1: b } : chain === 1 ? { ...g, a2: a, b2: b } : { ...g, a3: a, b3: b };
    const theta: [number, number, number] = [p.theta[0], p.theta[1], p.theta[2]];
    theta[chain] = angleOf(base, q);
    return this.rubber(geometry, theta);
  }

  /** Rubber drag of A: the platform grows or shrinks about G (h = √3·|A − G|, φ kept); b1, b2, b3 stretch so D, E, F stay. */
  moveA(q: Vec2): boolean {
    if (!finitePoint(q)) return false;
    const p = this.posture;
    const h = Math.sqrt(3) * distance(q, p.G);
    if (!lengthOk(h)) return false;
    const r = h / Math.sqrt(3);
    // The new vertices along the same rays from G.
    const at = (angle: number): Vec2 => ({ x: p.G.x + r * Math.cos(p.phi + angle), y: p.G.y + r * Math.sin(p.phi + angle) });
    const b1 = distance(p.D, at((7 * Math.PI) / 6));
    const b2 = distance(p.E, at(-Math.PI / 6));
    const b3 = distance(p.F, at(Math.PI / 2));
    if (!lengthOk(b1) || !lengthOk(b2) || !lengthOk(b3)) return false;
    return this.rubber({ ...this.inputs.geometry, h, b1, b2, b3 }, [p.theta[0], p.theta[1], p.theta[2]]);
  }

  /**
   * A way back to exactly this state, the tracked roots included (the parameter sheet undoes an impossible typed value
   * with it: going back through the URL would round every number and could renumber the roots).
   */
  checkpoint(): () => void {
    const inputs = this.inputs;
    const restoreRoots = this.tracker.snapshot();
    return () => {
      this.inputs = inputs;
      restoreRoots();
      this.update({}, 'all', true);
    };
  }

  /**
   * Replaces inputs wholesale (URL, typed values, presets); the caller has validated them. `slotsInLinkOrder` (a link's
   * `roots` key, threeRRRRootOrder.ts) numbers the roots as the link's lab did; `followCranks` (a typed θ: only the
   * cranks changed, in forward mode) follows the roots from the angles before as a drag would, so none is renumbered;
   * else they are numbered afresh.
   */
  apply(patch: Partial<ThreeRRRInputs>, slotsInLinkOrder: readonly number[] | null = null, followCranks = false): void {
    const from = this.inputs.theta;
    const follow = followCranks && this.inputs.mode === 'fk' && patch.mode !== 'ik';
    this.inputs = { ...this.inputs, ...patch };
    if (follow) this.tracker.follow(this.inputs.geometry, from, this.inputs.theta);
    else this.resetRoots(slotsInLinkOrder);
    this.update({}, 'all', true);
  }

  /**
   * Stretches the robot: the new design and angles keep the drawn platform where it is. Working modes are re-read from the
   * stretched posture chain by chain (where that chain closes), so nothing jumps.
   */
  private rubber(geometry: ThreeRRRGeometry, theta: Triple<number>): boolean {
    const p = this.posture;
    const drawn: Pose = { x: p.G.x, y: p.G.y, phi: p.phi };
    const vertices = [p.A, p.B, p.C] as const;
    const bases = [{ x: 0, y: 0 }, { x: geometry.Qx, y: 0 }, { x: geometry.Rx, y: geometry.Ry }] as const;
    const lengths = [[geometry.a1, geometry.b1], [geometry.a2, geometry.b2], [geometry.a3, geometry.b3]] as const;
    const wm = this.inputs.workingModes;
    const readMode = (i: 0 | 1 | 2): Sign => {
      const [a, b] = lengths[i];
      const O = bases[i];
      const V = vertices[i];
      const D = { x: O.x + a * Math.cos(theta[i]), y: O.y + a * Math.sin(theta[i]) };
      // Only a chain that closes (its distal bar reaches its vertex) has a working mode to read.
      return Math.abs(distance(D, V) - b) <= 1e-9 * Math.max(1, b) ? signOf(cross(sub(D, O), sub(V, D))) : wm[i];
    };
    const modes: Triple<Sign> = [readMode(0), readMode(1), readMode(2)];
    const closed = p.closed;
    this.inputs = {
      ...this.inputs,
      geometry,
      theta,
      target: closed ? drawn : this.inputs.target,
      rootPhi: this.tracker.chosenRoot?.phi ?? this.inputs.rootPhi,
      workingModes: modes,
    };
    if (this.inputs.mode === 'fk') this.tracker.follow(geometry, theta, theta);
    this.update({}, 'all', true);
    return true;
  }

  private resetRoots(slotsInLinkOrder: readonly number[] | null = null): void {
    const s = this.inputs;
    if (s.mode === 'fk') this.tracker.reset(s.geometry, s.theta, s.rootPhi, slotsInLinkOrder);
  }

  private update(patch: Partial<ThreeRRRInputs>, kind: 'posture' | 'mode' | 'all', geometryChanged = false): void {
    if (kind !== 'mode') this.startedFromLastReal = false;
    const wmChanged = patch.workingModes !== undefined;
    this.inputs = { ...this.inputs, ...patch };
    this.settle();
    this.changed.emit({ geometry: geometryChanged, mode: kind !== 'posture' || wmChanged, posture: true });
  }

  /** Records the chosen root and the last closed pose in the state, so the robot resumes from them after a "broken" stretch. */
  private settle(): void {
    this.postureCache = null;
    const p = this.posture;
    if (this.inputs.mode === 'fk') {
      const root = this.tracker.chosenRoot;
      this.inputs = { ...this.inputs, rootPhi: root?.phi ?? this.inputs.rootPhi, ...(p.pose ? { target: p.pose } : {}) };
    } else {
      this.inputs = { ...this.inputs, theta: p.theta };
    }
  }
}
