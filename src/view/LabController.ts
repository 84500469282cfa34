// What the page shell needs from a lab: its element, its URL state both ways, and a view reset.

export type RobotId = 'five-bar' | '3rrr';

export interface LabController {
  readonly robot: RobotId;
  readonly element: HTMLElement;
  /** The lab's state as a URL query (no leading "?"). */
  query(): string;
  /** Applies a URL query on top of the current state; returns a notice for every refused value. */
  applyQuery(params: URLSearchParams): string[];
  /** Fits the robot panel to the design again. */
  resetView(): void;
}
