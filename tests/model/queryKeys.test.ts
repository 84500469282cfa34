// Keys a link may hold: unknown keys, keys of the other robot and repeated keys are named, page options only in links.
import { describe, expect, test } from 'vitest';
import { formatNotice } from '../../src/i18n';
import { en } from '../../src/i18n/en';
import { FIVE_BAR_DEFAULT } from '../../src/robots/fiveBar/model/FiveBarModel';
import { FIVE_BAR_KEYS, fiveBarQuery } from '../../src/robots/fiveBar/model/fiveBarQuery';
import { pageOptionEntries, parsePageOptions } from '../../src/model/pageOptions';
import { keyNotices, PAGE_KEYS } from '../../src/model/queryKeys';
import { ThreeRRRModel } from '../../src/robots/threeRRR/model/ThreeRRRModel';
import { THREE_RRR_KEYS, threeRRRQuery } from '../../src/robots/threeRRR/model/threeRRRQuery';

const say = (query: string, robot = 'five-bar', fromLink = true): string[] =>
  keyNotices(new URLSearchParams(query), robot, robot === '3rrr' ? THREE_RRR_KEYS : FIVE_BAR_KEYS, fromLink ? PAGE_KEYS : ['robot', 'preset']).map((n) =>
    formatNotice(en, n),
  );

describe('keyNotices', () => {
  test.each([
    ['foo=1', 'foo is not a key of robot=five-bar'],
    ['l1=1.2', 'l1 is not a key of robot=five-bar'],
    ['ROBOT=3rrr', 'ROBOT is not a key of robot=five-bar'],
    ['h=2', 'h is not a key of robot=five-bar'],
  ])('%s: %s', (query, message) => {
    expect(say(query)).toEqual([message]);
  });

  test('a key of the other robot is named', () => {
    expect(say('robot=3rrr&L1=2&asm=%2B', '3rrr')).toEqual(['L1 is not a key of robot=3rrr', 'asm is not a key of robot=3rrr']);
  });

  test('a repeated key says which value was used', () => {
    expect(say('L1=1.2&L1=abc')).toEqual(['L1 is given 2 times; the first (1.2) was used']);
    expect(say('mode=ik&mode=fk&mode=ik')).toEqual(['mode is given 3 times; the first (ik) was used']);
  });

  test('page options are keys of a link, but not of a message from the parent page', () => {
    expect(say('embed=1&lock=geometry&panels=p2&lang=es&preset=default&robot=five-bar')).toEqual([]);
    expect(say('embed=0&robot=3rrr&L1=1', 'five-bar', false)).toEqual(['embed is a page option: only a link sets it']);
  });

  test('every key the labs and the page write is known, so their own links load without a key notice', () => {
    const five = new URLSearchParams(fiveBarQuery(FIVE_BAR_DEFAULT, FIVE_BAR_DEFAULT.theta));
    const m = new ThreeRRRModel();
    // A complex root chosen, so the link holds phiIm and roots too.
    const complex = m.roots.find((r) => !r.real);
    if (complex) m.chooseRoot(complex.slot);
    const p = m.posture;
    const three = new URLSearchParams(
      threeRRRQuery(m.state, p.theta, { x: p.G.x, y: p.G.y, phi: p.phi }, m.state.workingModes, { roots: m.roots, chosen: m.chosenRoot }),
    );
    expect(three.has('phiIm') && three.has('roots')).toBe(true);
    const page = parsePageOptions(new URLSearchParams('embed=1&lock=geometry&modes=fk&panels=p2,p4&parent=https://lms.example.edu&lang=es'));
    const pageKeys = pageOptionEntries(page.options).map(([k]) => k);
    expect(pageKeys.length).toBeGreaterThan(3);
    expect(keyNotices(five, 'five-bar', FIVE_BAR_KEYS, PAGE_KEYS)).toEqual([]);
    expect(keyNotices(three, '3rrr', THREE_RRR_KEYS, PAGE_KEYS)).toEqual([]);
    for (const key of pageKeys) expect(PAGE_KEYS).toContain(key);
  });
});
