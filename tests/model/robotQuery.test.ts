// The one query mechanism on its own: every notice kind and their order, the mode rule, the rounding, and a third robot declared here alone round-tripping through it.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import type { Pose, Sign } from '../../src/core';
import type { KinematicsMode } from '../../src/model/labTypes';
import { LENGTH_RANGE, OFFSET_RANGE, POSITION_RANGE } from '../../src/model/limits';
import { notice, type Notice } from '../../src/model/notice';
import { keyNotices, PAGE_KEYS } from '../../src/model/queryKeys';
import { buildQuery, degrees, formatQueryNumber, radians, type Parsed } from '../../src/model/queryValues';
import {
  FK_ANGLE,
  IK_ANGLE,
  IK_POSITION,
  LENGTH,
  OFFSET,
  readRobotQuery,
  robotQueryKeys,
  writeRobotQuery,
  type GeometryOf,
  type PostureRule,
  type RobotQuerySchema,
} from '../../src/model/robotQuery';

const DEG = Math.PI / 180;

/** Equal up to a link's rounding (1e-10 relative), with room for a degree ↔ radian round trip. */
function expectNear(actual: number | undefined, expected: number): void {
  expect(Math.abs((actual ?? Number.NaN) - expected)).toBeLessThanOrEqual(1e-9 * Math.max(1, Math.abs(expected)));
}

/** A one-digit value of a robot's own format, 1 to 6. */
const parseDigit = (key: string, raw: string): Parsed<number> =>
  /^[1-6]$/.test(raw) ? { ok: true, value: Number(raw) } : { ok: false, notice: notice('noticeRootOrder', { key, raw }) };

/** A schema with a key of every kind, to probe the mechanism. */
const PROBE = {
  robot: 'probe',
  geometry: { L: LENGTH, o: OFFSET },
  posture: {
    a: FK_ANGLE,
    p: { ...IK_POSITION, derivedIn: 'fk' },
    q: IK_ANGLE,
    w: { kind: 'angle', range: { min: -3600, max: 3600 }, optional: true },
    s: { signs: 1 },
    ss: { signs: 3 },
    n: { parse: parseDigit, optional: true },
  },
} as const satisfies RobotQuerySchema;

type ProbeState = {
  mode: KinematicsMode;
  geometry: GeometryOf<typeof PROBE>;
  a: number;
  p: number;
  q: number;
  s: Sign;
  ss: readonly Sign[];
  /** What the rule was asked, in order: "fk.close(own)", "ik.keep", … */
  calls: string[];
};
const PROBE_BASE: ProbeState = { mode: 'fk', geometry: { L: 1, o: 0 }, a: 0, p: 0, q: 0, s: 1, ss: [1, 1, 1], calls: [] };

/** Closes from a non-negative `a` (fk) or `p` (ik); keeps where `keeps` says. */
function probeRule(keeps: { fk: boolean; ik: boolean }): PostureRule<typeof PROBE, ProbeState> {
  return (v, state) => {
    state.calls = [];
    if (v.s) state.s = v.s[0];
    if (v.ss) state.ss = v.ss;
    const a = v.a ?? state.a;
    const p = v.p ?? state.p;
    const close = (mode: KinematicsMode, own: boolean, ok: boolean, apply: () => void): boolean => {
      state.calls.push(`${mode}.close(${String(own)})`);
      if (ok) apply();
      return ok;
    };
    return {
      fk: {
        close: (own) => close('fk', own, a >= 0, () => (state.a = a)),
        ...(keeps.fk ? { keep: () => state.calls.push('fk.keep') } : {}),
      },
      ik: {
        close: (own) => close('ik', own, p >= 0, () => (state.p = p)),
        ...(keeps.ik ? { keep: () => state.calls.push('ik.keep') } : {}),
      },
    };
  };
}

function probe(query: string, base: Partial<ProbeState> = {}, keeps = { fk: true, ik: true }): { state: ProbeState; notices: Notice[] } {
  return readRobotQuery(PROBE, new URLSearchParams(query), { ...PROBE_BASE, ...base }, probeRule(keeps));
}

