// Canvas drawing primitives shared by every panel: arcs, polylines, bars, joints, and the two kinds of handle glyphs.
import type { Arc, Vec2 } from '../core';
import { palette } from './palette';
import type { ViewTransform } from './ViewTransform';

type Ctx = CanvasRenderingContext2D;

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
    line.forEach((p, i) => {
      const v = t.toView(p);
      if (i === 0) ctx.moveTo(v.x, v.y);
      else ctx.lineTo(v.x, v.y);
    });
  }
  ctx.stroke();
}

export function bar(ctx: Ctx, t: ViewTransform, a: Vec2, b: Vec2, colour: string, width: number, dash: readonly number[] = []): void {
  const va = t.toView(a);
  const vb = t.toView(b);
  ctx.save();
  ctx.strokeStyle = colour;
  ctx.lineWidth = width;
  ctx.lineCap = 'round';
  ctx.setLineDash(dash);
  ctx.beginPath();
  ctx.moveTo(va.x, va.y);
  ctx.lineTo(vb.x, vb.y);
  ctx.stroke();
  ctx.restore();
}

export function joint(ctx: Ctx, t: ViewTransform, p: Vec2, radius = 4.5): void {
  const v = t.toView(p);
  ctx.beginPath();
  ctx.arc(v.x, v.y, radius, 0, 2 * Math.PI);
  ctx.fillStyle = palette.joint;
  ctx.fill();
  ctx.lineWidth = 2;
  ctx.strokeStyle = palette.bar;
  ctx.stroke();
}

/** A fixed base joint: a small grounded triangle under the pivot. */
export function baseJoint(ctx: Ctx, t: ViewTransform, p: Vec2): void {
  const v = t.toView(p);
  ctx.beginPath();
  ctx.moveTo(v.x, v.y);
  ctx.lineTo(v.x - 9, v.y + 14);
  ctx.lineTo(v.x + 9, v.y + 14);
  ctx.closePath();
  ctx.fillStyle = '#d5d9e2';
  ctx.fill();
  ctx.lineWidth = 1.5;
  ctx.strokeStyle = palette.bar;
  ctx.stroke();
  ctx.beginPath();
  ctx.moveTo(v.x - 13, v.y + 14);
  ctx.lineTo(v.x + 13, v.y + 14);
  ctx.stroke();
  joint(ctx, t, p, 4);
}

/** Input handle: a yellow disc with a dark rim (round = input). */
export function inputHandle(ctx: Ctx, t: ViewTransform, p: Vec2, radius = 8): void {
  const v = t.toView(p);
  ctx.beginPath();
  ctx.arc(v.x, v.y, radius, 0, 2 * Math.PI);
  ctx.fillStyle = palette.input;
  ctx.fill();
  ctx.lineWidth = 2;
  ctx.strokeStyle = palette.inputEdge;
  ctx.stroke();
}

/** Geometry handle: a magenta diamond (square = geometry), so the two roles differ by shape too. */
export function geometryHandle(ctx: Ctx, t: ViewTransform, p: Vec2, half = 7): void {
  const v = t.toView(p);
  ctx.beginPath();
  ctx.moveTo(v.x, v.y - half);
  ctx.lineTo(v.x + half, v.y);
  ctx.lineTo(v.x, v.y + half);
  ctx.lineTo(v.x - half, v.y);
  ctx.closePath();
  ctx.fillStyle = palette.geometry;
  ctx.fill();
  ctx.lineWidth = 1.5;
  ctx.strokeStyle = palette.geometryEdge;
  ctx.stroke();
}

/** An open end where a bar of a broken loop stops. */
export function openEnd(ctx: Ctx, t: ViewTransform, p: Vec2): void {
  const v = t.toView(p);
  ctx.beginPath();
  ctx.arc(v.x, v.y, 4, 0, 2 * Math.PI);
  ctx.lineWidth = 2;
  ctx.strokeStyle = palette.broken;
  ctx.fillStyle = palette.background;
  ctx.fill();
  ctx.stroke();
}

/** Light grid with unit spacing chosen from the zoom, plus the x and y axes. */
export function grid(ctx: Ctx, t: ViewTransform, width: number, height: number): void {
  ctx.fillStyle = palette.background;
  ctx.fillRect(0, 0, width, height);
  const visible = t.visible(width, height);
  const raw = 60 / t.scale;
  const step = [0.1, 0.2, 0.25, 0.5, 1, 2, 5, 10, 20, 50].find((s) => s >= raw) ?? 100;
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
}
