// Page options for embedding: valid values apply, invalid ones become notices, and shared links carry only non-defaults.
import { describe, expect, test } from 'vitest';
import { isOrigin, pageOptionEntries, parsePageOptions } from '../../src/model/pageOptions';
import { readRequest as readSetState } from '../../src/view/embedBridge';

describe('parsePageOptions', () => {
  test('reads every option', () => {
    const { options, notices } = parsePageOptions(
      new URLSearchParams('embed=1&hint=1&lock=geometry&modes=ik&panels=p2,p4&parent=https://lms.example.edu,http://localhost:8080&lang=es&preset=wide-workspace'),
    );
    expect(notices).toEqual([]);
    expect(options).toMatchObject({ embed: true, hint: true, lockGeometry: true, fixedMode: 'ik', lang: 'es', preset: 'wide-workspace' });
    expect([...options.panels].sort()).toEqual(['p1', 'p2', 'p4']);
    expect(options.parents).toEqual(['https://lms.example.edu', 'http://localhost:8080']);
    expect(pageOptionEntries(options)).toEqual([
      ['embed', '1'],
      ['hint', '1'],
      ['lock', 'geometry'],
      ['modes', 'ik'],
      ['panels', 'p1,p2,p4'],
      ['parent', 'https://lms.example.edu,http://localhost:8080'],
      ['lang', 'es'],
    ]);
  });

  test.each([['embed=yes'], ['hint=yes'], ['hint='], ['lock=all'], ['modes=xy'], ['panels=p9'], ['panels='], ['parent=javascript:alert(1)'], ['parent=https://a.example/path'], ['lang=fr']])(
    '%s is refused with a notice',
    (query) => {
      const { options, notices } = parsePageOptions(new URLSearchParams(query));
      expect(notices).toHaveLength(1);
      expect(options.parents).toEqual([]);
      expect(options.panels.size).toBe(4);
    },
  );

  test('defaults produce no entries', () => {
    expect(pageOptionEntries(parsePageOptions(new URLSearchParams('')).options)).toEqual([]);
  });

  test('hint=1 asks an embedded lab for the first-visit hint; hint=0 is the default and writes nothing', () => {
    const asked = parsePageOptions(new URLSearchParams('embed=1&hint=1'));
    expect(asked.notices).toEqual([]);
    expect(asked.options).toMatchObject({ embed: true, hint: true });
    // The round trip: the entries read back as the same options.
    const again = parsePageOptions(new URLSearchParams(pageOptionEntries(asked.options)));
    expect(again.options).toMatchObject({ embed: true, hint: true });
    const off = parsePageOptions(new URLSearchParams('embed=1&hint=0'));
    expect(off.notices).toEqual([]);
    expect(off.options.hint).toBe(false);
    expect(pageOptionEntries(off.options)).toEqual([['embed', '1']]);
  });

  test.each([
    ['https://example.org', true],
    ['http://127.0.0.1:5173', true],
    ['https://example.org/', false],
    ['example.org', false],
    ['file:///etc/passwd', false],
  ])('isOrigin(%s) is %s', (text, expected) => {
    expect(isOrigin(text)).toBe(expected);
  });
});

describe('readSetState', () => {
  test('accepts a query or a state object in our namespace and version', () => {
    const a = readSetState({ source: 'm-parola', version: 1, type: 'set-state', query: 'robot=five-bar&t1=30' });
    expect(a && 'params' in a ? a.params.get('t1') : null).toBe('30');
    const b = readSetState({ source: 'm-parola', version: 1, type: 'set-state', state: { robot: 'five-bar', L1: 1.2 } });
    expect(b && 'params' in b ? b.params.get('L1') : null).toBe('1.2');
  });
  test.each([[null], ['text'], [{ source: 'other', version: 1, type: 'set-state' }], [{ source: 'm-parola', version: 1, type: 'state' }]])(
    'ignores foreign messages (%j)',
    (data) => {
      expect(readSetState(data)).toBeNull();
    },
  );
  test.each([
    [{ source: 'm-parola', version: 2, type: 'set-state', query: '' }, 'version'],
    [{ source: 'm-parola', version: 1, type: 'set-state', state: { L1: { nested: 1 } } }, 'state.L1'],
    [{ source: 'm-parola', version: 1, type: 'set-state' }, 'needs'],
    [{ source: 'm-parola', version: 1, type: 'set-state', query: 'x'.repeat(5000) }, 'too long'],
  ])('reports malformed set-state messages (%j)', (data, reason) => {
    const r = readSetState(data);
    expect(r && 'error' in r ? r.error : '').toContain(reason);
  });
});
