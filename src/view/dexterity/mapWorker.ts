// The loop of a dexterity map worker (issue 12): computes maps off the main thread with a robot's kernels and sends them back with their image squared and made into an ImageBitmap, the buffers and the bitmap transferred, not copied, so the page only has to show it. Each robot's worker part is this loop with its kernels (src/robots/<robot>/tools/dexterityPart.ts, issue 21); DOM-free, no window.
import { computeMap, squareImage, type MapKernels, type MapRequest, type MapResult } from './mapJob';

type Scope = {
  onmessage: ((e: MessageEvent<{ id: number; request: MapRequest }>) => void) | null;
  postMessage: (message: unknown, transfer: Transferable[]) => void;
};

/** The map's bitmap, or none where this worker cannot make one (the page then makes it from `rgba`). */
async function bitmapOf(result: MapResult): Promise<ImageBitmap | undefined> {
  if (typeof createImageBitmap !== 'function' || typeof ImageData !== 'function') return undefined;
  const { rgba, side } = squareImage(result.rgba, result.grid.columns, result.grid.rows);
  try {
    return await createImageBitmap(new ImageData(rgba as Uint8ClampedArray<ArrayBuffer>, side, side));
  } catch {
    return undefined;
  }
}

/** Answers the page's map requests with `kernels`, in the worker this runs in. */
export function runMapWorker(kernels: MapKernels): void {
  const scope = self as unknown as Scope;
  scope.onmessage = (e) => {
    const { id, request } = e.data;
    let result: MapResult | null;
    try {
      result = computeMap(kernels, request);
    } catch (error) {
      // A refused design (RangeError from the core) is answered, so the page never waits for a map that will not come.
      scope.postMessage({ id, result: null, error: String(error) }, []);
      return;
    }
    if (!result) {
      scope.postMessage({ id, result: null }, []);
      return;
    }
    const done = result;
    void bitmapOf(done).then((bitmap) => {
      const transfer: Transferable[] = [done.values.buffer, done.rgba.buffer];
      if (bitmap) transfer.push(bitmap);
      scope.postMessage({ id, result: bitmap ? { ...done, bitmap } : done }, transfer);
    });
  };
}
