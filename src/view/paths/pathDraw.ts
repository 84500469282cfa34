// Drawing of issue 13's path: the tracked samples as a line (solid where the robot follows, dotted where it cannot), its handles' points, and the event glyphs, told apart by shape, not colour alone.
import type { PathEvent, PathEventKind, PathSample, Vec2 } from '../../core';
import type { Sketch } from '../vectorSketch';
import type { ViewTransform } from '../ViewTransform';

export const PATH_COLOUR = '#7b1fa2';
const PATH_OFF = '#8a8f9c';
const GLYPH_EDGE = '#1b1b1b';
const NO_DASH: number[] = [];
const OFF_DASH = [2, 4];

/** A sample's point in a panel, or null where it has none to draw (forward mode, the loop open). */
export type SamplePoint = (p: PathSample) => Vec2 | null;

/**
 * The samples as polylines: consecutive samples whose points exist are joined, solid where both are reachable and
 * dotted otherwise; a jump longer than `maxJump` (model units: a wrap of an angle at ±π in p2) breaks the line.
 */
export function strokePath(ctx: Sketch, t: ViewTransform, samples: readonly PathSample[], point: SamplePoint, maxJump = Infinity): void {
  for (const reachable of [true, false]) {
    ctx.beginPath();
    let last: Vec2 | null = null;
    let lastOn = false;
    for (const p of samples) {
      const q = point(p);
      if (!q || !Number.isFinite(q.x) || !Number.isFinite(q.y)) {
        last = null;
        continue;
      }
      const on = p.reachable;
      const v = t.toView(q);
      const joined = last !== null && Math.hypot(q.x - last.x, q.y - last.y) <= maxJump && (on && lastOn) === reachable;
      if (joined) ctx.lineTo(v.x, v.y);
      else ctx.moveTo(v.x, v.y);
      last = q;
      lastOn = on;
    }
    ctx.strokeStyle = reachable ? PATH_COLOUR : PATH_OFF;
    ctx.lineWidth = reachable ? 2.5 : 2;
    ctx.setLineDash(reachable ? NO_DASH : OFF_DASH);
    ctx.stroke();
  }
  ctx.setLineDash(NO_DASH);
}

/** An event's glyph centred at view point (x, y): ▽ exit, △ entry, ■ type 1, ✕ type 2 (`r` its half size, px). */
export function eventGlyph(ctx: Sketch, kind: PathEventKind, x: number, y: number, r = 6): void {
  ctx.beginPath();
  ctx.lineWidth = 2;
  ctx.strokeStyle = GLYPH_EDGE;
  if (kind === 'exit' || kind === 'entry') {
    const d = kind === 'exit' ? 1 : -1;
    ctx.moveTo(x - r, y - d * r * 0.8);
    ctx.lineTo(x + r, y - d * r * 0.8);
    ctx.lineTo(x, y + d * r);
    ctx.closePath();
    ctx.fillStyle = '#ffffff';
    ctx.fill();
    ctx.stroke();
  } else if (kind === 'type1') {
    ctx.rect(x - r * 0.8, y - r * 0.8, 1.6 * r, 1.6 * r);
    ctx.fillStyle = '#e65100';
    ctx.fill();
    ctx.stroke();
  } else {
    ctx.lineWidth = 3;
    ctx.strokeStyle = '#c62828';
    ctx.moveTo(x - r, y - r);
    ctx.lineTo(x + r, y + r);
    ctx.moveTo(x + r, y - r);
    ctx.lineTo(x - r, y + r);
    ctx.stroke();
  }
}

/** Every event's glyph where the tracked posture is at that event. */
export function drawEvents(ctx: Sketch, t: ViewTransform, events: readonly PathEvent[], point: SamplePoint): void {
  for (const e of events) {
    const q = point(e.sample);
    if (!q || !Number.isFinite(q.x) || !Number.isFinite(q.y)) continue;
    const v = t.toView(q);
    eventGlyph(ctx, e.kind, v.x, v.y);
  }
}

/** A small ring at a path point that has a handle (its start, end or centre). */
export function pathPoints(ctx: Sketch, t: ViewTransform, points: readonly Vec2[]): void {
  ctx.beginPath();
  for (const p of points) {
    if (!Number.isFinite(p.x) || !Number.isFinite(p.y)) continue;
    const v = t.toView(p);
    ctx.moveTo(v.x + 6, v.y);
    ctx.arc(v.x, v.y, 6, 0, 2 * Math.PI);
  }
  ctx.fillStyle = '#ffffff';
  ctx.fill();
  ctx.lineWidth = 2.5;
  ctx.strokeStyle = PATH_COLOUR;
  ctx.stroke();
}

/** A legend sample of the glyphs, 28×14 like the legend's others. */
export function legendSample(kind: 'path' | 'events'): SVGElement {
  const SVG = 'http://www.w3.org/2000/svg';
  const box = document.createElementNS(SVG, 'svg');
  box.setAttribute('width', kind === 'path' ? '28' : '56');
  box.setAttribute('height', '14');
  box.setAttribute('aria-hidden', 'true');
  box.setAttribute('focusable', 'false');
  box.innerHTML =
    kind === 'path'
      ? `<line x1="2" y1="7" x2="15" y2="7" stroke="${PATH_COLOUR}" stroke-width="2.5"/><line x1="16" y1="7" x2="27" y2="7" stroke="${PATH_OFF}" stroke-width="2" stroke-dasharray="2 4"/>`
      : `<path d="M2 2.5H12L7 12Z" fill="#fff" stroke="${GLYPH_EDGE}" stroke-width="1.5"/><path d="M16 11.5H26L21 2Z" fill="#fff" stroke="${GLYPH_EDGE}" stroke-width="1.5"/><rect x="30" y="2.5" width="9" height="9" fill="#e65100" stroke="${GLYPH_EDGE}" stroke-width="1.5"/><path d="M44 2L53 12M53 2L44 12" stroke="#c62828" stroke-width="2.5"/>`;
  return box;
}
