// The page skeleton every lab shares: p1 with its notice, and a side column with p2, the mode selector and the readout (plus the branch line and units note), switched by a compact tab row on short screens.
import type { Catalogue } from '../i18n/en';
import type { KinematicsMode } from '../model/labTypes';
import type { CanvasPanel } from './CanvasPanel';
import { setHidden } from './domWrites';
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

/** Room a handle's target needs around its centre (CSS px), and the notice's margin from p1's edge. */
const HANDLE_ROOM = 24;
const NOTICE_MARGIN = 8;
const noticeHeights = new WeakMap<HTMLElement, { text: string; height: number }>();

/**
 * Shows `message` in the notice over p1, at p1's lower edge or, when that would cover more handles, at its upper edge
 * (issue 10 §10: the notice does not cover handles). Placed on the next frame, once the handles have moved there; the
 * notice's height is measured once per message, not per frame (reading layout in a drag frame would force it).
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
    // Pan, zoom and the first fit move the handles too.
    panel.onViewChanged(placer);
    place = placer;
  }
  requestFrame(place);
}

const placers = new WeakMap<HTMLElement, () => void>();

function placeNotice(notice: HTMLElement, panel: CanvasPanel): void {
  const message = notice.textContent;
  if (notice.hidden || message === '') return;
  let known = noticeHeights.get(notice);
  if (known?.text !== message) {
    known = { text: message, height: notice.offsetHeight };
    noticeHeights.set(notice, known);
  }
  const band = known.height + NOTICE_MARGIN + HANDLE_ROOM;
  const below = panel.handlesBetween(panel.height - band, Infinity);
  const above = panel.handlesBetween(-Infinity, band + 64);
  const top = below > 0 && above < below;
  if (notice.classList.contains('notice-top') !== top) notice.classList.toggle('notice-top', top);
}
