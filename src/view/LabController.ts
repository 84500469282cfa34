// What the page shell needs from a lab: its element, its URL state both ways, presets, a plain-language summary, and a view reset.
import type { KinematicsMode } from '../model/labTypes';
import type { CanvasPanel } from './CanvasPanel';
import type { Notice } from '../model/notice';
import type { PanelId } from '../model/pageOptions';
import type { ParameterKind } from '../model/typedValue';

/** One value the parameter sheet can set: its URL key (angles in degrees, as in the URL), label and current value. */
export type ParameterSpec = { key: string; label: string; kind: ParameterKind; value: () => number | null };

/** The `robot=` value of a link (src/view/robot.ts). */
export type { RobotId } from './robot';
import type { RobotId } from './robot';

export type LabViewOptions = {
  /** BCP 47 tag for number formatting. */
  locale: string;
  /** Magenta geometry handles are off (lock=geometry). */
  geometryLocked: boolean;
  /** The one mode this lab may use (modes=fk|ik), or null for both. */
  fixedMode: KinematicsMode | null;
  /** Panels shown (panels=); p1 is always shown. */
  panels: ReadonlySet<PanelId>;
  /** Called once per frame in which the state changed (URL, announcements, embedding). */
  onStateChange: () => void;
  /** The state was corrected, not changed (a link's path refused once its part loaded): the URL follows, undo does not. */
  onStateCorrected?: () => void;
  /** Messages for the page's notice that arrive after applyQuery returned (a link's path, read once its part loaded). */
  notify?: (messages: string[]) => void;
};

export interface LabController {
  readonly robot: RobotId;
  readonly element: HTMLElement;
  /** p1, the robot (the first-visit hint is placed in it, issue 20 §4). */
  readonly robotPanel: CanvasPanel;
  /** True while a pointer drags one of its handles. */
  readonly dragging: boolean;
  /** Every key the lab reads from a link (page options aside), for the notices on the others. */
  readonly linkKeys: readonly string[];
  /** The lab's state as a URL query (no leading "?"); with `mode`, the state it would have after switching to that mode (for a one-mode link). */
  query(mode?: KinematicsMode): string;
  /** Returns a function that puts the lab back exactly as it is now (no rounding, the same branches and roots). */
  checkpoint(): () => void;
  /** Applies a URL query on top of the current state; returns a notice for every refused value. */
  applyQuery(params: URLSearchParams): Notice[];
  /** Named designs, with their display names. */
  readonly presets: readonly { id: string; label: string }[];
  /** Loads a named design; false when there is none of that name. */
  applyPreset(id: string): boolean;
  /** What the robot is doing, in words, for the live region. */
  describe(): string;
  /** Fits the robot panel to the design again. */
  resetView(): void;
  /** True when the drawn posture is a real, closed solution. */
  readonly closed: boolean;
  /** Why the drawn posture is open, in one sentence where the robot can say it ('' otherwise). */
  readonly openCause: string;
  /** The design parameters and the inputs of the current mode, for the parameter sheet. */
  readonly parameters: readonly ParameterSpec[];
  /** Opens or closes the path tool (issue 13). */
  togglePath(): void;
}