describe('every notice kind, with the key, the raw value and the range and unit', () => {
  test.each([
    ['L=abc', notice('noticeNotNumber', { key: 'L', raw: 'abc' })],
    ['L=0.01', notice('noticeOutOfRange', { key: 'L', raw: '0.01', min: String(LENGTH_RANGE.min), max: String(LENGTH_RANGE.max), unit: '' })],
    ['o=-11', notice('noticeOutOfRange', { key: 'o', raw: '-11', min: String(OFFSET_RANGE.min), max: String(OFFSET_RANGE.max), unit: '' })],
    ['mode=both', notice('noticeChoice', { key: 'mode', raw: 'both', choices: 'fk, ik' })],
    ['s=x', notice('noticeSign', { key: 's', raw: 'x' })],
    ['ss=+-', notice('noticeSigns', { key: 'ss', raw: '+-', count: '3', example: '+-+' })],
    ['a=361', notice('noticeOutOfRange', { key: 'a', raw: '361', min: '-360', max: '360', unit: '°' })],
    ['mode=ik&p=50.5', notice('noticeOutOfRange', { key: 'p', raw: '50.5', min: String(POSITION_RANGE.min), max: String(POSITION_RANGE.max), unit: '' })],
    ['w=3601', notice('noticeOutOfRange', { key: 'w', raw: '3601', min: '-3600', max: '3600', unit: '°' })],
    ['q=0x1', notice('noticeNotNumber', { key: 'q', raw: '0x1' })],
    ['n=7', notice('noticeRootOrder', { key: 'n', raw: '7' })],
  ])('%s', (query, expected) => {
    const { state, notices } = probe(query);
    expect(notices).toEqual([expected]);
    // The refused value leaves the base's, and so does every other.
    expect({ ...state, mode: PROBE_BASE.mode }).toEqual(PROBE_BASE);
  });

  test('a mode input that cannot close and is not kept: noticeNoRealPosture (fk), noticeOutsideWorkspace (ik), with the values given', () => {
    const fk = probe('mode=fk&a=-10', {}, { fk: false, ik: false });
    expect(fk.notices).toEqual([notice('noticeNoRealPosture', { angles: 'a=-10' })]);
    const ik = probe('mode=ik&q=5&p=-1', {}, { fk: false, ik: false });
    expect(ik.notices).toEqual([notice('noticeOutsideWorkspace', { position: 'p=-1, q=5' })]);
    // Refused values are named too: they are what the link gave.
    const refused = probe('mode=ik&p=abc&q=5', { p: -1 }, { fk: false, ik: false });
    expect(refused.notices).toEqual([notice('noticeNotNumber', { key: 'p', raw: 'abc' }), notice('noticeOutsideWorkspace', { position: 'p=abc, q=5' })]);
  });
});

test('notices come in one order, whatever the link\'s: design, mode, signs, numbers, the robot\'s own values, the posture', () => {
  const bad = ['n=9', 'ss=++', 's=--', 'w=1e9', 'q=abc', 'p=99', 'a=400', 'mode=xx', 'o=11', 'L=0'];
  const expected = ['L', 'o', 'mode', 's', 'ss', 'a', 'p', 'q', 'w', 'n'];
  fc.assert(
    fc.property(fc.shuffledSubarray(bad, { minLength: bad.length }), (entries) => {
      // Base mode ik: in fk, a link with `a` would not read `p`.
      const { notices } = probe(entries.join('&'), { mode: 'ik' });
      expect(notices.map((n) => n.values.key)).toEqual(expected);
    }),
    { numRuns: 50, seed: 21 },
  );
  // The posture's notice comes last, after every refused value.
  const { notices } = probe(`${bad.filter((e) => !e.startsWith('p=')).join('&')}&p=-2`, { mode: 'ik' }, { fk: false, ik: false });
  expect(notices.slice(-2)).toEqual([notice('noticeRootOrder', { key: 'n', raw: '9' }), notice('noticeOutsideWorkspace', { position: 'p=-2, q=abc' })]);
});

