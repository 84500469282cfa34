// The dexterity map's raster under a panel's robot: one small canvas the size of the map's grid (see RasterImage), placed and scaled by a CSS transform, so pan and zoom move it without redrawing and it changes only when a new map arrives (issue 9's frame cost).
import type { DexterityGrid } from '../../core';
import type { CanvasPanel } from '../CanvasPanel';
import { RasterImage } from '../rasterImage';
import type { MapResult } from './mapJob';

export class RasterLayer {
  private readonly image = new RasterImage('dex-raster');
  /** The grid of the map on the canvas (what it is placed by). */
  private grid: DexterityGrid | null = null;
  private placed = '';

  constructor(private readonly panel: CanvasPanel) {
    const canvas = this.image.element;
    canvas.hidden = true;
    panel.addUnderlay(canvas);
    panel.onViewChanged(() => {
      this.place();
    });
  }

  /** Shows a new map (its RGBA image), placed once the canvas holds it, so a map is never placed over the last one's cells. */
  show(result: MapResult): void {
    const grid = result.grid;
    const { columns, rows } = grid;
    // A square image, the grid in its top left corner and the rest transparent: the map's shape follows the
    // workspace's, but a canvas whose size changes lays out the whole page (its intrinsic size), which every draft of
    // a geometry drag did. The longer side is the request's (even) size or one more (mapGrid's rounding): the odd one
    // of the two serves both, so all drafts of a drag share one canvas size.
    const side = Math.max(columns, rows) | 1;
    const rgba = columns === side && rows === side ? result.rgba : padded(result.rgba, columns, rows, side);
    this.image.show(rgba, side, side, () => {
      const canvas = this.image.element;
      const px = `${String(side)}px`;
      if (canvas.style.width !== px) {
        canvas.style.width = px;
        canvas.style.height = px;
      }
      if (canvas.dataset.columns !== String(columns)) canvas.dataset.columns = String(columns);
      this.grid = grid;
      this.place();
    });
  }

  /** No map (the workspace is empty): nothing drawn, rather than the last design's map. */
  clear(): void {
    this.image.clear();
    this.grid = null;
    delete this.image.element.dataset.columns;
  }

  setVisible(visible: boolean): void {
    const canvas = this.image.element;
    if (canvas.hidden === !visible) return;
    canvas.hidden = !visible;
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
    this.image.element.style.transform = transform;
  }
}

/** `rgba` (columns × rows) copied into the top left corner of a transparent side × side image. */
function padded(rgba: Uint8ClampedArray, columns: number, rows: number, side: number): Uint8ClampedArray {
  const out = new Uint8ClampedArray(4 * side * side);
  for (let j = 0; j < rows; j++) out.set(rgba.subarray(4 * j * columns, 4 * (j + 1) * columns), 4 * j * side);
  return out;
}
