// What the page and the dexterity lazy part pass each other (issue 12): types only, so neither copies the other's code.
import type { FiveBarGeometry, Pose, Sign, ThreeRRRGeometry, Vec2 } from '../../core';
import type { CanvasPanel, DrawLayer } from '../CanvasPanel';
import type { HandleSpec } from '../Handle';
import type { DexterityOptions } from '../../model/dexterityQuery';
import type { FiveBarModel } from '../../robots/fiveBar/model/FiveBarModel';
import type { ThreeRRRModel } from '../../robots/threeRRR/model/ThreeRRRModel';

/** The lab's current design, branches and posture, as the part reads it (P / pose null while the loop is open). */
export type DexteritySource =
  | { robot: 'five-bar'; geometry: FiveBarGeometry; workingModes: readonly [Sign, Sign]; assemblyMode: Sign; theta: readonly [number, number]; P: Vec2 | null }
  | { robot: '3rrr'; geometry: ThreeRRRGeometry; workingModes: readonly [Sign, Sign, Sign]; phi: number; theta: readonly [number, number, number]; pose: Pose | null };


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
  /** The worker script, or null to compute on the main thread. */
  workerUrl: string | null;
  /** The lab's model (its posture and state are read through sourceOf, in the part). */
  model: { robot: 'five-bar'; model: FiveBarModel } | { robot: '3rrr'; model: ThreeRRRModel };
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
