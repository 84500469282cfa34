// A robot's posture reader that throws where the loops are open: for the adapters' computations that need a closed posture (ellipses, maps), which the shared views call only when one is drawn.

/** `read` as a function that returns its value, or throws a RangeError saying `open` when it gives null. */
export function requireClosed<T>(read: () => T | null, open: string): () => T {
  return () => {
    const value = read();
    if (value === null) throw new RangeError(open);
    return value;
  };
}
