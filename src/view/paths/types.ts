// What the page and the paths lazy part pass each other (issue 13): types only, so neither copies the other's code.
import type { CanvasPanel, DrawLayer } from '../CanvasPanel';
import type { Handle } from '../Handle';
import type { LabChange } from '../../model/labTypes';
import type { Notice, NoticeId } from '../../model/notice';
import type { PathSample, TrackedPath, Vec2 } from '../../core';
import type { PathCsvTable } from '../../model/pathCsv';
import type { PathDefinition } from '../../model/pathQuery';
import type { PathRobotSpec } from '../../model/pathRobot';

/**
 * What the path tool needs of a robot (issue 13; issue 21: each robot supplies it from its own folder,
 * src/robots/<robot>/tools/pathTools.ts, a lazy part loaded with the tool): its current posture and branches, its
 * tracked paths from the core, and how a sample is shown (set as a drag would set it).
 */
export type PathRobot = {
  /** The `robot=` id (the exported files' names). */
  id: string;
  /** Its joint variables, orientation, CSV labels and link example. */
  spec: PathRobotSpec;
  mode: () => 'ik' | 'fk';
  /** The point a task path moves (P, G, B1): the inverse input (the target), or where it is in forward mode. */
  gripper: () => Vec2;
  /** The platform angle now (the target's in inverse mode, the chosen root's real part in forward mode); 0 without an orientation. */
  phi: () => number;
  /** The joint variables now (radians for angles, model units for lengths). */
  theta: () => number[];
  /** A length that makes a new path visible but not huge: half the mean bar length. */
  size: () => number;
  /** What a tracked path depends on besides the path: the design and the branches (compared by identity and text). */
  key: () => unknown[];
  track: (def: PathDefinition, count: number, phi0: number) => TrackedPath;
  /** A file's table: poses with the current working modes, joint values with the forward solution tracked from the current one. */
  trackTable: (table: PathCsvTable, kind: 'pose' | 'angles', phi0: number) => TrackedPath;
  show: (sample: PathSample) => void;
  setMode: (mode: 'ik' | 'fk') => void;
};

export type PathDeps = {
  robotPanel: CanvasPanel;
  /** The five-bar's (θ1, θ2) panel (a forward path is drawn and edited there), or null. */
  jointPanel: CanvasPanel | null;
  /** The lab's element: the part puts its bar under p1 (.lab-main) and its plots in the side (.lab-side). */
  labElement: HTMLElement;
  /** Every panel of the page: the PNG export draws p1 and the side column's panels that are on screen. */
  panels: ReadonlySet<CanvasPanel>;
  /** p1's legend (the part adds the path's marks to it). */
  legend: HTMLElement;
  /** The page's language: the part carries its own words (src/i18n/pathWords.ts). */
  language: string;
  format: (v: number, digits: number) => string;
  /** A refused value said in the page's language: the catalogue's notices, or those in `words` (the part's CSV notices). */
  formatNotice: (n: Notice, words?: Readonly<Partial<Record<NoticeId, string>>>) => string;
  /** The page's frame scheduler (one requestAnimationFrame loop for the page). */
  schedule: (task: () => void) => void;
  /** The page's Handle class (its picking, keys and words), bound to the page's panels. */
  Handle: typeof Handle;
  /** The robot, through its path tools. */
  robot: PathRobot;
  onDrag: (active: boolean) => void;
  /** A gesture is in progress (a drag of a handle, a playback): the tracked path is a draft until it ends. */
  dragging: () => boolean;
  /**
   * The path's link value changed (null: no path); the page keeps it and records the change (URL, undo). `corrected`:
   * a link's (or an early undo state's) value refused, which the URL follows but undo does not record as a step.
   */
  setValue: (value: string | null, corrected?: boolean) => void;
  /** Messages for the page's notice (a refused `path` in a link). */
  notify: (messages: string[]) => void;
  /** The one mode the page allows (modes=fk|ik), or null: a file or link path of the other mode is refused, not switched to. */
  fixedMode: 'fk' | 'ik' | null;
};

export type PathView = {
  /** Opens or closes the path bar (the Path tool). */
  toggle: () => void;
  /** After every model change (the part recomputes the tracked path when the design or a branch changed). */
  modelChanged: (change: LabChange) => void;
  /** A gesture ended: a draft tracked path becomes exact. */
  dragEnded: () => void;
  /** The path and its event marks, drawn with p1's curves (and p2's for a five-bar forward path). */
  drawP1: DrawLayer;
  drawP2: DrawLayer;
  /**
   * A link's `path` value: the path it defines, or a notice and the current path kept. `at`: the link's scrubber
   * position s (the robot already stands there: its posture is in the link too).
   */
  applyValue: (raw: string, at?: number) => void;
  /** Where the scrubber is (s ∈ [0, 1]); 0 without a path. */
  readonly at: number;
  /** The exact path now (undo), and back to one (null: no path). */
  snapshot: () => unknown;
  restore: (state: unknown) => void;
};
