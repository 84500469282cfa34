// Drawing primitives shared by every panel (on a canvas or a retained SVG layer, through Sketch): arcs, polylines, bars, joints, and the two kinds of handle glyphs.
import type { Arc, Vec2 } from '../core';
import { formatFixed } from './formatNumber';
import { NO_DASH, palette } from './palette';
import type { Sketch } from './vectorSketch';
import type { ViewTransform } from './ViewTransform';

type Ctx = Sketch;

const TAU = 2 * Math.PI;
/** Model → view without allocating a point (these run for every vertex of every frame). */
const viewX = (t: ViewTransform, p: Vec2): number => t.originX + p.x * t.scale;
const viewY = (t: ViewTransform, p: Vec2): number => t.originY - p.y * t.scale;

export function strokeArcs(ctx: Ctx, t: ViewTransform, arcs: readonly Arc[]): void {
  ctx.beginPath();
  for (const arc of arcs) {
    const c = t.toView(arc.center);
    // Model angles are counter-clockwise with +y up; on screen y points down, so the arc runs the other way.
    ctx.moveTo(c.x + arc.radius * t.scale * Math.cos(-arc.start), c.y + arc.radius * t.scale * Math.sin(-arc.start));
    ctx.arc(c.x, c.y, arc.radius * t.scale, -arc.start, -arc.end, true);
  }
  ctx.stroke();
}

export function strokePolylines(ctx: Ctx, t: ViewTransform, lines: readonly (readonly Vec2[])[]): void {
  ctx.beginPath();
  for (const line of lines) {
    const first = line[0];
    if (!first) continue;
    ctx.moveTo(viewX(t, first), viewY(t, first));
    for (let i = 1; i < line.length; i++) {
      const p = line[i] as Vec2;
      ctx.lineTo(viewX(t, p), viewY(t, p));
    }
  }
  ctx.stroke();
}

/**
 * Straight segments of one style as one path: one stroke per style instead of one per bar. Style changes are the dear
 * part of a frame (a colour string is parsed each time it differs from the last one set), so callers group by style.
 */
export function strokeSegments(
  ctx: Ctx,
  t: ViewTransform,
  segments: readonly (readonly [Vec2, Vec2])[],
  colour: string,
  width: number,
  dash: readonly number[] = NO_DASH,
): void {
  if (segments.length === 0) return;
  ctx.strokeStyle = colour;
  ctx.lineWidth = width;
  ctx.setLineDash(dash);
  ctx.beginPath();
  for (const [a, b] of segments) {
    ctx.moveTo(viewX(t, a), viewY(t, a));
    ctx.lineTo(viewX(t, b), viewY(t, b));
  }
  ctx.stroke();
}

/**
 * A size in CSS px for every point, or one per point: glyphs of one style but several sizes are still one path (each
 * moving element costs the browser style, layout and paint work in every frame, issue 9).
 */
export type Sizes = number | readonly number[];
const sizeAt = (sizes: Sizes, i: number): number => (typeof sizes === 'number' ? sizes : (sizes[i] ?? sizes[sizes.length - 1] ?? 0));

/** Adds a circle of `radius` CSS px around each point to the current path. */
function circles(ctx: Ctx, t: ViewTransform, points: readonly Vec2[], radii: Sizes): void {
  for (let i = 0; i < points.length; i++) {
    const p = points[i] as Vec2;
    const radius = sizeAt(radii, i);
    const x = viewX(t, p);
    const y = viewY(t, p);
    ctx.moveTo(x + radius, y);
    ctx.arc(x, y, radius, 0, TAU);
  }
}

/** Moving joints: white discs with a dark rim, all in one path. */
export function joints(ctx: Ctx, t: ViewTransform, points: readonly Vec2[], radius: Sizes = 4.5): void {
  ctx.setLineDash(NO_DASH);
  ctx.beginPath();
  circles(ctx, t, points, radius);
  ctx.fillStyle = palette.joint;
  ctx.fill();
  ctx.lineWidth = 2;
  ctx.strokeStyle = palette.bar;
  ctx.stroke();
}

/** Fixed base joints: a small grounded triangle under each pivot, then the pivot. */
export function baseJoints(ctx: Ctx, t: ViewTransform, points: readonly Vec2[]): void {
  baseGrounds(ctx, t, points);
  joints(ctx, t, points, 4);
}

/** The grounded triangles of base joints without their pivots (drawn with the other joints, one path). */
export function baseGrounds(ctx: Ctx, t: ViewTransform, points: readonly Vec2[]): void {
  ctx.setLineDash(NO_DASH);
  ctx.beginPath();
  for (const p of points) {
    const x = viewX(t, p);
    const y = viewY(t, p);
    ctx.moveTo(x, y);
    ctx.lineTo(x - 9, y + 14);
    ctx.lineTo(x + 9, y + 14);
    ctx.closePath();
  }
  ctx.fillStyle = '#d5d9e2';
  ctx.fill();
  // The ground lines go into the same stroke as the triangles' outlines.
  for (const p of points) {
    const x = viewX(t, p);
    const y = viewY(t, p);
    ctx.moveTo(x - 13, y + 14);
    ctx.lineTo(x + 13, y + 14);
  }
  ctx.lineWidth = 1.5;
  ctx.strokeStyle = palette.bar;
  ctx.stroke();
}

/** Input handles: yellow discs with a dark rim (round = input). */
export function inputHandles(ctx: Ctx, t: ViewTransform, points: readonly Vec2[], radius: Sizes = 8): void {
  ctx.setLineDash(NO_DASH);
  ctx.beginPath();
  circles(ctx, t, points, radius);
  ctx.fillStyle = palette.input;
  ctx.fill();
  ctx.lineWidth = 2;
  ctx.strokeStyle = palette.inputEdge;
  ctx.stroke();
}

