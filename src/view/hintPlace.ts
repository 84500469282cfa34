// Where the first-visit hint goes in p1 (issue 20 §4): a place that covers no handle and no button, legend or notice, or none at all.

export type Rect = { x0: number; y0: number; x1: number; y1: number };
export type Size = { width: number; height: number };
export type Point = { x: number; y: number };

/** Room a handle's target needs around its centre (CSS px): a 48 px touch target is 24 px from its centre. */
export const HINT_HANDLE_ROOM = 24;
/** The hint's distance from p1's edges, and the gap it keeps from the buttons, the legend and the notice (CSS px). */
const MARGIN = 8;
const GAP = 4;
/** The step (CSS px) of the search down p1 for a free height. */
const STEP = 8;

export type HintPlaceInput = {
  panel: Size;
  hint: Size;
  /** Where the hint is now: kept while it is still free, so it does not jump about while the view pans. */
  current: Point | null;
  /** What the rectangle would hide of the panel's handles (CanvasPanel.handleWeightIn): 0 when it hides none. */
  handleWeight: (xMin: number, xMax: number, yMin: number, yMax: number) => number;
  /** The panel's buttons, its legend and the notice, in panel px. */
  obstacles: readonly Rect[];
};

const overlaps = (a: Rect, b: Rect): boolean => a.x0 < b.x1 + GAP && b.x0 < a.x1 + GAP && a.y0 < b.y1 + GAP && b.y0 < a.y1 + GAP;

/**
 * The top-left corner of a place for the hint: its current place if still free, else the first free one from p1's top
 * down (centred, then left, then right at each height), where no handle's target reaches into it and it overlaps no
 * obstacle. Null when there is none: then the hint is not shown, rather than cover a handle or take its touch.
 */
export function placeHint(input: HintPlaceInput): Point | null {
  const { panel, hint } = input;
  const free = (p: Point): boolean => {
    const r = { x0: p.x, y0: p.y, x1: p.x + hint.width, y1: p.y + hint.height };
    if (r.x0 < MARGIN - 0.5 || r.y0 < MARGIN - 0.5 || r.x1 > panel.width - MARGIN + 0.5 || r.y1 > panel.height - MARGIN + 0.5) return false;
    if (input.obstacles.some((o) => overlaps(r, o))) return false;
    const room = HINT_HANDLE_ROOM;
    return input.handleWeight(r.x0 - room, r.x1 + room, r.y0 - room, r.y1 + room) === 0;
  };
  if (input.current && free(input.current)) return input.current;
  const right = panel.width - MARGIN - hint.width;
  const xs = [(panel.width - hint.width) / 2, MARGIN, right];
  for (let y = MARGIN; y <= panel.height - MARGIN - hint.height; y += STEP) {
    for (const x of xs) {
      const p = { x: Math.round(x), y };
      if (free(p)) return p;
    }
  }
  return null;
}
