// The dex and load link keys: valid values apply and round-trip, refused ones become one notice each and leave the options as they were.
import { describe, expect, test } from 'vitest';
import { DEXTERITY_DEFAULT, dexterityQueryEntries, parseDexterityQuery } from '../../src/model/dexterityQuery';
import { FIVE_BAR_KEYS } from '../../src/robots/fiveBar/model/fiveBarQuery';
import { keyNotices, PAGE_KEYS } from '../../src/model/queryKeys';
import { THREE_RRR_KEYS } from '../../src/robots/threeRRR/model/threeRRRQuery';

const parse = (query: string, withMoment = false): ReturnType<typeof parseDexterityQuery> =>
  parseDexterityQuery(new URLSearchParams(query), DEXTERITY_DEFAULT, withMoment);

describe('parseDexterityQuery', () => {
  test('by default nothing is shown and nothing is written', () => {
    expect(parse('').options).toEqual(DEXTERITY_DEFAULT);
    expect(dexterityQueryEntries(DEXTERITY_DEFAULT, true)).toEqual([]);
  });

  test.each([
    ['dex=map', { map: true, velocity: false, force: false }],
    ['dex=vel,force', { map: false, velocity: true, force: true }],
    ['dex=map,vel,force', { map: true, velocity: true, force: true }],
    ['dex=none', { map: false, velocity: false, force: false }],
  ])('%s', (query, shown) => {
    const { options, notices } = parse(query);
    expect(notices).toEqual([]);
    expect(options).toMatchObject(shown);
    // What it writes reads back to the same options.
    const again = parse(new URLSearchParams(dexterityQueryEntries(options, false)).toString());
    expect(again.options).toEqual(options);
  });

  test('a load round-trips, with its moment on the 3RRR only', () => {
    const five = parse('load=0.5,-2');
    expect(five.options).toMatchObject({ load: true, Fx: 0.5, Fy: -2, M: 0 });
    expect(dexterityQueryEntries(five.options, false)).toEqual([['load', '0.5,-2']]);
    const three = parse('load=1,0,-0.25', true);
    expect(three.options).toMatchObject({ load: true, Fx: 1, Fy: 0, M: -0.25 });
    expect(dexterityQueryEntries(three.options, true)).toEqual([['load', '1,0,-0.25']]);
    expect(parse('load=off').options.load).toBe(false);
  });

  test.each([
    ['dex=maps', 'noticeChoice', false],
    ['dex=map,3d', 'noticeChoice', false],
    ['load=1', 'noticeLoad', false],
    ['load=1,x', 'noticeLoad', false],
    ['load=1,2,3', 'noticeLoad', false],
    ['load=1,2,3,4', 'noticeLoad', true],
    ['load=1,1e9', 'noticeLoad', true],
    ['load=0x1,1', 'noticeLoad', false],
  ] as const)('%s is refused with one notice, the options kept', (query, id, withMoment) => {
    const base = { ...DEXTERITY_DEFAULT, map: true, load: true, Fx: 3 };
    const { options, notices } = parseDexterityQuery(new URLSearchParams(query), base, withMoment);
    expect(notices.map((n) => n.id)).toEqual([id]);
    expect(options).toEqual(base);
  });

  test('both labs read both keys (no "not a key" notice)', () => {
    const q = new URLSearchParams('dex=map&load=0,-1');
    expect(keyNotices(q, 'five-bar', FIVE_BAR_KEYS, PAGE_KEYS)).toEqual([]);
    expect(keyNotices(q, '3rrr', THREE_RRR_KEYS, PAGE_KEYS)).toEqual([]);
  });
});
