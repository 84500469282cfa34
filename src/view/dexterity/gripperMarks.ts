// What issue 12 draws at the gripper, in view px through Sketch: a gain ellipse (cut and labelled "→ ∞" when unbounded), the 3RRR's rotation gauge, the load arrow and the moment dial.
import type { GainEllipse, Vec2 } from '../../core';
import type { Sketch } from '../vectorSketch';

/** Radius of the 3RRR moment dial and of the rotation gauge, CSS px. */
export const DIAL_PX = 50;
const GAUGE_PX = 24;

/**
 * An ellipse at `c` (view px) with semi-axes scaled by `k` px per unit; an unbounded one (or one larger than the panel)
 * is drawn as the strip or the ellipse cut at `reach`, and labelled "→ ∞".
 */
export function drawEllipse(ctx: Sketch, c: Vec2, e: GainEllipse, k: number, reach: number, colour: string, dash: number[], name: string): void {
  const a = Math.min(e.major * k, reach);
  const b = Math.min(e.minor * k, reach);
  const clipped = e.unbounded || e.major * k > reach;
  // Model angles are counter-clockwise with +y up; on screen y runs down.
  const ux = Math.cos(e.angle), uy = -Math.sin(e.angle);
  const vx = -uy, vy = ux;
  ctx.strokeStyle = colour;
  ctx.fillStyle = colour;
  ctx.lineWidth = 2;
  ctx.setLineDash(dash);
  ctx.beginPath();
  if (a > 0 || b > 0) {
    const n = 48;
    for (let i = 0; i <= n; i++) {
      const s = (2 * Math.PI * i) / n;
      const x = c.x + a * Math.cos(s) * ux + b * Math.sin(s) * vx;
      const y = c.y + a * Math.cos(s) * uy + b * Math.sin(s) * vy;
      if (i === 0) ctx.moveTo(x, y);
      else ctx.lineTo(x, y);
    }
  }
  ctx.stroke();
  ctx.setLineDash([]);
  // The label sits at the end of the major axis, or inside the panel's reach when that end is beyond it.
  const d = Math.min(a, 60) + 6;
  ctx.fillText(clipped ? `${name} → ∞` : name, c.x + d * ux + 4, c.y + d * uy - 8);
}

/** The 3RRR's rotation gauge: an arc of ± the platform's largest turn for the same joint step (radians), "→ ∞" at a type-2 singularity. */
export function drawGauge(ctx: Sketch, c: Vec2, turn: number, colour: string): void {
  const sweep = Math.min(Number.isFinite(turn) ? turn : Math.PI, Math.PI);
  ctx.lineWidth = 3;
  ctx.strokeStyle = colour;
  ctx.beginPath();
  // Centred below G, where the moment dial's handle (which starts at the top) is least often.
  ctx.arc(c.x, c.y, GAUGE_PX, Math.PI / 2 - sweep, Math.PI / 2 + sweep);
  ctx.stroke();
  ctx.textAlign = 'center';
  ctx.fillText(Number.isFinite(turn) ? 'φ̇' : 'φ̇ → ∞', c.x, c.y + GAUGE_PX + 14);
  ctx.textAlign = 'left';
}

export function drawArrow(ctx: Sketch, from: Vec2, to: Vec2, colour: string): void {
  const dx = to.x - from.x;
  const dy = to.y - from.y;
  const n = Math.hypot(dx, dy);
  ctx.strokeStyle = colour;
  ctx.fillStyle = colour;
  ctx.lineWidth = 3;
  ctx.lineCap = 'round';
  ctx.beginPath();
  ctx.moveTo(from.x, from.y);
  ctx.lineTo(to.x, to.y);
  ctx.stroke();
  if (n < 1) return;
  const ux = dx / n, uy = dy / n;
  const head = Math.min(12, n);
  ctx.beginPath();
  ctx.moveTo(to.x + ux * 2, to.y + uy * 2);
  ctx.lineTo(to.x - ux * head - uy * head * 0.5, to.y - uy * head + ux * head * 0.5);
  ctx.lineTo(to.x - ux * head + uy * head * 0.5, to.y - uy * head - ux * head * 0.5);
  ctx.closePath();
  ctx.fill();
  ctx.fillText('F', to.x + 8, to.y);
}

/** The moment dial: a ring around G, the arc from its top to the handle (counter-clockwise positive), in quarter turns per ℓ. */
export function drawDial(ctx: Sketch, c: Vec2, turns: number, colour: string): void {
  ctx.strokeStyle = colour;
  ctx.fillStyle = colour;
  ctx.lineWidth = 1;
  ctx.globalAlpha = 0.6;
  ctx.setLineDash([2, 4]);
  ctx.beginPath();
  ctx.arc(c.x, c.y, DIAL_PX, 0, 2 * Math.PI);
  ctx.stroke();
  ctx.globalAlpha = 1;
  ctx.setLineDash([]);
  ctx.lineWidth = 3;
  const top = -Math.PI / 2;
  const end = top - turns * (Math.PI / 4);
  ctx.beginPath();
  ctx.arc(c.x, c.y, DIAL_PX, Math.min(top, end), Math.max(top, end));
  ctx.stroke();
  // The knob the "load M" handle sits on.
  ctx.beginPath();
  ctx.arc(c.x + DIAL_PX * Math.cos(end), c.y + DIAL_PX * Math.sin(end), 6, 0, 2 * Math.PI);
  ctx.fill();
  // Outside the ring, beyond the handle's disc.
  ctx.textAlign = 'center';
  ctx.fillText('M', c.x + (DIAL_PX + 26) * Math.cos(end), c.y + (DIAL_PX + 26) * Math.sin(end));
  ctx.textAlign = 'left';
}
