// Requests from a course page: set-state and get-state in our namespace, and plain reasons for malformed ones.
import { describe, expect, test } from 'vitest';
import { readRequest } from '../../src/view/embedBridge';

describe('readRequest', () => {
  test('a get-state request asks for the state', () => {
    expect(readRequest({ source: 'm-parola', version: 1, type: 'get-state' })).toEqual({ getState: true });
  });

  test.each([
    [{ source: 'm-parola', version: '1', type: 'set-state', query: 't1=30' }, 'version must be the number 1'],
    [{ source: 'm-parola', type: 'get-state' }, 'version must be the number 1'],
    [{ source: 'm-parola', version: 2, type: 'get-state' }, 'unsupported version 2 (this lab speaks 1)'],
  ])('%j is refused: %s', (data, reason) => {
    const r = readRequest(data);
    expect(r && 'error' in r ? r.error : '').toBe(reason);
  });
});