/** Geometry handles: magenta diamonds (square = geometry), so the two roles differ by shape too. */
export function geometryHandles(ctx: Ctx, t: ViewTransform, points: readonly Vec2[], halves: Sizes = 7): void {
  ctx.setLineDash(NO_DASH);
  ctx.beginPath();
  for (let i = 0; i < points.length; i++) {
    const p = points[i] as Vec2;
    const half = sizeAt(halves, i);
    const x = viewX(t, p);
    const y = viewY(t, p);
    ctx.moveTo(x, y - half);
    ctx.lineTo(x + half, y);
    ctx.lineTo(x, y + half);
    ctx.lineTo(x - half, y);
    ctx.closePath();
  }
  ctx.fillStyle = palette.geometry;
  ctx.fill();
  ctx.lineWidth = 1.5;
  ctx.strokeStyle = palette.geometryEdge;
  ctx.stroke();
}

/** Open ends where the bars of a broken loop stop. */
export function openEnds(ctx: Ctx, t: ViewTransform, points: readonly Vec2[]): void {
  if (points.length === 0) return;
  ctx.setLineDash(NO_DASH);
  ctx.beginPath();
  circles(ctx, t, points, 4);
  ctx.fillStyle = palette.background;
  ctx.fill();
  ctx.lineWidth = 2;
  ctx.strokeStyle = palette.broken;
  ctx.stroke();
}

/** Axis and tick labels' size: 14 px on a desktop (issue 10 §10), 12 px on a phone (issue 20 §2: readable). */
export const axisFontPx = (): number => (window.innerWidth >= 900 ? 14 : 12);

export function axisFont(): string {
  return `${String(axisFontPx())}px system-ui, sans-serif`;
}

/** A generous width of a label in the axis font (CSS px): digits, signs and degrees are about 0.6 em. */
export const labelWidth = (text: string, px: number): number => 0.62 * px * text.length;

/** Tick values of the grid, as short as their step allows (0.25 → "0.25", 2 → "2"). */
function tickText(v: number, step: number): string {
  return formatFixed(document.documentElement.lang || 'en', v, step >= 1 ? 0 : step >= 0.5 ? 1 : 2).replace('-', '−');
}

/** The grid's spacing (model units): the first round step at least 60 px on screen. */
const gridStep = (t: ViewTransform): number => [0.1, 0.2, 0.25, 0.5, 1, 2, 5, 10, 20, 50].find((s) => s * t.scale >= 60) ?? 100;

/** Light grid with unit spacing chosen from the zoom, the x and y axes, and coordinate labels along the bottom and left edges. */
export function grid(ctx: Ctx, t: ViewTransform, width: number, height: number): void {
  ctx.fillStyle = palette.background;
  ctx.fillRect(0, 0, width, height);
  const visible = t.visible(width, height);
  const step = gridStep(t);
  ctx.lineWidth = 1;
  ctx.strokeStyle = palette.grid;
  ctx.beginPath();
  for (let x = Math.ceil(visible.xMin / step) * step; x <= visible.xMax; x += step) {
    const vx = Math.round(t.toView({ x, y: 0 }).x) + 0.5;
    ctx.moveTo(vx, 0);
    ctx.lineTo(vx, height);
  }
  for (let y = Math.ceil(visible.yMin / step) * step; y <= visible.yMax; y += step) {
    const vy = Math.round(t.toView({ x: 0, y }).y) + 0.5;
    ctx.moveTo(0, vy);
    ctx.lineTo(width, vy);
  }
  ctx.stroke();
  const o = t.toView({ x: 0, y: 0 });
  ctx.strokeStyle = palette.axis;
  ctx.beginPath();
  ctx.moveTo(0, Math.round(o.y) + 0.5);
  ctx.lineTo(width, Math.round(o.y) + 0.5);
  ctx.moveTo(Math.round(o.x) + 0.5, 0);
  ctx.lineTo(Math.round(o.x) + 0.5, height);
  ctx.stroke();
  // Labels: x along the bottom edge, y along the left one, clear of the legend (top left) and reset button (top right),
  // which p1's buttons sit above (the right edge's dexterity scale is clear of both).
  ctx.font = axisFont();
  ctx.fillStyle = palette.muted;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'bottom';
  for (let x = Math.ceil(visible.xMin / step) * step; x <= visible.xMax; x += step) {
    const vx = t.toView({ x, y: 0 }).x;
    if (vx > 40 && vx < width - 20) ctx.fillText(tickText(x, step), vx, height - 3);
  }
  ctx.textAlign = 'left';
  ctx.textBaseline = 'middle';
  for (let y = Math.ceil(visible.yMin / step) * step; y <= visible.yMax; y += step) {
    const vy = t.toView({ x: 0, y }).y;
    if (vy > 64 && vy < height - 24) ctx.fillText(tickText(y, step), 4, vy);
  }
}

/** The room p1's grid labels take at its left and bottom edges (CSS px), which the notice keeps clear of (issue 20 §5). */
export function gridLabelRoom(t: ViewTransform, width: number, height: number): { left: number; bottom: number } {
  const visible = t.visible(width, height);
  const step = gridStep(t);
  const px = axisFontPx();
  // The widest of the y labels is one of the two at the ends (the longest number, or a minus sign).
  const widest = Math.max(...[Math.ceil(visible.yMin / step), Math.floor(visible.yMax / step)].map((k) => labelWidth(tickText(k * step, step), px)));
  return { left: 4 + widest, bottom: 3 + px };
}
