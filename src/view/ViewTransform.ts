// Model ↔ view mapping for a panel: uniform scale, +y up in the model, CSS pixels on screen.
import type { Vec2 } from '../core';
import type { Box, Room } from './panelFit';

export type Bounds = { xMin: number; xMax: number; yMin: number; yMax: number };

export class ViewTransform {
  constructor(
    /** CSS px per model unit. */
    public scale = 100,
    /** Screen position (CSS px) of the model origin. */
    public originX = 0,
    public originY = 0,
  ) {}

  toView(p: Vec2): Vec2 {
    return { x: this.originX + p.x * this.scale, y: this.originY - p.y * this.scale };
  }

  toModel(v: Vec2): Vec2 {
    return { x: (v.x - this.originX) / this.scale, y: (this.originY - v.y) / this.scale };
  }

  /** Fits `bounds`, with `room` CSS px around them (tick labels), centred into `area` of the viewport, keeping a margin in CSS px. */
  fit(bounds: Bounds, area: Box, margin = 16, room: Room = { left: 0, right: 0, top: 0, bottom: 0 }): void {
    const w = Math.max(1e-9, bounds.xMax - bounds.xMin);
    const h = Math.max(1e-9, bounds.yMax - bounds.yMin);
    const across = area.x1 - area.x0 - 2 * margin - room.left - room.right;
    const down = area.y1 - area.y0 - 2 * margin - room.top - room.bottom;
    this.scale = Math.max(1e-6, Math.min(across / w, down / h));
    this.originX = (area.x0 + area.x1 + room.left - room.right) / 2 - ((bounds.xMin + bounds.xMax) / 2) * this.scale;
    this.originY = (area.y0 + area.y1 + room.top - room.bottom) / 2 + ((bounds.yMin + bounds.yMax) / 2) * this.scale;
  }

  /** Zooms by `factor` keeping the view point (vx, vy) fixed on screen. */
  zoomAt(vx: number, vy: number, factor: number): void {
    const next = Math.min(1e5, Math.max(1, this.scale * factor));
    const k = next / this.scale;
    this.originX = vx - (vx - this.originX) * k;
    this.originY = vy - (vy - this.originY) * k;
    this.scale = next;
  }

  pan(dx: number, dy: number): void {
    this.originX += dx;
    this.originY += dy;
  }

  /** Visible model rectangle of a width × height viewport. */
  visible(width: number, height: number): Bounds {
    const a = this.toModel({ x: 0, y: height });
    const b = this.toModel({ x: width, y: 0 });
    return { xMin: a.x, xMax: b.x, yMin: a.y, yMax: b.y };
  }
}
