// The page skeleton every lab shares: p1 with its notice, and a side column with p2, the mode selector and the readout (plus the branch line and units note), switched by a compact tab row on short screens.
import type { Catalogue } from '../i18n/en';
import type { KinematicsMode } from '../model/labTypes';
import type { CanvasPanel } from './CanvasPanel';
import { setHidden } from './domWrites';
import { gridLabelRoom } from './draw';
import { overlaps } from './panelFit';
import { requestFrame } from './frameScheduler';
import type { LabViewOptions } from './LabController';

export type LabLayoutParts = {
  /** CSS class of the lab, e.g. "lab-five-bar". */
  className: string;
  robotPanel: HTMLElement;
  /** p2: the (θ1, θ2) plane or the complex φ plane. */
  sidePanel: HTMLElement;
  /** What the compact tab row calls p2. */
  sidePanelTab: string;
  selector: HTMLElement;
  readout: HTMLElement;
  mode: KinematicsMode;
};

export type LabLayout = { element: HTMLElement; branchLine: HTMLElement; notice: HTMLElement };

/**
 * Builds the lab's elements and applies the page options that hide parts (panels=, modes=). On a short screen (an
 * embedded 320×480 frame) the side shows p2 or the controls, one tap apart, so p1 keeps the free space and nothing
 * sits below the fold (issue 10 §5); elsewhere the tab row is hidden and both show.
 */
export function labLayout(parts: LabLayoutParts, text: Catalogue, options: LabViewOptions): LabLayout {
  const branchLine = document.createElement('p');
  branchLine.className = 'branch-line';
  const note = document.createElement('p');
  note.className = 'units-note';
  note.textContent = text.lengthsNote;
  parts.readout.append(branchLine, note);
  const notice = document.createElement('p');
  notice.className = 'notice';
  // Not a live region of its own: the page's announcer already says it (describe()), and two live regions would
  // make a screen reader say it twice.

  const controls = document.createElement('div');
  controls.className = 'lab-controls';
  controls.append(parts.selector, parts.readout);
  const side = document.createElement('div');
  side.className = 'lab-side';
  const main = document.createElement('div');
  main.className = 'lab-main';
  // The notice overlays p1's lower edge. In the flow above p1 it kept handles clear, but then every notice shown or
  // hidden mid-drag (crossing the workspace boundary) resized p1: its canvas was reallocated and the view refitted
  // under the finger, and the five-bar P drag cost 2.2× the control page instead of 1.2× (npm run bench:browser).
  main.append(parts.robotPanel, notice);
  const element = document.createElement('section');
  element.className = `lab ${parts.className}`;
  element.dataset.mode = parts.mode;

  const panels = options.panels;
  if (options.fixedMode || !panels.has('p3')) parts.selector.hidden = true;
  parts.sidePanel.hidden = !panels.has('p2');
  parts.readout.hidden = !panels.has('p4');
  const controlsShown = !parts.selector.hidden || !parts.readout.hidden;
  side.hidden = parts.sidePanel.hidden && !controlsShown;
  const tabs = compactTabs(side, [
    { id: 'p2', label: parts.sidePanelTab, shown: !parts.sidePanel.hidden },
    { id: 'controls', label: text.tabControls, shown: controlsShown },
  ]);
  side.append(tabs, parts.sidePanel, controls);
  element.append(main, side);
  return { element, branchLine, notice };
}

type Tab = { id: 'p2' | 'controls'; label: string; shown: boolean };

/** The tab row of a short screen; with one section or none it stays empty (and hidden). */
function compactTabs(side: HTMLElement, tabs: readonly Tab[]): HTMLElement {
  const row = document.createElement('div');
  row.className = 'side-tabs';
  row.setAttribute('role', 'group');
  const shown = tabs.filter((t) => t.shown);
  side.dataset.show = shown[0]?.id ?? 'controls';
  if (shown.length < 2) {
    row.hidden = true;
    return row;
  }
  const buttons = shown.map((tab) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'side-tab';
    b.textContent = tab.label;
    b.dataset.tab = tab.id;
    b.addEventListener('click', () => {
      side.dataset.show = tab.id;
      for (const other of buttons) other.setAttribute('aria-pressed', String(other === b));
    });
    return b;
  });
  buttons.forEach((b, i) => {
    b.setAttribute('aria-pressed', String(i === 0));
  });
  row.append(...buttons);
  return row;
}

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

/**
 * Shows `message` in the notice over p1 where it covers no handle (issue 10 §10) nor the gripper when it takes no input
 * (forward mode: the student watches it, e.g. after the loop around a cusp): at p1's lower edge, else its upper edge,
 * else half as wide in one of the four corners, else at the first free height, else where it covers fewest handles
 * that take input (and then fewest others); always inside p1, below its buttons, right of its y labels and above its x
 * labels (issue 20 §5). Placed on the next frame, once the handles have moved there, and again after every view change
 * (pan, zoom and the first fit move the handles and the labels).
 */
export function showNotice(notice: HTMLElement, panel: CanvasPanel, message: string): void {
  if (notice.textContent !== message) notice.textContent = message;
  setHidden(notice, message === '');
  if (message === '') return;
  let place = placers.get(notice);
  if (!place) {
    const placer = (): void => {
      placeNotice(notice, panel);
    };
    placers.set(notice, placer);
    panel.onViewChanged(placer);
    place = placer;
  }
  requestFrame(place);
}

const placers = new WeakMap<HTMLElement, () => void>();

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

function placeNotice(notice: HTMLElement, panel: CanvasPanel): void {
  const message = notice.textContent;
  if (notice.hidden || message === '') return;
  // Clear of p1's tick labels: right of the y labels' column, above the x labels' row (styles.css reads the two).
  const labels = gridLabelRoom(panel.transform, panel.width, panel.height);
  const left = Math.max(NOTICE_MARGIN, Math.ceil(labels.left) + 4);
  const bottom = Math.max(NOTICE_MARGIN, Math.ceil(labels.bottom) + 4);
  const leftPx = `${String(left)}px`;
  if (notice.style.getPropertyValue('--notice-left') !== leftPx) notice.style.setProperty('--notice-left', leftPx);
  const bottomPx = `${String(bottom)}px`;
  if (notice.style.getPropertyValue('--notice-bottom') !== bottomPx) notice.style.setProperty('--notice-bottom', bottomPx);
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
  const classes = notice.classList;
  const top = best.top === null ? '' : `${String(Math.round(best.top))}px`;
  if (notice.style.top !== top) notice.style.top = top;
  // toggle with a force that the class already agrees with changes nothing (DOM: no attribute write, no style work).
  classes.toggle('notice-top', best.top !== null);
  classes.toggle('notice-narrow', best.narrow);
  classes.toggle('notice-end', best.end);
}
