// Where the notice over p1 goes (issue 10 §10, issue 20 §5): off the handles, inside p1, below its buttons, clear of its tick labels. A lazy part's (noticePart.ts), loaded with the lab.
import type { CanvasPanel } from './CanvasPanel';
import { gridLabelRoom } from './draw';
import { overlaps } from './panelFit';

/** Room a handle's target needs around its centre (CSS px), and the notice's margins from p1's edges (styles.css). */
const HANDLE_ROOM = 24;
const NOTICE_MARGIN = 8;
const NOTICE_TOP = 64;
const NOTICE_RIGHT = 8;
/** The step (CSS px) of the search for a free height when both edges have handles. */
const NOTICE_SWEEP = 16;
/** What a place that leaves p1 or covers one of its buttons weighs: more than every handle together, so any other wins. */
const OUTSIDE = 1000;
/** The notice's heights for its message, full width and half width: measured once per message and left edge, not per frame. */
const noticeHeights = new WeakMap<HTMLElement, { text: string; full: number; narrow: number }>();

interface NoticePlace {
  /** Distance from p1's top edge (CSS px), or null for the lower edge (the usual place, which follows a resize). */
  top: number | null;
  narrow: boolean;
  end: boolean;
}

function measure(notice: HTMLElement, message: string, left: string): { full: number; narrow: number } {
  let known = noticeHeights.get(notice);
  if (known?.text !== message + left) {
    const wasNarrow = notice.classList.contains('notice-narrow');
    notice.classList.remove('notice-narrow');
    const full = notice.offsetHeight;
    notice.classList.add('notice-narrow');
    const narrow = notice.offsetHeight;
    notice.classList.toggle('notice-narrow', wasNarrow);
    known = { text: message + left, full, narrow };
    noticeHeights.set(notice, known);
  }
  return known;
}

/** The notice's insets last worked out and written, with the view they are of (a drag places the notice every frame). */
const insets = new WeakMap<HTMLElement, { key: string; left: number; bottom: number }>();

/**
 * The notice's left and bottom insets clear of p1's tick labels, worked out again only when the view changed: placing
 * runs in every frame of a drag, and the labels' font size reads the window's width, which would force a layout there.
 */
function labelRoom(notice: HTMLElement, panel: CanvasPanel): { left: number; bottom: number } {
  const t = panel.transform;
  const key = `${String(t.scale)} ${String(t.originY)} ${String(panel.width)} ${String(panel.height)}`;
  let known = insets.get(notice);
  if (known?.key !== key) {
    const labels = gridLabelRoom(t, panel.width, panel.height);
    const left = Math.max(NOTICE_MARGIN, Math.ceil(labels.left) + 4);
    const bottom = Math.max(NOTICE_MARGIN, Math.ceil(labels.bottom) + 4);
    // Written only when they change: a same-value write still costs style work.
    if (left !== known?.left) notice.style.setProperty('--notice-left', `${String(left)}px`);
    if (bottom !== known?.bottom) notice.style.setProperty('--notice-bottom', `${String(bottom)}px`);
    known = { key, left, bottom };
    insets.set(notice, known);
  }
  return known;
}

/** The places to try, in order of preference: the edges at full width, the corners at half width, then any height. */
function* noticePlaces(panelHeight: number, heights: { full: number; narrow: number }, bottom: number): Generator<NoticePlace> {
  yield { top: null, narrow: false, end: false };
  yield { top: NOTICE_TOP, narrow: false, end: false };
  for (const top of [null, NOTICE_TOP]) for (const end of [false, true]) yield { top, narrow: true, end };
  for (const narrow of [false, true]) {
    const lowest = panelHeight - bottom - (narrow ? heights.narrow : heights.full);
    for (let top = lowest - NOTICE_SWEEP; top > NOTICE_TOP; top -= NOTICE_SWEEP) {
      for (const end of narrow ? [false, true] : [false]) yield { top, narrow, end };
    }
  }
}

/**
 * Places the shown notice over p1 where it covers no handle nor the gripper when it takes no input (forward mode: the
 * student watches it, e.g. after the loop around a cusp): at p1's lower edge, else its upper edge, else half as wide in
 * one of the four corners, else at the first free height, else where it covers fewest handles that take input (and
 * then fewest others); always inside p1, below its buttons, right of its y labels and above its x labels. With
 * `mayMakeRoom`, where every place covers a handle it takes p1's lower edge and has p1 make room there (true then).
 */
export function placeNotice(notice: HTMLElement, panel: CanvasPanel, mayMakeRoom = false): boolean {
  const message = notice.textContent;
  if (notice.hidden || message === '') return false;
  // Clear of p1's tick labels: right of the y labels' column, above the x labels' row (styles.css reads the two).
  const { left, bottom } = labelRoom(notice, panel);
  const leftPx = `${String(left)}px`;
  const heights = measure(notice, message, leftPx);
  const fullRight = panel.width - NOTICE_RIGHT;
  const narrowWidth = (fullRight - left) / 2;
  let best: NoticePlace = { top: null, narrow: false, end: false };
  let fewest = Infinity;
  for (const place of noticePlaces(panel.height, heights, bottom)) {
    const height = place.narrow ? heights.narrow : heights.full;
    const x0 = place.narrow && place.end ? fullRight - narrowWidth : left;
    const x1 = place.narrow && !place.end ? left + narrowWidth : fullRight;
    const y0 = place.top ?? panel.height - bottom - height;
    const box = { x0, y0, x1, y1: y0 + height };
    const inside = y0 >= NOTICE_TOP && box.y1 <= panel.height - bottom && !panel.buttons.some((b) => overlaps(b, box));
    const covered = (inside ? 0 : OUTSIDE) + panel.handleWeightIn(x0 - HANDLE_ROOM, x1 + HANDLE_ROOM, y0 - HANDLE_ROOM, y0 + height + HANDLE_ROOM);
    if (covered < fewest) {
      fewest = covered;
      best = place;
    }
    if (covered === 0) break;
  }
  // Nowhere clear of the handles: an information notice while nothing moves has p1 hold its lower edge free (the home
  // view fits above it, CanvasPanel.reserve), so the robot the student is to look at stays in view; placed again then.
  let madeRoom = false;
  if (fewest > 0 && fewest < OUTSIDE && mayMakeRoom) {
    best = { top: null, narrow: false, end: false };
    const y1 = panel.height - bottom;
    panel.reserve('notice', { x0: left, y0: y1 - heights.full - HANDLE_ROOM / 2, x1: fullRight, y1 });
    madeRoom = true;
  }
  const classes = notice.classList;
  const top = best.top === null ? '' : `${String(Math.round(best.top))}px`;
  if (notice.style.top !== top) notice.style.top = top;
  // toggle with a force that the class already agrees with changes nothing (DOM: no attribute write, no style work).
  classes.toggle('notice-top', best.top !== null);
  classes.toggle('notice-narrow', best.narrow);
  classes.toggle('notice-end', best.end);
  return madeRoom;
}
