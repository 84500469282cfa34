// The plots view of issue 13 §3: one small canvas per series over s ∈ [0, 1] with the event markers as vertical lines, a cursor at the current s (a moved element, not a redrawn canvas), and a tap that moves the scrubber; one plot at a time on a phone (a selector), all on a desktop.
import type { PathEvent, TrackedPath } from '../../core';
import { plotAxis, plotSeries, sTicks, type PlotSeries } from '../../model/pathSession';
import type { PathRobotSpec } from '../../model/pathRobot';
import type { PathWords } from '../../i18n/pathWords';
import { eventGlyph, PATH_COLOUR } from './pathDraw';

/** Room around the plot area for the title (top), the value ticks (left) and the s ticks (bottom), in CSS px (pathStyles' cursor agrees). */
const PAD = { left: 44, right: 8, top: 18, bottom: 18 };
/** Every text of a plot, at least 12 CSS px (issue 20 §5). */
export const PLOT_FONT = '12px system-ui, sans-serif';
const KIND_DASH: Record<PathEvent['kind'], number[]> = { exit: [2, 3], entry: [2, 3], type1: [6, 3], type2: [] };

export type PathPlots = {
  element: HTMLElement;
  setPath: (path: TrackedPath | null, mode: 'ik' | 'fk') => void;
  setS: (s: number) => void;
  setOpen: (open: boolean) => void;
  readonly open: boolean;
};

/** `left`: where the plot area starts, PAD.left or more when a value label is wider (the cursor and a tap follow it). */
type Plot = { series: PlotSeries; wrap: HTMLElement; canvas: HTMLCanvasElement; cursor: HTMLElement; width: number; height: number; left: number };

