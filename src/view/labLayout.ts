// The page skeleton every lab shares: p1 with its notice, and a side column with p2, the mode selector and the readout (plus the branch line and units note), switched by a compact tab row on short screens.
import type { Catalogue } from '../i18n/en';
import type { KinematicsMode } from '../model/labTypes';
import type { CanvasPanel } from './CanvasPanel';
import { setHidden } from './domWrites';
import { requestFrame } from './frameScheduler';
import type { LabViewOptions } from './LabController';
import { loadPart, type LazyParts } from './lazyParts';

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
  // The notice's placing, loaded now (before the page's load event) so a link's first notice is placed in its first frame.
  void loadPart('notice').then(
    (part) => {
      placing = part.placeNotice;
      // Notices shown meanwhile are placed now.
      for (const placer of placers.values()) requestFrame(placer);
    },
    () => {
      // Offline before a first visit cached it: the notice stays at p1's lower edge.
    },
  );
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

/** The notice's placing (a lazy part, loaded with the first lab: the first notice may wait a frame for it). */
let placing: LazyParts['notice']['placeNotice'] | null = null;
/** The message each notice had p1 make room for (CanvasPanel.reserve), if any. */
const roomMadeFor = new WeakMap<HTMLElement, string>();
/** Whether each notice may have p1 make room for it now (the placer runs later too, after every view change). */
const roomAllowed = new WeakMap<HTMLElement, boolean>();
/** Each lab's notice's placing task (a lab or two per page). */
const placers = new Map<HTMLElement, () => void>();

/**
 * Shows `message` in the notice over p1, placed where it covers no handle and no tick label (noticePlace.ts) on the
 * next frame, once the handles have moved there, and again after every view change (pan, zoom and the first fit move
 * the handles and the labels). An information notice (`info`) shown while nothing moves the robot (`still`: the cusp
 * loop's outcome) that finds no place clear of the handles has p1 make room for it at its lower edge; that room is let
 * go once the message changes, but not during a gesture (the view would refit under the finger).
 */
export function showNotice(notice: HTMLElement, panel: CanvasPanel, message: string, still = true, info = false): void {
  if (notice.textContent !== message) notice.textContent = message;
  const madeFor = roomMadeFor.get(notice);
  if (still && madeFor !== undefined && madeFor !== message) {
    roomMadeFor.delete(notice);
    panel.reserve('notice', null);
  }
  roomAllowed.set(notice, still && info);
  setHidden(notice, message === '');
  if (message === '') return;
  let place = placers.get(notice);
  if (!place) {
    const placer = (): void => {
      if (placing?.(notice, panel, roomAllowed.get(notice) === true)) roomMadeFor.set(notice, notice.textContent);
    };
    placers.set(notice, placer);
    panel.onViewChanged(placer);
    place = placer;
  }
  requestFrame(place);
}