describe('the mode\'s own input wins; the other is used only when the mode\'s own is absent', () => {
  test.each([
    ['fk: its own input closes', 'mode=fk&a=10&p=3', ['fk.close(true)'], 0, 0],
    ['fk: its own input that cannot close is kept', 'mode=fk&a=-10&p=3', ['fk.close(true)', 'fk.keep'], 0, 0],
    ['fk: without its own input, the other closes as a fallback', 'mode=fk&q=10', ['ik.close(false)'], 0, 0],
    ['fk: a fallback that cannot close is refused, never kept', 'mode=fk&q=10', ['ik.close(false)'], 1, -1],
    ['fk: a refused own input is no input', 'mode=fk&a=abc&q=10', ['ik.close(false)'], 1, 0],
    ['ik: its own input closes', 'mode=ik&p=2&a=-5', ['ik.close(true)'], 0, 0],
    ['ik: its own input that cannot close is kept', 'mode=ik&p=-2&a=5', ['ik.close(true)', 'ik.keep'], 0, 0],
    ['ik: without its own input, the other closes as a fallback', 'mode=ik&a=5', ['fk.close(false)'], 0, 0],
    ['ik: a fallback that cannot close is refused, never kept', 'mode=ik&a=-5', ['fk.close(false)'], 1, 0],
    ['neither input: the posture is not touched', 'mode=ik&L=2&s=-', [], 0, 0],
  ] as const)('%s', (_name, query, calls, noticeCount, baseP) => {
    const { state, notices } = probe(query, { p: baseP });
    expect(state.calls).toEqual(calls);
    expect(notices).toHaveLength(noticeCount);
  });

  test('a key derived in a mode is not read there when the link gives that mode\'s input, even a refused one', () => {
    expect(probe('mode=fk&a=10&p=99').notices).toEqual([]);
    expect(probe('mode=fk&a=abc&p=99').notices.map((n) => n.values.key)).toEqual(['a']);
    // Without the mode's input, or in the other mode, it is read (and checked).
    expect(probe('mode=fk&p=99').notices.map((n) => n.values.key)).toEqual(['p']);
    expect(probe('mode=ik&a=10&p=99').notices.map((n) => n.values.key)).toEqual(['p']);
  });
});

describe('writing: robot, mode, the design, then the posture keys in declared order, rounded', () => {
  const geometry = { o: -0, L: 0.1 + 0.2 };
  const posture = { ss: [1, -1, 1] as const, n: undefined, q: 45 * DEG, p: 1 / 3, s: [-1] as const, a: radians(30), w: 1e3 * DEG };

  test('angles in degrees, the shortest decimal that keeps 10 digits, -0 as 0, signs as + and -, undefined left out', () => {
    expect(writeRobotQuery(PROBE, 'ik', geometry, posture)).toEqual([
      ['robot', 'probe'],
      ['mode', 'ik'],
      ['L', '0.3'],
      ['o', '0'],
      ['a', '30'],
      ['p', '0.3333333333'],
      ['q', '45'],
      ['w', '1000'],
      ['s', '-'],
      ['ss', '+-+'],
    ]);
    expect(buildQuery(writeRobotQuery(PROBE, 'fk', geometry, { ...posture, n: '4' }))).toBe(
      'robot=probe&mode=fk&L=0.3&o=0&a=30&p=0.3333333333&q=45&w=1000&s=-&ss=+-+&n=4',
    );
  });

  test('a written number reads back within 1e-10 relative, in its unit (property)', () => {
    const value = fc.double({ min: -1e3, max: 1e3, noNaN: true });
    fc.assert(
      fc.property(value, value, (p, angle) => {
        const entries = new Map(writeRobotQuery(PROBE, 'fk', { L: 1, o: 0 }, { ...posture, p, a: angle }));
        for (const [text, v] of [[entries.get('p'), p], [entries.get('a'), degrees(angle)]] as const) {
          expect(Math.abs(Number(text) - v)).toBeLessThanOrEqual(1e-10 * Math.max(1, Math.abs(v)));
          expect(text).toBe(formatQueryNumber(v));
        }
      }),
      { numRuns: 300, seed: 21 },
    );
  });
});

test('write → read gives back every value the rule takes (property)', () => {
  const within = (r: { min: number; max: number }) => fc.double({ min: r.min, max: r.max, noNaN: true });
  const sign = fc.constantFrom<Sign>(1, -1);
  fc.assert(
    fc.property(
      fc.record({
        mode: fc.constantFrom<KinematicsMode>('fk', 'ik'),
        L: within(LENGTH_RANGE),
        o: within(OFFSET_RANGE),
        a: fc.double({ min: 0, max: 360, noNaN: true }),
        p: fc.double({ min: 0, max: POSITION_RANGE.max, noNaN: true }),
        s: sign,
        ss: fc.tuple(sign, sign, sign),
      }),
      ({ mode, L, o, a, p, s, ss }) => {
        const query = buildQuery(writeRobotQuery(PROBE, mode, { L, o }, { a: a * DEG, p, q: 0, s: [s], ss }));
        const { state, notices } = probe(query, { mode: mode === 'fk' ? 'ik' : 'fk' });
        expect(notices).toEqual([]);
        expect(state.mode).toBe(mode);
        expectNear(state.geometry.L, L);
        expectNear(state.geometry.o, o);
        expect(state.s).toBe(s);
        expect(state.ss).toEqual(ss);
        // The mode's own input is the one taken.
        if (mode === 'fk') expectNear(state.a, a * DEG);
        else expectNear(state.p, p);
      },
    ),
    { numRuns: 300, seed: 21 },
  );
});

