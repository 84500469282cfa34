// A robot declaration (issue 21 §2): the one typed object per robot that the lab shell (Lab.ts) reads (types, and someRobot to hold any of them).
//
// A robot brings its model (state, posture, branch rules), this declaration and its own views; the shell composes
// every declaration the same way: page skeleton, mode selector, readout, notices, Values sheet rows, undo, share,
// presets, dexterity and paths. What only one robot does (the 3RRR's slice, its roots in p2) stays in its views.
import type { Vec2 } from '../core';
import type { Catalogue } from '../i18n/en';
import type { Emitter } from '../model/Emitter';
import type { KinematicsMode, LabChange } from '../model/labTypes';
import type { Notice } from '../model/notice';
import type { ParameterKind } from '../model/typedValue';
import type { CanvasPanel, DrawLayer } from './CanvasPanel';
import type { LabViewOptions } from './LabController';
import type { RobotTools } from './robotTools';
import type { ReadoutField } from './Readout';

/** The `robot=` value of a link, e.g. 'five-bar', '3rrr', '3rpr'. */
export type RobotId = string;

/** What every robot state has: the mode and the design (by geometry key, in model units). */
export type RobotState = { readonly mode: KinematicsMode; readonly geometry: Readonly<Record<string, number>> };

/** What the shell needs of any robot model (FiveBarModel, ThreeRRRModel, …). */
export interface RobotModel<S extends RobotState = RobotState> {
  /** Fires once per change, saying what it touched (the shell redraws and refreshes from it). */
  readonly changed: Emitter<LabChange>;
  /** The inputs: mode, design, the mode's input and the chosen branches. */
  readonly state: Readonly<S>;
  /** Switches forward/inverse, keeping the drawn posture. */
  setMode(mode: KinematicsMode): void;
  /** Sets part or all of the state at once (a preset, a link). */
  apply(patch: Partial<S>): void;
  /** Returns a function that puts the model back exactly as it is now (undo: no rounding, the same branches). */
  checkpoint(): () => void;
}

/** The state type of a model. */
export type StateOf<M extends RobotModel> = M['state'];

/** A design key: its URL key (also its label, its data-param and its Values sheet key) and what kind of number it is. */
export type GeometryField = {
  readonly key: string;
  /** A bar length (> 0) or a position/offset along an axis (may be zero or negative); the Values sheet's kind. */
  readonly kind: 'length' | 'position';
};

/** One input of a mode in the Values sheet: its URL key (angles in degrees, as in the URL), label, kind and value now. */
export type InputField<M> = {
  readonly key: string;
  readonly label: string;
  readonly kind: ParameterKind;
  /** The value the sheet shows (degrees for angles), or null when there is none. */
  readonly value: (m: M) => number | null;
};

/** A readout row of the posture group (p4): data-param key, label, kind and value (radians for angles; null: "—"). */
export type ReadoutDecl<M> = Omit<ReadoutField, 'value' | 'group'> & { readonly value: (m: M) => number | null };

/** A named design (preset=…): a full, closed starting state, and its display name in the page's language. */
export type PresetDecl<S> = {
  readonly id: string;
  readonly label: (text: Catalogue) => string;
  readonly state: S;
};

/** What p2 shows: the five-bar's joint plane (θ1, θ2), the 3RRR's complex φ plane (and its slice in forward mode). */
export type P2Kind = 'joint-plane' | 'complex-plane';

/**
 * One row of the interaction table (DESIGN.md §5) as data: a handle, the panel it sits in and what it does in each
 * mode. The robot's views turn these into Handle specs (handleTable.ts) with its drawing.
 */
export type HandleDecl<M> = {
  /** Accessible name and data-handle key, e.g. "θ1", "P", "A2". */
  readonly name: string;
  /** Input (yellow), design (magenta, off with lock=geometry) or a forward root (a disc in p2). */
  readonly kind: 'input' | 'geometry' | 'root';
  readonly panel: 'p1' | 'p2';
  /** Where it sits, in the panel's model coordinates. */
  readonly at: (m: M) => Vec2;
  /** What it does in forward and inverse mode; null: inactive in that mode. */
  readonly fk: HandleAction<M> | null;
  readonly ik: HandleAction<M> | null;
};

