// The dexterity map's raster under a panel's robot: one small canvas about the size of the map's grid, placed and scaled by a CSS transform, so pan and zoom move it without redrawing and it is redrawn only when a new map arrives (issue 9's frame cost).
import type { DexterityGrid } from '../../core';
import type { CanvasPanel } from '../CanvasPanel';
import type { MapResult } from './mapJob';

export class RasterLayer {
  readonly canvas: HTMLCanvasElement;
  private grid: DexterityGrid | null = null;
  private placed = '';
  /** The size of the map drawn in the canvas's corner (the canvas may be a little larger). */
  private drawnColumns = 0;
  private drawnRows = 0;

  constructor(private readonly panel: CanvasPanel) {
    const canvas = document.createElement('canvas');
    canvas.className = 'dex-raster';
    canvas.setAttribute('aria-hidden', 'true');
    canvas.hidden = true;
    this.canvas = canvas;
    panel.addUnderlay(canvas);
    panel.onViewChanged(() => {
      this.place();
    });
  }

  /**
   * Draws a new map (its RGBA image) into the canvas's top-left corner and places it. The canvas keeps its size while
   * the maps fit it without wasting most of it, so the drafts of a drag (whose grids differ by a cell or two) repaint
   * the same small bitmap rather than reallocating it (issue 12's frame cost).
   */
  show(result: MapResult): void {
    const { columns, rows } = result.grid;
    const c = this.canvas;
    const ctx = c.getContext('2d');
    const longer = Math.max(columns, rows);
    const fits = columns <= c.width && rows <= c.height && 2 * longer >= c.width;
    if (!fits) {
      // Square, with a little room to spare: a drag changes the grid's shape but hardly its longer side (the size asked).
      const side = longer + 2;
      c.width = side;
      c.height = side;
      c.style.width = `${String(side)}px`;
      c.style.height = `${String(side)}px`;
    } else if (columns < this.drawnColumns || rows < this.drawnRows) {
      // What the last map covered beyond this one's corner.
      ctx?.clearRect(0, 0, c.width, c.height);
    }
    ctx?.putImageData(new ImageData(result.rgba as Uint8ClampedArray<ArrayBuffer>, columns, rows), 0, 0);
    this.drawnColumns = columns;
    this.drawnRows = rows;
    if (c.dataset.columns !== String(columns)) c.dataset.columns = String(columns);
    this.grid = result.grid;
    this.place();
  }

  /** No map (the workspace is empty): nothing drawn, rather than the last design's map. */
  clear(): void {
    const c = this.canvas;
    c.getContext('2d')?.clearRect(0, 0, c.width, c.height);
    this.drawnColumns = 0;
    this.drawnRows = 0;
    delete c.dataset.columns;
  }

  setVisible(visible: boolean): void {
    if (this.canvas.hidden === !visible) return;
    this.canvas.hidden = !visible;
  }

  /** The CSS transform taking the grid's pixels to the grid's model rectangle in the panel's current view. */
  private place(): void {
    const g = this.grid;
    if (!g) return;
    const t = this.panel.transform;
    const corner = t.toView({ x: g.xMin, y: g.yMax });
    const sx = ((g.xMax - g.xMin) / g.columns) * t.scale;
    const sy = ((g.yMax - g.yMin) / g.rows) * t.scale;
    const transform = `translate(${corner.x.toFixed(2)}px, ${corner.y.toFixed(2)}px) scale(${sx.toFixed(5)}, ${sy.toFixed(5)})`;
    if (transform === this.placed) return;
    this.placed = transform;
    this.canvas.style.transform = transform;
  }
}
