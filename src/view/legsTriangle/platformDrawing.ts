// p1's drawing shared by the legs-triangle robots (3RRR, 3-RPR): the platform triangle and the joint labels set a little outside the robot.
import type { Vec2 } from '../../core';
import { BROKEN_DASH, NO_DASH, palette } from '../robotKit';
import type { ViewTransform } from '../ViewTransform';
import type { Sketch } from '../vectorSketch';

const LABEL_FONT = '600 12px system-ui, sans-serif';

/** Text style of the joint labels, set once before a run of `labelAway` calls. */
export function jointLabelStyle(ctx: Sketch): void {
  ctx.font = LABEL_FONT;
  ctx.fillStyle = palette.text;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
}

/** A label `offset` CSS px from its joint `p`, away from `centre` (so it sits outside the triangle it names). */
export function labelAway(ctx: Sketch, t: ViewTransform, p: Vec2, centre: Vec2, text: string, offset: number): void {
  const v = t.toView(p);
  const c = t.toView(centre);
  const dx = v.x - c.x;
  const dy = v.y - c.y;
  const n = Math.hypot(dx, dy) || 1;
  ctx.fillText(text, v.x + (offset * dx) / n, v.y + (offset * dy) / n);
}

/** The platform triangle: filled and solid when the posture closes (or in inverse mode), faint and dashed when broken. */
export function drawPlatform(ctx: Sketch, t: ViewTransform, A: Vec2, B: Vec2, C: Vec2, solid: boolean): void {
  const a = t.toView(A);
  const b = t.toView(B);
  const c = t.toView(C);
  ctx.beginPath();
  ctx.moveTo(a.x, a.y);
  ctx.lineTo(b.x, b.y);
  ctx.lineTo(c.x, c.y);
  ctx.closePath();
  ctx.globalAlpha = solid ? 0.3 : 0.12;
  ctx.fillStyle = palette.platform;
  ctx.fill();
  ctx.globalAlpha = 1;
  ctx.lineWidth = 3;
  ctx.lineJoin = 'round';
  ctx.strokeStyle = solid ? palette.platform : palette.broken;
  ctx.setLineDash(solid ? NO_DASH : BROKEN_DASH);
  ctx.stroke();
  ctx.lineJoin = 'miter';
}
