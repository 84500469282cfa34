// Lazy part run as a Web Worker (issue 12): computes dexterity maps off the main thread and sends them back, the buffers transferred, not copied.
import { computeMap, type MapRequest } from '../view/dexterity/mapJob';

type Scope = {
  onmessage: ((e: MessageEvent<{ id: number; request: MapRequest }>) => void) | null;
  postMessage: (message: unknown, transfer: Transferable[]) => void;
};
const scope = self as unknown as Scope;

scope.onmessage = (e) => {
  const { id, request } = e.data;
  try {
    const result = computeMap(request);
    scope.postMessage({ id, result }, result ? [result.values.buffer, result.rgba.buffer] : []);
  } catch (error) {
    // A refused design (RangeError from the core) is answered, so the page never waits for a map that will not come.
    scope.postMessage({ id, result: null, error: String(error) }, []);
  }
};
