// A minimal typed observable: models announce what changed so views redraw only the layers that depend on it.

export type Listener<T> = (change: T) => void;

export class Emitter<T> {
  private readonly listeners = new Set<Listener<T>>();

  subscribe(listener: Listener<T>): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  emit(change: T): void {
    for (const listener of this.listeners) listener(change);
  }
}
