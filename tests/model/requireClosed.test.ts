// requireClosed: the value where the posture is closed, a RangeError naming why where it is open.
import { describe, expect, test } from 'vitest';
import { requireClosed } from '../../src/model/requireClosed';

describe('requireClosed', () => {
  test('gives the reader’s value while it has one, and throws its reason once it gives null', () => {
    let value: { x: number } | null = { x: 2 };
    const read = requireClosed(() => value, 'the loop is open');
    expect(read()).toEqual({ x: 2 });
    value = null;
    expect(() => read()).toThrow(new RangeError('the loop is open'));
  });
});
