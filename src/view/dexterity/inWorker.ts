// Whether this script runs in a Web Worker (no document): a robot's dexterity part is both the page's adapter and its map worker (issue 21).
export const inWorker = (): boolean => typeof document === 'undefined' && typeof self !== 'undefined' && typeof (self as { postMessage?: unknown }).postMessage === 'function';