// A third robot, declared here alone: the 3-RPR (issue 22) with a stand-in for its kinematics. Nothing of the five-bar
// or the 3RRR is copied; the mechanism is all it needs.
const LENGTH_INPUT = { kind: 'length', input: 'fk' } as const;
const DRAWN_POSITION = { ...IK_POSITION, derivedIn: 'fk' } as const;
const THREE_RPR_QUERY = {
  robot: '3rpr',
  geometry: { A2x: OFFSET, A3x: OFFSET, A3y: OFFSET, d1: LENGTH, d2: LENGTH, d3: LENGTH, rmin: LENGTH, rmax: LENGTH },
  posture: { r1: LENGTH_INPUT, r2: LENGTH_INPUT, r3: LENGTH_INPUT, x: DRAWN_POSITION, y: DRAWN_POSITION, phi: IK_ANGLE, root: { parse: parseDigit, optional: true } },
} as const satisfies RobotQuerySchema;
type Triple = readonly [number, number, number];
type ThreeRPRState = { mode: KinematicsMode; geometry: GeometryOf<typeof THREE_RPR_QUERY>; r: Triple; pose: Pose; root: number };

/** The legs' lengths to the platform at `pose`: B1 at (x, y), B2 at d1 along φ, B3 at (d2, d3) in the platform frame. */
function legs(g: ThreeRPRState['geometry'], { x, y, phi }: Pose): Triple {
  const [c, s] = [Math.cos(phi), Math.sin(phi)];
  const ends = [[x, y, 0, 0], [x + g.d1 * c, y + g.d1 * s, g.A2x, 0], [x + g.d2 * c - g.d3 * s, y + g.d2 * s + g.d3 * c, g.A3x, g.A3y]] as const;
  const [r1, r2, r3] = ends.map(([bx, by, ax, ay]) => Math.hypot(bx - ax, by - ay));
  return [r1 ?? 0, r2 ?? 0, r3 ?? 0];
}
const threeRPRPosture: PostureRule<typeof THREE_RPR_QUERY, ThreeRPRState> = (v, state) => {
  const fits = (r: Triple): boolean => r.every((l) => l >= state.geometry.rmin && l <= state.geometry.rmax);
  const r: Triple = [v.r1 ?? state.r[0], v.r2 ?? state.r[1], v.r3 ?? state.r[2]];
  const pose = { x: v.x ?? state.pose.x, y: v.y ?? state.pose.y, phi: v.phi ?? state.pose.phi };
  const set = (patch: Partial<ThreeRPRState>): true => {
    Object.assign(state, patch);
    return true;
  };
  const reach = (): Triple => legs(state.geometry, pose);
  return {
    // A stand-in for the forward problem: legs the actuators reach are taken, and `root` names the root shown.
    fk: { close: () => fits(r) && set({ r, root: v.root ?? state.root }) },
    ik: { close: () => fits(reach()) && set({ r: reach(), pose }), keep: () => set({ pose }) },
  };
};
const readThreeRPR = (query: string, base: ThreeRPRState) => readRobotQuery(THREE_RPR_QUERY, new URLSearchParams(query), base, threeRPRPosture);
const writeThreeRPR = (s: ThreeRPRState): string =>
  buildQuery(writeRobotQuery(THREE_RPR_QUERY, s.mode, s.geometry, { r1: s.r[0], r2: s.r[1], r3: s.r[2], ...s.pose, root: s.mode === 'fk' ? String(s.root) : undefined }));

