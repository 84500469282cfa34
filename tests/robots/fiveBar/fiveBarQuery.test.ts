// Five-bar URL schema: a state survives a round trip through the query, and every refused value leaves the rest applied.
import { describe, expect, test } from 'vitest';
import { formatNotice } from '../../../src/i18n';
import { en } from '../../../src/i18n/en';
import { FIVE_BAR_DEFAULT, FiveBarModel } from '../../../src/robots/fiveBar/model/FiveBarModel';
import { fiveBarQuery, parseFiveBarQuery } from '../../../src/robots/fiveBar/model/fiveBarQuery';

describe('five-bar query', () => {
  test('round trip of a dragged, stretched inverse-mode state', () => {
    const m = new FiveBarModel();
    m.moveB2({ x: 1.7, y: 0.9 });
    m.setMode('ik');
    m.flipWorkingMode(1);
    m.setTarget({ x: 0.61, y: 1.52 });
    const query = fiveBarQuery(m.state, m.posture.theta);
    const { state, notices } = parseFiveBarQuery(new URLSearchParams(query), FIVE_BAR_DEFAULT);
    expect(notices).toEqual([]);
    const restored = new FiveBarModel(state);
    expect(restored.state.mode).toBe('ik');
    expect(restored.state.workingModes).toEqual(m.state.workingModes);
    for (const k of ['b', 'L1', 'L2', 'L3', 'L4'] as const) expect(restored.state.geometry[k]).toBeCloseTo(m.state.geometry[k], 9);
    expect(restored.posture.theta[0]).toBeCloseTo(m.posture.theta[0], 8);
    expect(restored.posture.theta[1]).toBeCloseTo(m.posture.theta[1], 8);
  });

  test('a literal + in the query (decoded as a space) reads as +', () => {
    const { state, notices } = parseFiveBarQuery(new URLSearchParams('asm=+&wm=+-'), FIVE_BAR_DEFAULT);
    expect(notices).toEqual([]);
    expect(state.assemblyMode).toBe(1);
    expect(state.workingModes).toEqual([1, -1]);
  });

  test.each([
    ['L1=-1', 'L1=-1'],
    ['L2=abc', 'L2=abc'],
    ['b=Infinity', 'b=Infinity'],
    ['mode=xx', 'mode=xx'],
    ['asm=++', 'asm=++'],
    ['wm=+', 'wm=+'],
    ['t1=1e6', 't1=1e6'],
    // Number() would read these as 5, 3 and 7.
    ['L1=0x5', 'L1=0x5'],
    ['L1=0b11', 'L1=0b11'],
    ['t1=0o7', 't1=0o7'],
    ['L1=1.2.3', 'L1=1.2.3'],
    ['L1=' + 'A'.repeat(5000), 'L1=AAAA'],
    // The other mode's input, used only when the mode's own is absent, must close.
    ['x=30&y=30', 'outside the workspace'],
    ['mode=ik&t1=180&t2=0', 'no real posture'],
  ])('%s is refused with a notice naming it, and the rest of the state is kept', (query, mentioned) => {
    const { state, notices } = parseFiveBarQuery(new URLSearchParams(`${query}&L3=1.3`), FIVE_BAR_DEFAULT);
    expect(notices.map((n) => formatNotice(en, n)).join(' ')).toContain(mentioned);
    expect(state.geometry.L3).toBe(1.3);
    expect(Number.isFinite(state.target.x + state.target.y + state.theta[0] + state.theta[1])).toBe(true);
  });
});

test('decimal forms a link may use are read: 1.5, .5, 5., -2e-1, +3 (a + in a query is a space)', () => {
  const { state, notices } = parseFiveBarQuery(new URLSearchParams('L1=1.5&L2=.5&L3=5.&b=-2e-1&L4=+3'), FIVE_BAR_DEFAULT);
  expect(notices).toEqual([]);
  expect(state.geometry).toMatchObject({ L1: 1.5, L2: 0.5, L3: 5, b: -0.2, L4: 3 });
});

test('a notice quotes at most 80 characters of a value, however long the link', () => {
  const { notices } = parseFiveBarQuery(new URLSearchParams(`L1=${'9'.repeat(400)}`), FIVE_BAR_DEFAULT);
  const message = notices.map((n) => formatNotice(en, n)).join(' ');
  expect(message).toContain(`${'9'.repeat(76)}…`);
  expect(message.length).toBeLessThan(160);
});

describe('a link restores a broken five-bar as it was drawn', () => {
  test.each([
    ['forward angles with no real posture', 'mode=fk&t1=180&t2=0', 'fk'],
    ['an inverse target outside the workspace', 'mode=ik&x=30&y=30&t1=100&t2=45', 'ik'],
  ] as const)('%s: taken without a notice, drawn broken, the state written back the same', (_name, query, mode) => {
    const { state, notices } = parseFiveBarQuery(new URLSearchParams(query), FIVE_BAR_DEFAULT);
    expect(notices).toEqual([]);
    const m = new FiveBarModel();
    m.apply(state);
    expect(m.state.mode).toBe(mode);
    expect(m.posture.closed).toBe(false);
    const again = parseFiveBarQuery(new URLSearchParams(fiveBarQuery(m.state, m.posture.theta)), FIVE_BAR_DEFAULT);
    expect(again.notices).toEqual([]);
    // The link rounds to ten digits or so.
    const numbers = (s: typeof m.state): number[] => [s.theta[0], s.theta[1], s.target.x, s.target.y];
    numbers(again.state).forEach((v, i) => {
      expect(v).toBeCloseTo(numbers(m.state)[i] ?? Number.NaN, 8);
    });
    expect({ ...again.state, theta: null, target: null }).toEqual({ ...m.state, theta: null, target: null });
  });
});
