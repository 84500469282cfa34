// The first-visit hint in p1 (issue 20 §4): one short note per robot and mode saying what to drag and what to tap, until the student dismisses it or drags something there.
//
// A lazy part (src/lazy/hintPart.ts), loaded in idle time after the first frame: the page only forwards its state
// changes. One hint is on screen at a time, in the panel of the lab shown. Its body lets every pointer through
// (pointer-events: none) and only its close button takes presses; it is placed where it covers no handle, button, legend
// or notice (src/view/hintPlace.ts), again after every view change, state change and notice change, and where there is
// no such place it is not shown. During a gesture that moves the robot it steps aside; a drag made with a pointer (any
// handle, in p1 or p2) finishes the hint of that robot and mode, as the close button does (src/model/hintStore.ts).
import { hintWords, type HintWords } from '../i18n/hintWords';
import { hintKey, hintStore } from '../model/hintStore';
import type { Language } from '../model/pageOptions';
import type { CanvasPanel } from './CanvasPanel';
import type { LabController } from './LabController';
import { HINT_HANDLE_ROOM, placeHint, type HintPlaceInput, type Point, type Rect } from './hintPlace';

export type FirstHintOptions = {
  language: Language;
  /** p2 is on the page (panels=): the 3RRR's forward hint names its φ plane only then. */
  planeShown: boolean;
  /** The student dragged something before this part loaded: the hint of the robot and mode shown then is done. */
  draggedEarly: boolean;
};

export type FirstHint = {
  /** After every state change of the lab shown (the page's stateChanged), and once when the part has loaded. */
  changed: (lab: LabController) => void;
};

const STYLES = `
.first-hint { position: absolute; left: 0; top: 0; z-index: 1; display: flex; align-items: flex-start; gap: 6px; width: max-content;
  max-width: min(21rem, calc(100% - 16px)); margin: 0; padding: 6px 6px 6px 10px; border-radius: 8px; background: #14213d; color: #fff;
  font-size: 0.85rem; line-height: 1.35; box-shadow: 0 2px 8px rgb(20 33 61 / 0.3); pointer-events: none; }
.first-hint p { margin: 0; flex: 1; padding: 2px 0; }
.first-hint-legend { display: block; opacity: 0.85; font-size: 0.8rem; }
.first-hint-short .first-hint-legend { display: none; }
.first-hint-narrow { max-width: min(14rem, calc(100% - 16px)); }
.first-hint-close { pointer-events: auto; flex: none; width: 32px; height: 32px; padding: 0; display: inline-flex; align-items: center;
  justify-content: center; border: 1px solid #a9b4cc; border-radius: 6px; background: transparent; color: #fff; cursor: pointer; }
@media (pointer: coarse) { .first-hint-close { width: 36px; height: 36px; } }
.first-hint-close:focus-visible { outline: 3px solid #8fb3ff; outline-offset: 1px; }
`;

const CLOSE_ICON =
  '<svg width="14" height="14" viewBox="0 0 14 14" aria-hidden="true" focusable="false" fill="none" stroke="currentColor" stroke-width="2" stroke-linecap="round"><path d="M3 3l8 8M11 3l-8 8"/></svg>';

/** The hint's forms, tried in this order where there is no room for the first: whole, without the legend line, narrow. */
const VARIANTS = ['', 'first-hint-short', 'first-hint-short first-hint-narrow'];

/** The panel's children that draw or take presses over the whole of it: not obstacles for the hint (nor are rasters under the drawing, e.g. a dexterity map). */
const LAYERS = ['panel-back', 'panel-vector', 'label-layer', 'handle-layer', 'first-hint'];
const isObstacle = (child: Element): boolean => !(child instanceof HTMLCanvasElement || child instanceof SVGElement || child instanceof HTMLImageElement) && !LAYERS.some((c) => child.classList.contains(c));

function hintText(words: HintWords, robot: string, mode: string, planeShown: boolean): string {
  if (robot === 'five-bar') return mode === 'fk' ? words.fiveBarFk : words.fiveBarIk;
  if (robot === '3rpr') return mode === 'fk' ? words.threeRPRFk : words.threeRPRIk;
  if (mode === 'ik') return words.threeRRRIk;
  return planeShown ? words.threeRRRFk : words.threeRRRFkNoPlane;
}

/** localStorage, or null; reading the property itself throws in a frame sandboxed without allow-same-origin. */
function localStore(): Storage | null {
  try {
    return window.localStorage;
  } catch {
    return null;
  }
}

