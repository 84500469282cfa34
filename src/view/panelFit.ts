// Where a panel's own buttons are, and the parts of the panel they leave free: so the home view, its tick labels and a dragged handle stay clear of them (issue 20 §2–3).
import type { Vec2 } from '../core';

/** A rectangle in CSS px of a panel, e.g. what one of its buttons covers. */
export type Box = { x0: number; y0: number; x1: number; y1: number };

/** Room in CSS px a plot needs around its home bounds (its tick and axis labels). */
export type Room = { left: number; right: number; top: number; bottom: number };

/** Space kept between a button and what it must not cover (CSS px). */
export const BUTTON_GAP = 6;

export const overlaps = (a: Box, b: Box): boolean => a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;

/**
 * The parts of a width × height panel its buttons leave free: each button sits at an edge or a corner, and a free part
 * is cut along either its inner horizontal edge (a band above or below) or its inner vertical one (a strip beside),
 * every combination once (the caller keeps the one its drawing fits biggest in).
 */
export function freeAreas(width: number, height: number, buttons: readonly Box[]): Box[] {
  const areas: Box[] = [];
  for (let choice = 0; choice < 1 << buttons.length; choice++) {
    const a = { x0: 0, y0: 0, x1: width, y1: height };
    buttons.forEach((b, k) => {
      if (((choice >> k) & 1) === 0) {
        if (b.y0 + b.y1 < height) a.y0 = Math.max(a.y0, b.y1 + BUTTON_GAP);
        else a.y1 = Math.min(a.y1, b.y0 - BUTTON_GAP);
      } else if (b.x0 + b.x1 < width) a.x0 = Math.max(a.x0, b.x1 + BUTTON_GAP);
      else a.x1 = Math.min(a.x1, b.x0 - BUTTON_GAP);
    });
    if (a.x1 > a.x0 && a.y1 > a.y0) areas.push(a);
  }
  return areas;
}

/** True when the view point is within `pad` px of a button. */
export function underButton(p: Vec2, buttons: readonly Box[], pad: number): boolean {
  return buttons.some((b) => p.x > b.x0 - pad && p.x < b.x1 + pad && p.y > b.y0 - pad && p.y < b.y1 + pad);
}

/**
 * The view point moved out from under every button (by `pad` px) towards the panel's middle: below a button at the
 * top, above one at the bottom. A dragged handle slides along the button's edge instead of going under it.
 */
export function clearOfButtons(p: Vec2, buttons: readonly Box[], pad: number, height: number): Vec2 {
  let { y } = p;
  for (const b of buttons) if (underButton({ x: p.x, y }, [b], pad)) y = b.y0 + b.y1 < height ? b.y1 + pad : b.y0 - pad;
  return y === p.y ? p : { x: p.x, y };
}
