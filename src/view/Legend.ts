// A collapsible legend in a panel corner: what each line style and handle shape means, so nothing is told by colour alone.
import type { Catalogue } from '../i18n/en';
import type { KinematicsMode } from '../model/labTypes';
import type { CanvasPanel } from './CanvasPanel';
import { AID_DASH, BROKEN_DASH, palette, SINGULAR_DASH } from './palette';

export type LegendKind = 'workspace' | 'singular' | 'input' | 'geometry' | 'broken' | 'aid';

/** One row; `only` hides it in the other mode (CSS reads the lab's data-mode), e.g. p1's singular curves are drawn in inverse mode only. */
export type LegendItem = {
  kind: LegendKind;
  only?: KinematicsMode;
  /** Words and sample of the row when they are not the catalogue's (a lazy part brings its own). */
  label?: string;
  sample?: () => SVGElement;
  /** The row is a switch (aria-pressed) that shows or hides what it names (its words are `label`), e.g. the 3RRR's type-2 curves in forward mode. */
  toggle?: { pressed: () => boolean; set: (on: boolean) => void };
};

const SVG = 'http://www.w3.org/2000/svg';
let count = 0;

function svg(name: string, attrs: Record<string, string>): SVGElement {
  const el = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
  return el;
}

/** A 28×14 sample drawn like the canvas draws it (same colours, widths and dashes). */
function sample(kind: LegendKind): SVGElement {
  const box = svg('svg', { width: '28', height: '14', viewBox: '0 0 28 14', 'aria-hidden': 'true', focusable: 'false' });
  const line = (colour: string, width: number, dash: readonly number[]): SVGElement =>
    svg('line', { x1: '2', y1: '7', x2: '26', y2: '7', stroke: colour, 'stroke-width': String(width), 'stroke-dasharray': dash.join(' ') || 'none' });
  if (kind === 'workspace') box.append(line(palette.workspace, 2.5, []));
  else if (kind === 'singular') box.append(line(palette.singular, 2, SINGULAR_DASH));
  else if (kind === 'broken') box.append(line(palette.broken, 3, BROKEN_DASH));
  else if (kind === 'aid') box.append(line(palette.singularAid, 1.5, AID_DASH));
  else if (kind === 'input') box.append(svg('circle', { cx: '14', cy: '7', r: '5.5', fill: palette.input, stroke: palette.inputEdge, 'stroke-width': '1.5' }));
  else box.append(svg('path', { d: 'M14 1 L20 7 L14 13 L8 7 Z', fill: palette.geometry, stroke: palette.geometryEdge, 'stroke-width': '1.2' }));
  return box;
}

const LABELS: Partial<Record<LegendKind, keyof Catalogue>> = {
  workspace: 'legendWorkspace',
  singular: 'legendSingular',
  input: 'legendInput',
  geometry: 'legendGeometry',
  broken: 'legendBroken',
  aid: 'legendAid',
};

/** Adds a "Legend" toggle to the top-left corner of `panel`; closed by default so it never hides a handle on a phone. */
export function addLegend(panel: CanvasPanel, text: Catalogue, items: readonly LegendItem[]): HTMLElement {
  const id = `legend-${String(++count)}`;
  const wrap = document.createElement('div');
  wrap.className = 'legend';
  const toggle = document.createElement('button');
  toggle.type = 'button';
  toggle.className = 'legend-toggle';
  toggle.textContent = text.legendTitle;
  toggle.setAttribute('aria-expanded', 'false');
  toggle.setAttribute('aria-controls', id);
  const list = document.createElement('ul');
  list.className = 'legend-list';
  list.id = id;
  list.hidden = true;
  for (const item of items) {
    const row = document.createElement('li');
    row.dataset.legend = item.kind;
    if (item.only) row.dataset.only = item.only;
    const label = document.createElement('span');
    const toggle = item.toggle;
    const key = LABELS[item.kind];
    label.textContent = item.label ?? (key ? text[key] : '');
    if (toggle) {
      const button = document.createElement('button');
      button.type = 'button';
      button.className = 'legend-row-switch';
      button.setAttribute('aria-pressed', String(toggle.pressed()));
      button.append(sample(item.kind), label);
      button.addEventListener('click', () => {
        const on = !toggle.pressed();
        toggle.set(on);
        button.setAttribute('aria-pressed', String(on));
      });
      row.append(button);
    } else row.append(item.sample?.() ?? sample(item.kind), label);
    list.append(row);
  }
  const show = (open: boolean): void => {
    list.hidden = !open;
    toggle.setAttribute('aria-expanded', String(open));
  };
  toggle.addEventListener('click', () => {
    show(toggle.getAttribute('aria-expanded') !== 'true');
  });
  toggle.addEventListener('keydown', (e) => {
    if (e.key === 'Escape' && toggle.getAttribute('aria-expanded') === 'true') {
      e.preventDefault();
      show(false);
    }
  });
  wrap.append(toggle, list);
  panel.element.append(wrap);
  return wrap;
}
