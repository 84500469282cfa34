// What the page and the dexterity lazy part pass each other (issue 12), and what a robot supplies them (issue 21): types only, so neither copies the other's code.
import type { GainEllipse, Vec2 } from '../../core';
import type { CanvasPanel, DrawLayer } from '../CanvasPanel';
import type { HandleSpec } from '../Handle';
import type { DexterityOptions } from '../../model/dexterityQuery';
import type { MapKernels, MapRequest } from './mapJob';

/** A load on the gripper: a force (Fx, Fy), and a moment M where the robot's platform turns (0 otherwise). */
export type DexterityLoad = { Fx: number; Fy: number; M: number };

/**
 * What the dexterity view needs of a robot (issue 21: each robot implements it in its own folder,
 * src/robots/<robot>/tools/dexterityTools.ts, a lazy part loaded with the view). Every reading is of the lab's model
 * now; a method may throw for a refused design (the view reads that as "nothing to show").
 */
export type DexterityAdapter = {
  /** ℓ: the mean bar length, the unit the ellipses and the load are drawn in (so they scale with the robot). */
  characteristicLength: () => number;
  /** Where the load acts and the ellipses are drawn (P, G, B1…), or null while the loop is open. */
  gripper: () => Vec2 | null;
  /** κ of the posture (Infinity at a singularity), or null while the loop is open. */
  kappa: () => number | null;
  /**
   * The actuator efforts that hold the load, −Jᵀ·load: motor torques (length × force), or forces for prismatic legs
   * (force units); ±Infinity where unbounded, null while the loop is open.
   */
  efforts: (load: DexterityLoad) => readonly number[] | null;
  /** The velocity and force ellipses at the gripper, and the rotation gain |φ̇| per unit joint speed of a platform that turns (else null). */
  ellipses: () => { velocity: GainEllipse; force: GainEllipse; rotationGain: number | null };
  /** The maps of the current state: p1's (task space), and p2's (joint space) where the robot has a joint panel. */
  mapRequests: (size: number) => { task: MapRequest; joint: MapRequest | null };
  /** The kernels of those requests, for the main-thread fallback (the robot's map worker runs the same). */
  mapKernels: MapKernels;
  /** The script of the robot's map worker (its dexterity part: the shared loop with these kernels), or null to compute on the main thread. */
  mapWorker: string | null;
  /** A posture change alone (not the design or a branch) can change the maps (the 3RRR's forward φ). */
  mapsFollowPosture: boolean;
  /** The actuators are prismatic legs (the 3-RPR): the legend's scales say δρ and f (forces), not δθ and τ. */
  legs?: boolean;
};


export type DexterityDeps = {
  robotPanel: CanvasPanel;
  /** The five-bar's (θ1, θ2) panel, or null. */
  jointPanel: CanvasPanel | null;
  /** p1's legend (the part adds the scales of its drawings to it). */
  legend: HTMLElement;
  /** The page's language: the part carries its own words (dexterityEn / dexterityEs). */
  language: string;
  format: (v: number, digits: number) => string;
  /** The page's frame scheduler (one requestAnimationFrame loop for the page). */
  schedule: (task: () => void) => void;
  /** Makes a handle on p1 with the page's Handle class (its picking, keys and words). */
  addHandle: (spec: HandleSpec) => { refresh: () => void };
  /** The robot, through its dexterity adapter. */
  robot: DexterityAdapter;
  /** The load has a moment M (a platform that turns): its dial handle and drawing. */
  withMoment: boolean;
  /** What is shown and the load, now (the page replaces its options on every change). */
  options: () => Readonly<DexterityOptions>;
  dragging: () => boolean;
  /** The lab's readout refresh (a map and its GCI arrived, the load moved). */
  refreshReadout: () => void;
  /** New options from a switch or the load handles: the page keeps them and records the change (URL, undo). */
  setOptions: (options: DexterityOptions) => void;
  onDrag: (active: boolean) => void;
};

export type DexterityView = {
  /** The model changed; `design` when the design or a branch did (the maps depend on it). */
  update: (design: boolean) => void;
  /** The options changed (a link, undo). */
  optionsChanged: () => void;
  /** Ellipses, gauge and load arrow, drawn last in p1's moving layer. */
  drawOverlay: DrawLayer;
  kappa: () => number | null;
  gci: () => number | null;
  /** τ = −Jᵀ·load, ±Infinity where unbounded; null while the load is off or the loop is open. */
  torque: (i: number) => number | null;
};
