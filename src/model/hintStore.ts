// Which first-visit hints (one per robot and mode, issue 20 §4) the student is done with: kept in localStorage where the page may use it, else for this visit only.

/** The localStorage key; its value lists the finished hints' keys, separated by spaces ("five-bar fk" is written "five-bar:fk"). */
export const HINT_STORAGE_KEY = 'm-parola-hints';

/** A hint's key: one per robot and mode, so the inverse hint still shows once the forward one is done. */
export const hintKey = (robot: string, mode: string): string => `${robot}:${mode}`;

export type HintStore = {
  done: (key: string) => boolean;
  /** Dismissed, or the student dragged something there: not shown again (in later visits too, where storage works). */
  finish: (key: string) => void;
};

/**
 * `storage` may throw (a frame sandboxed without allow-same-origin throws a SecurityError on any access to
 * localStorage) or fail to write (a full or private store): every access is guarded, nothing reaches the console, and
 * the store then remembers for this visit only.
 */
export function hintStore(storage: () => Pick<Storage, 'getItem' | 'setItem'> | null): HintStore {
  const finished = new Set<string>();
  try {
    for (const key of (storage()?.getItem(HINT_STORAGE_KEY) ?? '').split(' ')) if (key !== '') finished.add(key);
  } catch {
    // No storage here: every hint shows once per visit.
  }
  return {
    done: (key) => finished.has(key),
    finish: (key) => {
      if (finished.has(key)) return;
      finished.add(key);
      try {
        storage()?.setItem(HINT_STORAGE_KEY, [...finished].join(' '));
      } catch {
        // Not kept for the next visit; this one remembers.
      }
    },
  };
}
