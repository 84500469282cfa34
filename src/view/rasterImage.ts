// A raster under a panel's drawing (a dexterity map, the slice's region counts) on a canvas whose bitmap is handed over whole (ImageBitmapRenderingContext), not drawn with a 2D context.
//
// Why: with software compositing a 2D canvas on the page is produced and uploaded again at every commit, changed or
// not; a map under the robot cost a drag frame about a sixth of its time (issue 9). A bitmaprenderer canvas shows the
// ImageBitmap it was given and has nothing to produce. Measured against an <img> made by toBlob (whose PNG encoding
// ran on the main thread for every draft of a drag), it was cheaper again.

export class RasterImage {
  readonly element: HTMLCanvasElement;
  private readonly context: ImageBitmapRenderingContext | null;
  /** The latest request: a bitmap made for an older one after a newer one was asked for is dropped. */
  private latest = 0;

  constructor(className: string) {
    const canvas = document.createElement('canvas');
    canvas.className = className;
    canvas.setAttribute('aria-hidden', 'true');
    this.element = canvas;
    this.context = canvas.getContext('bitmaprenderer');
  }

  /** Shows `rgba` (width × height, rows top down) once its bitmap is made; `onShown` runs when the canvas shows it. */
  show(rgba: Uint8ClampedArray, width: number, height: number, onShown?: () => void): void {
    const id = ++this.latest;
    createImageBitmap(new ImageData(rgba as Uint8ClampedArray<ArrayBuffer>, width, height)).then(
      (bitmap) => {
        if (id !== this.latest) {
          bitmap.close();
          return;
        }
        this.present(bitmap, onShown);
      },
      () => {
        // No bitmap (out of memory): the last raster stays.
      },
    );
  }

  /** Shows a bitmap made elsewhere (a worker's) now; `onShown` runs once the canvas shows it. */
  showBitmap(bitmap: ImageBitmap, onShown?: () => void): void {
    this.latest++;
    this.present(bitmap, onShown);
  }

  /** Shows nothing (and drops a bitmap still being made). */
  clear(): void {
    this.latest++;
    this.context?.transferFromImageBitmap(null);
  }

  private present(bitmap: ImageBitmap, onShown?: () => void): void {
    const canvas = this.element;
    // The canvas's own size is the raster's (in cells); CSS sizes and places it.
    if (canvas.width !== bitmap.width) canvas.width = bitmap.width;
    if (canvas.height !== bitmap.height) canvas.height = bitmap.height;
    this.context?.transferFromImageBitmap(bitmap);
    onShown?.();
  }
}