export function pathPlots(text: PathWords, robot: PathRobotSpec, format: (v: number, d: number) => string, onScrub: (s: number) => void): PathPlots {
  const element = document.createElement('section');
  element.className = 'path-plots';
  element.setAttribute('aria-label', text.plotPanel);
  element.hidden = true;
  const choice = document.createElement('select');
  choice.className = 'path-plot-choice';
  choice.setAttribute('aria-label', text.plotChoice);
  const list = document.createElement('div');
  list.className = 'path-plot-list';
  element.append(choice, list);
  let plots: Plot[] = [];
  let path: TrackedPath | null = null;
  let s = 0;
  let open = false;

  const draw = (plot: Plot): void => {
    // The canvas fills the plot inside its border: its own box is the drawing's size.
    const r = plot.canvas.getBoundingClientRect();
    const w = Math.max(1, r.width), h = Math.max(1, r.height);
    const dpr = window.devicePixelRatio || 1;
    plot.width = w;
    plot.height = h;
    plot.canvas.width = Math.max(1, Math.round(w * dpr));
    plot.canvas.height = Math.max(1, Math.round(h * dpr));
    const ctx = plot.canvas.getContext('2d');
    if (!ctx || !path) return;
    // Drawing units are the plot's CSS px exactly (the canvas's whole pixels over its fractional CSS size), so 12 px text is 12 CSS px.
    ctx.setTransform(plot.canvas.width / w, 0, 0, plot.canvas.height / h, 0, 0);
    ctx.clearRect(0, 0, w, h);
    const axis = plotAxis(plot.series.values, plot.series.unit);
    ctx.font = PLOT_FONT;
    const tickLabels = axis ? axis.ticks.map((t) => format(t, axis.digits).replace('-', '−')) : [];
    plot.left = Math.max(PAD.left, ...tickLabels.map((l) => Math.ceil(ctx.measureText(l).width) + 8));
    const x0 = plot.left, x1 = w - PAD.right, y0 = PAD.top, y1 = h - PAD.bottom;
    ctx.fillStyle = '#ffffff';
    ctx.fillRect(x0, y0, x1 - x0, y1 - y0);
    ctx.lineWidth = 1;
    const xs = (v: number): number => x0 + v * (x1 - x0);
    // The value axis holds every value drawn (1/κ from 0), its ends and steps labelled; s has its ticks below.
    const ys = (v: number): number => (axis ? y1 - ((v - axis.min) / (axis.max - axis.min)) * (y1 - y0) : y1);
    ctx.strokeStyle = '#e3e5ea';
    ctx.beginPath();
    const sAt = sTicks(x1 - x0);
    for (const t of sAt.slice(1, -1)) {
      ctx.moveTo(Math.round(xs(t)) + 0.5, y0);
      ctx.lineTo(Math.round(xs(t)) + 0.5, y1);
    }
    for (const t of axis ? axis.ticks.slice(1, -1) : []) {
      ctx.moveTo(x0, Math.round(ys(t)) + 0.5);
      ctx.lineTo(x1, Math.round(ys(t)) + 0.5);
    }
    ctx.stroke();
    ctx.strokeStyle = '#b7bcc8';
    ctx.strokeRect(x0, y0, x1 - x0, y1 - y0);
    ctx.fillStyle = '#2a2f3a';
    ctx.textBaseline = 'top';
    ctx.textAlign = 'left';
    const unit = plot.series.unit === 'deg' ? ' (°)' : '';
    ctx.fillText(`${plot.series.label}${unit}`, x0 + 4, 2);
    ctx.textAlign = 'center';
    for (const t of sAt) ctx.fillText(format(t, t === 0 || t === 1 ? 0 : t === 0.5 ? 1 : 2), xs(t), y1 + 3);
    // The s axis is named at the left end of its tick row, clear of the 0 below the plot's corner.
    ctx.textAlign = 'left';
    ctx.fillText('s', 4, y1 + 3);
    ctx.textAlign = 'right';
    if (axis) {
      ctx.textBaseline = 'middle';
      axis.ticks.forEach((t, k) => {
        // The end labels sit inside the frame's height so they are never cut off.
        const y = k === 0 ? Math.min(ys(t), y1 - 6) : k === axis.ticks.length - 1 ? Math.max(ys(t), y0 + 6) : ys(t);
        ctx.fillText(tickLabels[k] ?? '', x0 - 4, y);
      });
    }
    for (const e of path.events) {
      const x = xs(e.s);
      ctx.beginPath();
      ctx.strokeStyle = '#1b1b1b';
      ctx.lineWidth = 1.2;
      ctx.setLineDash(KIND_DASH[e.kind]);
      ctx.moveTo(x, y0);
      ctx.lineTo(x, y1);
      ctx.stroke();
      ctx.setLineDash([]);
      eventGlyph(ctx, e.kind, x, y0 + 1, 4);
    }
    if (!axis) return;
    ctx.beginPath();
    ctx.strokeStyle = PATH_COLOUR;
    ctx.lineWidth = 1.8;
    let last: number | null = null;
    const wraps = plot.series.unit === 'deg';
    path.samples.forEach((p, k) => {
      const v = plot.series.values[k] ?? null;
      if (v === null) {
        last = null;
        return;
      }
      const x = xs(p.s), y = ys(v);
      // An angle that wraps at ±180° is a break in the line, not a stroke across the plot.
      if (last === null || (wraps && Math.abs(v - last) > 180)) ctx.moveTo(x, y);
      else ctx.lineTo(x, y);
      last = v;
    });
    ctx.stroke();
  };

  const placeCursor = (plot: Plot): void => {
    const x = plot.left + s * (plot.width - plot.left - PAD.right);
    plot.cursor.style.transform = `translateX(${x.toFixed(1)}px)`;
  };

  const redraw = (): void => {
    if (!open) return;
    for (const p of plots) {
      if (p.wrap.offsetParent === null) continue;
      draw(p);
      placeCursor(p);
    }
  };
  new ResizeObserver(redraw).observe(list);

  const build = (mode: 'ik' | 'fk'): void => {
    const series = path ? plotSeries(path.samples, mode, robot) : [];
    const shown = choice.value;
    choice.replaceChildren(...series.map((se) => {
      const o = document.createElement('option');
      o.value = se.key;
      o.textContent = se.label;
      return o;
    }));
    if (series.some((se) => se.key === shown)) choice.value = shown;
    plots = series.map((se) => {
      const wrap = document.createElement('div');
      wrap.className = 'path-plot';
      wrap.dataset.plot = se.key;
      const canvas = document.createElement('canvas');
      canvas.setAttribute('aria-hidden', 'true');
      const cursor = document.createElement('div');
      cursor.className = 'path-plot-cursor';
      wrap.append(canvas, cursor);
      const scrub = (e: PointerEvent): void => {
        const r = canvas.getBoundingClientRect();
        const v = (e.clientX - r.left - plot.left) / (r.width - plot.left - PAD.right);
        onScrub(Math.min(1, Math.max(0, v)));
      };
      wrap.addEventListener('pointerdown', (e) => {
        wrap.setPointerCapture(e.pointerId);
        scrub(e);
      });
      wrap.addEventListener('pointermove', (e) => {
        if (wrap.hasPointerCapture(e.pointerId)) scrub(e);
      });
      const plot: Plot = { series: se, wrap, canvas, cursor, width: 0, height: 0, left: PAD.left };
      return plot;
    });
    list.replaceChildren(...plots.map((p) => p.wrap));
    choose();
  };
  const choose = (): void => {
    for (const p of plots) p.wrap.classList.toggle('chosen', p.series.key === choice.value);
    redraw();
  };
  choice.addEventListener('change', choose);

  return {
    element,
    setPath: (next, mode) => {
      path = next;
      build(mode);
    },
    setS: (next) => {
      s = next;
      if (open) for (const p of plots) placeCursor(p);
      const at = next.toFixed(4);
      if (element.dataset.s !== at) element.dataset.s = at;
    },
    setOpen: (next) => {
      open = next;
      element.hidden = !next;
      redraw();
    },
    get open() {
      return open;
    },
  };
}