describe('a third robot declared in a few lines goes through the same mechanism', () => {
  const BASE: ThreeRPRState = {
    mode: 'fk',
    geometry: { A2x: 4, A3x: 2, A3y: 3.5, d1: 1.5, d2: 0.75, d3: 1.2, rmin: 0.5, rmax: 6 },
    r: [2, 2.5, 2],
    pose: { x: 1.5, y: 1.2, phi: 0 },
    root: 1,
  };
  const within = (r: { min: number; max: number }) => fc.double({ min: r.min, max: r.max, noNaN: true });
  const state = fc
    .record({
      mode: fc.constantFrom<KinematicsMode>('fk', 'ik'),
      geometry: fc.record({
        A2x: within(OFFSET_RANGE),
        A3x: within(OFFSET_RANGE),
        A3y: within(OFFSET_RANGE),
        d1: within(LENGTH_RANGE),
        d2: within(LENGTH_RANGE),
        d3: within(LENGTH_RANGE),
        rmin: fc.double({ min: 0.05, max: 1, noNaN: true }),
        rmax: fc.double({ min: 5, max: 10, noNaN: true }),
      }),
      r: fc.tuple(within({ min: 1, max: 5 }), within({ min: 1, max: 5 }), within({ min: 1, max: 5 })),
      pose: fc.record({ x: within(POSITION_RANGE), y: within(POSITION_RANGE), phi: fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }) }),
      root: fc.integer({ min: 1, max: 6 }),
    })
    .map((s): ThreeRPRState => s);

  test('its keys, in link order', () => {
    expect(robotQueryKeys(THREE_RPR_QUERY)).toEqual(['mode', 'A2x', 'A3x', 'A3y', 'd1', 'd2', 'd3', 'rmin', 'rmax', 'r1', 'r2', 'r3', 'x', 'y', 'phi', 'root', 'dex', 'load', 'path', 'at']);
  });

  test('write → read: no notice, the mode\'s input and the design as written (property)', () => {
    fc.assert(
      fc.property(state, (s) => {
        const link = writeThreeRPR(s);
        const { state: back, notices } = readThreeRPR(link, BASE);
        expect(notices).toEqual([]);
        expect(keyNotices(new URLSearchParams(link), '3rpr', robotQueryKeys(THREE_RPR_QUERY), PAGE_KEYS)).toEqual([]);
        expect(back.mode).toBe(s.mode);
        for (const [k, v] of Object.entries(s.geometry)) expectNear(back.geometry[k as keyof ThreeRPRState['geometry']], v);
        if (s.mode === 'fk') {
          back.r.forEach((l, i) => {
            expectNear(l, s.r[i] ?? Number.NaN);
          });
          expect(back.root).toBe(s.root);
        } else {
          expectNear(back.pose.x, s.pose.x);
          expectNear(back.pose.y, s.pose.y);
          expectNear(back.pose.phi, s.pose.phi);
        }
        // What it writes of the state it read loads without a notice too.
        expect(readThreeRPR(writeThreeRPR(back), BASE).notices).toEqual([]);
      }),
      { numRuns: 300, seed: 22 },
    );
  });

  test('its refusals are the others\' notices, in the same order', () => {
    const { state: back, notices } = readThreeRPR('root=9&r2=11&d1=0&mode=fk', BASE);
    expect(notices).toEqual([
      notice('noticeOutOfRange', { key: 'd1', raw: '0', min: String(LENGTH_RANGE.min), max: String(LENGTH_RANGE.max), unit: '' }),
      notice('noticeOutOfRange', { key: 'r2', raw: '11', min: String(LENGTH_RANGE.min), max: String(LENGTH_RANGE.max), unit: '' }),
      notice('noticeRootOrder', { key: 'root', raw: '9' }),
    ]);
    expect(back).toEqual(BASE);
    // Legs the actuators cannot reach: no real posture, the previous one stays.
    expect(readThreeRPR('mode=fk&r1=0.1&r3=2', BASE).notices).toEqual([notice('noticeNoRealPosture', { angles: 'r1=0.1, r3=2' })]);
    // A pose out of reach in inverse mode is kept, drawn broken, as the others do.
    const far = readThreeRPR('mode=ik&x=40&y=40&phi=10', BASE);
    expect(far.notices).toEqual([]);
    expect(far.state.pose.x).toBe(40);
    expect(far.state.pose.phi).toBeCloseTo(10 * DEG, 12);
    expect(far.state.r).toEqual(BASE.r);
    // A five-bar key is not one of its keys.
    expect(keyNotices(new URLSearchParams('robot=3rpr&L1=1'), '3rpr', robotQueryKeys(THREE_RPR_QUERY), PAGE_KEYS)).toEqual([
      notice('noticeUnknownKey', { key: 'L1', robot: '3rpr' }),
    ]);
  });
});