/** A handle's role in one mode: a drag (with its keyboard nudge) or a tap, and what it does in words. */
export type HandleAction<M> =
  | {
      readonly drag: (m: M, q: Vec2) => void;
      /** dx, dy ∈ {−1, 0, 1}; fine for Shift. */
      readonly nudge: (m: M, dx: number, dy: number, fine: boolean) => void;
      readonly hint: (text: Catalogue, m: M) => string;
    }
  | {
      readonly tap: (m: M) => void;
      readonly hint: (text: Catalogue, m: M) => string;
      /** When it may be tapped now (inactive otherwise, with `hint` still saying why). */
      readonly when?: (m: M) => boolean;
    };

/** What the shell gives a robot's views: the page's words and options, and the shared features' layers and hooks. */
export type RobotViewContext = {
  readonly text: Catalogue;
  readonly options: LabViewOptions;
  /** Number formatting in the page's locale. */
  readonly format: (v: number, digits: number) => string;
  /** A handle's drag began or ended (the shell records a drag as one undo step, and tells dexterity and paths). */
  readonly onDrag: (active: boolean) => void;
  /** True while a pointer drags a handle of this lab. */
  readonly dragging: () => boolean;
  /** Dexterity's ellipses, gauge and load: drawn last in p1's moving layer. */
  readonly overlay: DrawLayer;
  /** The path tool's layers over p1's and p2's curves. */
  readonly pathP1: DrawLayer;
  readonly pathP2: DrawLayer;
  /** Refreshes readout, handles, branch line and notice on the next frame (and reports a state change). */
  readonly refresh: () => void;
  /** The lab's element, once built (e.g. to rename p2's tab on a short screen). */
  readonly labElement: () => HTMLElement;
};

/** The branch line under the readout: its text and its data-* attributes (dataset keys, '' = attribute removed). */
export type BranchLine = { readonly text: string; readonly data: Readonly<Record<string, string>> };

/** The notice over p1: '' for none; `info` for an information (not a warning); `still` false while it must not move p1. */
export type LabNotice = {
  readonly message: string;
  readonly info?: boolean;
  readonly still?: boolean;
  /** Why the posture is open, as one short sentence without advice (the Values sheet quotes it when it refuses a value). */
  readonly cause?: string;
};

/** A robot's views for one lab: its panels and handles, and the robot-specific words and reactions. */
export type RobotViews = {
  /** p1, the robot. */
  readonly robotPanel: CanvasPanel;
  /** p2 (joint plane, complex plane). */
  readonly sidePanel: CanvasPanel;
  /** p1's legend (dexterity and paths add their scales to it). */
  readonly legend: HTMLElement;
  /** p2 as the dexterity and path tools draw in it (the five-bar's joint plane), or null. */
  readonly toolPanel: CanvasPanel | null;
  /** Every handle, refreshed once per posture frame. */
  readonly handles: readonly { refresh(): void }[];
  readonly branchLine: () => BranchLine;
  readonly notice: () => LabNotice;
  /** What the robot is doing, in words (the live region); null when nothing closes (the notice is said instead). */
  readonly describe: () => string | null;
  /** The model changed: the robot's own invalidations (curves, lazy layers), before p1 and p2 are redrawn. */
  readonly changed: (change: LabChange) => void;
  /** A drag ended (after dexterity and paths heard it). */
  readonly dragEnded?: () => void;
  /** Link entries of the robot's views (the 3RRR's view=slice), written after the robot's own keys. */
  readonly queryEntries?: () => [string, string][];
  /** Reads the views' link keys (after the robot's keys, before the state is applied), adding notices. */
  readonly applyQuery?: (params: URLSearchParams, notices: Notice[]) => void;
};

