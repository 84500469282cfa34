// The dexterity map's raster under a panel's robot: one small square canvas holding the map's grid in its corner (see RasterImage, squareImage), placed and scaled by a CSS transform, so pan and zoom move it without redrawing and it changes only when a new map arrives (issue 9's frame cost).
import type { DexterityGrid } from '../../core';
import type { CanvasPanel } from '../CanvasPanel';
import { RasterImage } from '../rasterImage';
import { squareImage, type MapResult } from './mapJob';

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
    const sizeAndPlace = (side: number) => (): void => {
      const canvas = this.image.element;
      const px = `${String(side)}px`;
      if (canvas.style.width !== px) {
        canvas.style.width = px;
        canvas.style.height = px;
      }
      if (canvas.dataset.columns !== String(columns)) canvas.dataset.columns = String(columns);
      this.grid = grid;
      this.place();
    };
    // The worker's bitmap is shown at once; the main-thread fallback squares and decodes its image here.
    if (result.bitmap) {
      this.image.showBitmap(result.bitmap, sizeAndPlace(result.bitmap.width));
      return;
    }
    const square = squareImage(result.rgba, columns, rows);
    this.image.show(square.rgba, square.side, square.side, sizeAndPlace(square.side));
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
