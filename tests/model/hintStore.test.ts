// The first-visit hints' store: finished hints are kept across visits where storage works, remembered for the visit where it does not, and a storage that throws never throws out of it.
import { describe, expect, test } from 'vitest';
import { HINT_STORAGE_KEY, hintKey, hintStore } from '../../src/model/hintStore';

/** A localStorage stand-in (getItem/setItem over a Map). */
function memoryStorage(initial: Record<string, string> = {}): Pick<Storage, 'getItem' | 'setItem'> & { data: Map<string, string> } {
  const data = new Map(Object.entries(initial));
  return { data, getItem: (k) => data.get(k) ?? null, setItem: (k, v) => void data.set(k, v) };
}

describe('hintStore', () => {
  test('a finished hint is done in a later visit (a new store over the same storage); the other mode and robot are not', () => {
    const storage = memoryStorage();
    const first = hintStore(() => storage);
    expect(first.done(hintKey('five-bar', 'fk'))).toBe(false);
    first.finish(hintKey('five-bar', 'fk'));
    expect(first.done(hintKey('five-bar', 'fk'))).toBe(true);
    const later = hintStore(() => storage);
    expect(later.done(hintKey('five-bar', 'fk'))).toBe(true);
    expect(later.done(hintKey('five-bar', 'ik'))).toBe(false);
    expect(later.done(hintKey('3rrr', 'fk'))).toBe(false);
    later.finish(hintKey('3rrr', 'ik'));
    expect(storage.data.get(HINT_STORAGE_KEY)?.split(' ').sort()).toEqual(['3rrr:ik', 'five-bar:fk']);
  });

  test('finishing twice writes the key once', () => {
    const storage = memoryStorage();
    const store = hintStore(() => storage);
    store.finish('a:fk');
    store.finish('a:fk');
    expect(storage.data.get(HINT_STORAGE_KEY)).toBe('a:fk');
  });

  test('a stored value it did not write (empty words, unknown keys) only marks those keys', () => {
    const store = hintStore(() => memoryStorage({ [HINT_STORAGE_KEY]: '  five-bar:ik  junk ' }));
    expect(store.done('five-bar:ik')).toBe(true);
    expect(store.done('five-bar:fk')).toBe(false);
    expect(store.done('')).toBe(false);
  });

  type StorageGetter = () => Pick<Storage, 'getItem' | 'setItem'> | null;
  const refuse = (): never => {
    throw new DOMException('denied', 'SecurityError');
  };
  test.each<[string, StorageGetter]>([
    ['the storage itself throws (a sandboxed frame)', refuse],
    ['there is no storage', () => null],
    ['reads and writes throw (private mode, a full store)', () => ({ getItem: refuse, setItem: refuse })],
  ])('when %s, nothing throws and the visit still remembers', (_, storage) => {
    const store = hintStore(storage);
    expect(store.done('five-bar:fk')).toBe(false);
    expect(() => { store.finish('five-bar:fk'); }).not.toThrow();
    expect(store.done('five-bar:fk')).toBe(true);
  });
});
