// Model ↔ view mapping for a panel: uniform scale, +y up in the model, CSS pixels on screen.
import type { Vec2 } from '../core';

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

  /** Fits `bounds` centred into a width × height viewport, keeping a margin in CSS px. */
  fit(bounds: Bounds, width: number, height: number, margin = 16): void {
    const w = Math.max(1e-9, bounds.xMax - bounds.xMin);
    const h = Math.max(1e-9, bounds.yMax - bounds.yMin);
    this.scale = Math.max(1e-6, Math.min((width - 2 * margin) / w, (height - 2 * margin) / h));
    this.originX = width / 2 - ((bounds.xMin + bounds.xMax) / 2) * this.scale;
    this.originY = height / 2 + ((bounds.yMin + bounds.yMax) / 2) * this.scale;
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