/** A link read on top of a model's state: the state, the refused values' notices, and how to apply it in full. */
export type QueryRead<S> = { readonly state: S; readonly notices: Notice[]; readonly apply: () => void };

/** The link's keys of a robot, read and written through the one query mechanism (src/model/robotQuery.ts). */
export type RobotQuery<M extends RobotModel> = {
  /** Reads `params` on top of the model's state (refused values keep the model's and add a notice). */
  readonly read: (params: URLSearchParams, model: M) => QueryRead<StateOf<M>>;
  /** The model's state as link text: robot, mode, the design, then the posture keys (no leading "?"). */
  readonly write: (model: M) => string;
  /** Every key the robot's lab reads from a link (page options aside): robotQueryKeys of its schema. */
  readonly keys: readonly string[];
};

/** What the shared features (dexterity, paths) are given of the robot, and its counts. */
export type RobotCapabilities<M> = {
  /** The robot's tools for the shared dexterity and path features: its adapters, loaded from its own lazy parts. */
  readonly tools: (m: M) => RobotTools;
  /** Actuated joints: the readout's torque rows τ1…τn. */
  readonly chains: number;
  /** The readout's effort rows, where they are not motor torques τ1…τn (the 3-RPR's leg forces f1…f3): their key and symbol. */
  readonly efforts?: { readonly param: string; readonly label: string };
  /**
   * Its rounds of the idle-time JIT warm-up (src/model/warmUp.ts WarmUp): makes a throwaway model and returns round k.
   * Run after load for the robots the page opened with, and in idle time once a robot is loaded later.
   */
  readonly warmUp?: () => (k: number) => number;
};

/** Everything the shell needs of one robot. */
export type RobotDeclaration<M extends RobotModel = RobotModel> = {
  readonly id: RobotId;
  /** The robot's name in the page's words (the switcher's label lives in the registry, src/robots/index.ts). */
  readonly name: (text: Catalogue) => string;
  /** CSS classes of the lab, e.g. 'lab-five-bar' (space-separated: a robot may also take the styles of its kind). */
  readonly className: string;
  /** The mode selector's radio group name, e.g. 'five-bar-mode'. */
  readonly modeSelectorName: string;
  /** What p2 shows, and what its compact tab is called. */
  readonly p2: { readonly kind: P2Kind; readonly tab: (text: Catalogue) => string };
  /** The design keys: their order is the URL's, the Values sheet's and the readout's. */
  readonly geometry: readonly GeometryField[];
  /** The Values sheet's input rows of each mode. */
  readonly inputs: Readonly<Record<KinematicsMode, readonly InputField<M>[]>>;
  /** The readout's posture rows (the shell adds the dexterity rows after them). */
  readonly readout: readonly ReadoutDecl<M>[];
  /** Named designs; the first is the default (Reset). */
  readonly presets: readonly PresetDecl<StateOf<M>>[];
  /** A model, from a state (the default design without one). */
  readonly createModel: (state?: StateOf<M>) => M;
  /** True when the drawn posture is a real, closed solution. */
  readonly closed: (m: M) => boolean;
  readonly query: RobotQuery<M>;
  /** The interaction table (DESIGN.md §5) as data. */
  readonly handles: readonly HandleDecl<M>[];
  /** Builds the robot's views for a lab. */
  readonly views: (model: M, context: RobotViewContext) => RobotViews;
  readonly capabilities: RobotCapabilities<M>;
};

/**
 * A declaration with its model type hidden, as the registry and the shell hold it: the one thing done with it is to
 * hand it, whole, to code generic in the model (the lab shell), so each robot's own types are checked where it is written.
 */
export type SomeRobot = {
  readonly id: RobotId;
  readonly use: <R>(f: <M extends RobotModel>(declaration: RobotDeclaration<M>) => R) => R;
};

/** Hides a declaration's model type (the registry's load() returns this). */
export const someRobot = <M extends RobotModel>(declaration: RobotDeclaration<M>): SomeRobot => ({
  id: declaration.id,
  use: (f) => f(declaration),
});
