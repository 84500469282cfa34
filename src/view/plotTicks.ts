// p2's plots: the complex φ plane's box, grid and axes, and the tick labels of it and of the joint-space slice (degrees of two angles, or two lengths for the 3-RPR's leg lengths): lazy parts' (ticksPart.ts, slicePart.ts), kept out of the first load.
import { axisFont, axisFontPx, labelWidth } from './draw';
import { palette } from './palette';
import { overlaps, type Box } from './panelFit';
import type { Sketch } from './vectorSketch';
import type { Bounds, ViewTransform } from './ViewTransform';

const DEGREE = Math.PI / 180;

/** How an axis counts: model units per shown unit, round steps (shown units, finest first), a label, the widest label. */
export type TickScale = { unit: number; steps: readonly number[]; text: (v: number, step: number) => string; widest: string };

/** Degrees of an angle in radians: round steps of 0.1° to 180°. */
export const ANGLE_TICKS: TickScale = {
  unit: DEGREE,
  steps: [0.1, 0.2, 0.5, 1, 2, 5, 10, 15, 30, 45, 90, 180],
  text: (v, step) => `${(Math.abs(v) < 1e-9 ? 0 : v).toFixed(step < 1 ? 1 : 0).replace('-', '−')}°`,
  widest: '−180°',
};

/** Plain lengths (the 3-RPR's legs): steps of 1, 2, 5 times a power of ten, as many decimals as the step needs. */
export const LENGTH_TICKS: TickScale = {
  unit: 1,
  steps: [0.0001, 0.0002, 0.0005, 0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50],
  text: (v, step) => (Math.abs(v) < 1e-12 ? 0 : v).toFixed(Math.max(0, Math.ceil(-Math.log10(step) - 1e-9))).replace('-', '−'),
  widest: '10.00',
};

/** True when a label's box, with a 2 px gap, is clear of every button. */
function clearOf(buttons: readonly Box[] | undefined, x0: number, y0: number, x1: number, y1: number): boolean {
  const box = { x0: x0 - 2, y0: y0 - 2, x1: x1 + 2, y1: y1 + 2 };
  return !buttons?.some((b) => overlaps(box, b));
}

/**
 * Tick labels of a plot of two angles (radians, labelled in degrees) over `box`: see valueTicks.
 */
export function angleTicks(ctx: Sketch, t: ViewTransform, width: number, height: number, buttons: readonly Box[] | undefined, box: Bounds, names: { x: string; y: string }): void {
  valueTicks(ctx, t, width, height, buttons, box, names, ANGLE_TICKS);
}

/**
 * Tick labels of a plot over `box` counted by `scale`: below it and left of it, or along the panel's
 * bottom and left edges (on a patch of background) where that side of the box is out of view, zoomed in; at a round
 * step that keeps them apart, so more of them as the view zooms in; each clear of the buttons and of the labels before
 * it; the axis names between the two highest ticks (issue 20 §2).
 */
export function valueTicks(
  ctx: Sketch,
  t: ViewTransform,
  width: number,
  height: number,
  buttons: readonly Box[] | undefined,
  box: Bounds,
  names: { x: string; y: string },
  scale: TickScale,
): void {
  const px = axisFontPx();
  const unit = scale.unit;
  const drawn: Box[] = [];
  ctx.font = axisFont();
  const a = t.toView({ x: box.xMin, y: box.yMax });
  const b = t.toView({ x: box.xMax, y: box.yMin });
  const seen = t.visible(width, height);
  // The top of the x labels' row and the right edge of the y labels' column, held inside the panel.
  const row = Math.min(b.y + 3, height - 3 - px);
  const column = Math.max(a.x - 4, labelWidth(scale.widest, px) + 3);
  for (const x of [true, false]) {
    const pinned = x ? row < b.y + 3 : column > a.x - 4;
    const lo = x ? Math.max(box.xMin, seen.xMin) : Math.max(box.yMin, seen.yMin);
    const hi = x ? Math.min(box.xMax, seen.xMax) : Math.min(box.yMax, seen.yMax);
    const steps = scale.steps;
    const step = steps.find((s) => s * unit * t.scale >= (x ? 5 : 4) * px) ?? 2 * (steps[steps.length - 1] as number);
    const labels: [string, number][] = [];
    let v = Math.ceil(lo / unit / step - 1e-9) * step;
    for (; v <= hi / unit + 1e-9; v += step) labels.push([scale.text(v, step), v]);
    // The name between the two highest ticks (or past the only one).
    labels.push([x ? names.x : names.y, v - (labels.length > 1 ? 1.5 : 0.5) * step]);
    for (const [text, at] of labels) {
      const p = t.toView({ x: at * unit, y: at * unit });
      const w = labelWidth(text, px);
      // y labels at the box's ends sit inside it, clear of the x labels' row.
      const y0 = x ? row : Math.min(Math.max(p.y - px / 2, a.y), b.y - px);
      const l = { x0: x ? p.x - w / 2 : column - w, y0, x1: x ? p.x + w / 2 : column, y1: y0 + px };
      if (l.x0 < 0 || l.x1 > width || y0 < 0 || l.y1 > height || !clearOf(buttons, l.x0, y0, l.x1, l.y1) || drawn.some((d) => overlaps(d, l))) continue;
      drawn.push(l);
      if (pinned) {
        ctx.fillStyle = palette.background;
        ctx.fillRect(l.x0 - 2, y0 - 1, w + 4, px + 2);
      }
      ctx.fillStyle = palette.text;
      ctx.textAlign = 'center';
      ctx.textBaseline = 'top';
      ctx.fillText(text, (l.x0 + l.x1) / 2, y0);
    }
  }
}

/** The complex φ plane's plot over `box` (Re φ, Im φ): a white box with a light grid, the axes (the real one, which carries the real assemblies, darker), and its ticks. */
export function complexPlanePlot(ctx: Sketch, t: ViewTransform, w: number, h: number, buttons: readonly Box[] | undefined, box: Bounds, names: { x: string; y: string }): void {
  const a = t.toView({ x: box.xMin, y: box.yMax });
  const b = t.toView({ x: box.xMax, y: box.yMin });
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(a.x, a.y, b.x - a.x, b.y - a.y);
  ctx.lineWidth = 1;
  ctx.strokeStyle = palette.grid;
  ctx.beginPath();
  for (const v of [box.xMin / 2, box.xMax / 2]) {
    const x = t.toView({ x: v, y: 0 }).x;
    ctx.moveTo(x, a.y);
    ctx.lineTo(x, b.y);
  }
  for (const v of [box.yMin / 2, box.yMax / 2]) {
    const y = t.toView({ x: 0, y: v }).y;
    ctx.moveTo(a.x, y);
    ctx.lineTo(b.x, y);
  }
  ctx.stroke();
  // The real axis carries the real assemblies: drawn darker.
  ctx.strokeStyle = palette.axis;
  ctx.strokeRect(a.x, a.y, b.x - a.x, b.y - a.y);
  const o = t.toView({ x: 0, y: 0 });
  ctx.beginPath();
  ctx.moveTo(o.x, a.y);
  ctx.lineTo(o.x, b.y);
  ctx.stroke();
  ctx.strokeStyle = palette.text;
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  ctx.moveTo(a.x, o.y);
  ctx.lineTo(b.x, o.y);
  ctx.stroke();
  angleTicks(ctx, t, w, h, buttons, box, names);
}