export function createFirstHint(options: FirstHintOptions): FirstHint {
  const words = hintWords[options.language];
  const store = hintStore(localStore);
  if (!document.getElementById('first-hint-styles')) {
    const style = document.createElement('style');
    style.id = 'first-hint-styles';
    style.textContent = STYLES;
    document.head.append(style);
  }
  const element = document.createElement('div');
  element.className = 'first-hint';
  element.setAttribute('role', 'note');
  element.hidden = true;
  const sentence = document.createElement('span');
  const legend = document.createElement('span');
  legend.className = 'first-hint-legend';
  legend.textContent = words.legend;
  const body = document.createElement('p');
  body.append(sentence, legend);
  const close = document.createElement('button');
  close.type = 'button';
  close.className = 'first-hint-close';
  close.setAttribute('aria-label', words.dismiss);
  close.title = words.dismiss;
  close.innerHTML = CLOSE_ICON;
  element.append(body, close);

  /** The lab whose hint is in place (or waits for room), and its key; null when no hint is due. */
  let lab: LabController | null = null;
  let key = '';
  let at: Point | null = null;
  /** Which of VARIANTS is on screen (-1: none). */
  let variant = -1;
  let sizes: { for: string; list: { width: number; height: number }[] } | null = null;
  let obstacles: Rect[] | null = null;
  /** The panel that holds room free for the hint (CanvasPanel.reserve), where no place was clear of its handles. */
  let roomIn: CanvasPanel | null = null;
  /** A gesture that moves the robot is in progress (its first frame decided whether it finishes the hint). */
  let gesture = false;
  /** Pointers down on the page: a gesture made with one is the student's drag, not a path playing back. */
  let pressed = 0;
  const watched = new WeakSet<CanvasPanel>();

  window.addEventListener('pointerdown', () => { pressed++; }, true);
  const lifted = (): void => {
    pressed = Math.max(0, pressed - 1);
  };
  window.addEventListener('pointerup', lifted, true);
  window.addEventListener('pointercancel', lifted, true);

  const hide = (): void => {
    if (element.hidden) return;
    // Focus on the close button would be lost with it: it goes to p1, where the hint was.
    const hadFocus = document.activeElement === close;
    element.hidden = true;
    if (hadFocus) lab?.robotPanel.element.focus();
  };

  /** No hint is due where the student is (done there, or not yet known): none on screen. */
  const clear = (refit = true): void => {
    hide();
    lab = null;
    key = '';
    letRoomGo(refit);
  };
  const letRoomGo = (refit = true): void => {
    roomIn?.reserve('hint', null, refit);
    roomIn = null;
  };
  /** The last gesture finished the hint: its room goes without a refit (the robot stays where the student dragged it). */
  let finishedByDrag = false;
  close.addEventListener('click', () => {
    store.finish(key);
    clear();
  });

  /** The panel's buttons, legend and overlays, and the lab's notice, in panel px (read only after they changed). */
  const measureObstacles = (panel: CanvasPanel, labElement: HTMLElement): Rect[] => {
    const origin = panel.element.getBoundingClientRect();
    const rects: Rect[] = [];
    const add = (el: Element): void => {
      const r = el.getBoundingClientRect();
      if (r.width > 0 && r.height > 0) rects.push({ x0: r.left - origin.left, y0: r.top - origin.top, x1: r.right - origin.left, y1: r.bottom - origin.top });
    };
    for (const child of panel.element.children) if (isObstacle(child)) add(child);
    const notice = labElement.querySelector<HTMLElement>('.notice');
    if (notice && !notice.hidden) add(notice);
    return rects;
  };

  /** The hint's sizes in each variant for its text and the panel's size: measured once per change, not per pan frame. */
  const measure = (panel: CanvasPanel): { width: number; height: number }[] => {
    const text = `${sentence.textContent}|${String(panel.width)}|${String(panel.height)}`;
    if (sizes?.for !== text) {
      element.style.visibility = 'hidden';
      element.hidden = false;
      const list = VARIANTS.map((v) => {
        element.className = `first-hint ${v}`;
        return { width: element.offsetWidth, height: element.offsetHeight };
      });
      sizes = { for: text, list };
      obstacles = null;
    }
    return sizes.list;
  };

  function place(): void {
    // Out of the way during a gesture (a notice that changes mid-drag must not bring it back).
    if (!lab || gesture) return;
    const panel = lab.robotPanel;
    if (panel.width === 0 || panel.height === 0) return;
    const list = measure(panel);
    obstacles ??= measureObstacles(panel, lab.element);
    const handleWeight = (x0: number, x1: number, y0: number, y1: number): number => panel.handleWeightIn(x0, x1, y0, y1);
    const input = (which: number, current: Point | null): HintPlaceInput => ({ panel, hint: list[which] ?? { width: 0, height: 0 }, current, handleWeight, obstacles: obstacles ?? [] });
    // The place it has, while still free (it does not jump about during a pan); else the first variant that fits.
    let found: { at: Point; variant: number } | null = null;
    if (at && variant >= 0) {
      const kept = placeHint(input(variant, at));
      if (kept?.x === at.x && kept.y === at.y) found = { at, variant };
    }
    for (let v = 0; v < VARIANTS.length && !found; v++) {
      const spot = placeHint(input(v, null));
      if (spot) found = { at: spot, variant: v };
    }
    // Written only when they change: this runs after every tap (a root tap's frame is benchmarked).
    const className = `first-hint ${found ? (VARIANTS[found.variant] ?? '') : ''}`;
    if (element.className !== className) element.className = className;
    if (element.style.visibility !== '') element.style.visibility = '';
    if (!found) {
      at = null;
      variant = -1;
      hide();
      // Nowhere clear of the handles (the 3RRR's forward p1 on a phone): p1 makes room for the short hint below its
      // top buttons, its home view fitted under it; this runs again once the view has changed.
      // Not while the lab's notice shows: it may hold room of its own, and p1 would have none left for the robot.
      const noticeShown = lab.element.querySelector('.notice:not([hidden])') !== null;
      if (noticeShown) letRoomGo();
      else if (roomIn !== panel) makeRoom(panel, list[1] ?? { width: 0, height: 0 });
      return;
    }
    if (at?.x !== found.at.x || at.y !== found.at.y) element.style.transform = `translate(${String(found.at.x)}px, ${String(found.at.y)}px)`;
    at = found.at;
    variant = found.variant;
    // Said for tests and tools: p1 made room for the hint (its home view fits below it).
    const room = roomIn === panel ? 'made' : '';
    if (element.dataset.room !== room) element.dataset.room = room;
    if (element.hidden) element.hidden = false;
  }

  function makeRoom(panel: CanvasPanel, size: { width: number; height: number }): void {
    letRoomGo();
    const top = Math.max(8, ...(obstacles ?? []).filter((o) => o.y0 < panel.height / 3).map((o) => o.y1 + 4));
    const width = Math.min(size.width, panel.width - 16);
    roomIn = panel;
    panel.reserve('hint', { x0: 8, y0: top, x1: 8 + width, y1: top + size.height + HINT_HANDLE_ROOM / 2 });
  }

  /** Re-placed after every view change of the panel, and when something over it (legend, notice, an overlay) changed. */
  function watch(target: LabController): void {
    const panel = target.robotPanel;
    if (watched.has(panel)) return;
    watched.add(panel);
    // A pan or zoom moves the handles, not the buttons (a resize is measured again, see measure).
    panel.onViewChanged(() => {
      if (lab === target) place();
    });
    const moved = new MutationObserver(() => {
      if (lab !== target) return;
      obstacles = null;
      place();
    });
    moved.observe(panel.element, { childList: true });
    const legendEl = panel.element.querySelector('.legend');
    if (legendEl) moved.observe(legendEl, { attributes: true, subtree: true, attributeFilter: ['aria-expanded', 'hidden'] });
    const notice = target.element.querySelector('.notice');
    if (notice) moved.observe(notice, { attributes: true, attributeFilter: ['hidden', 'class', 'style'], childList: true, characterData: true, subtree: true });
  }

  function show(target: LabController, next: string): void {
    const byDrag = finishedByDrag;
    finishedByDrag = false;
    if (store.done(next)) {
      clear(!byDrag);
      return;
    }
    if (lab !== target || key !== next) {
      // The room held in another panel, or for another hint, goes with it.
      letRoomGo();
      lab = target;
      key = next;
      at = null;
      variant = -1;
      sentence.textContent = `${hintText(words, target.robot, target.element.dataset.mode ?? '', options.planeShown)} `;
      element.dataset.hint = next;
      const panel = target.robotPanel.element;
      if (element.parentElement !== panel) panel.prepend(element);
      watch(target);
    }
    place();
  }

  const keyOf = (target: LabController): string => hintKey(target.robot, target.element.dataset.mode ?? '');
  let early = options.draggedEarly;
  return {
    changed: (target) => {
      if (target.dragging) {
        // Once per gesture: the rest of its frames cost nothing here.
        if (gesture) return;
        gesture = true;
        if (pressed > 0 || early) {
          store.finish(keyOf(target));
          finishedByDrag = true;
        }
        early = false;
        hide();
        return;
      }
      gesture = false;
      const next = keyOf(target);
      if (early) store.finish(next);
      early = false;
      show(target, next);
    },
  };
}
