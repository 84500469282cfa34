// Lazy part run as a Web Worker (issue 12): computes dexterity maps off the main thread and sends them back with their image squared and made into an ImageBitmap, the buffers and the bitmap transferred, not copied, so the page only has to show it.
import { computeMap, squareImage, type MapRequest, type MapResult } from '../view/dexterity/mapJob';

type Scope = {
  onmessage: ((e: MessageEvent<{ id: number; request: MapRequest }>) => void) | null;
  postMessage: (message: unknown, transfer: Transferable[]) => void;
};
const scope = self as unknown as Scope;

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

scope.onmessage = (e) => {
  const { id, request } = e.data;
  let result: MapResult | null;
  try {
    result = computeMap(request);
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
