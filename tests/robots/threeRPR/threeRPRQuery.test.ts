// The 3-RPR URL schema: write → read round trips in both modes (φ choosing the assembly), refused values with notices that keep the state, and the view key.
import { describe, expect, test } from 'vitest';
import { threeRPRForward, wrapAngle } from '../../../src/core';
import { formatNotice } from '../../../src/i18n';
import { en } from '../../../src/i18n/en';
import type { Notice } from '../../../src/model/notice';
import { ThreeRPRModel } from '../../../src/robots/threeRPR/model/ThreeRPRModel';
import { parseThreeRPRQuery, threeRPRQuery, THREE_RPR_KEYS } from '../../../src/robots/threeRPR/model/threeRPRQuery';
import { parseP2View } from '../../../src/model/p2View';

const DEG = Math.PI / 180;

const queryOf = (m: ThreeRPRModel): string => {
  const p = m.posture;
  return threeRPRQuery(m.state, p.rho, { x: p.B1.x, y: p.B1.y, phi: p.phi });
};

function restore(query: string, into = new ThreeRPRModel()): { m: ThreeRPRModel; notices: string[] } {
  const { state, notices } = parseThreeRPRQuery(new URLSearchParams(query), into.state);
  into.apply(state);
  return { m: into, notices: notices.map((n) => formatNotice(en, n)) };
}

describe('round trip', () => {
  test('forward mode, on another real assembly, after a stretched design', () => {
    const m = new ThreeRPRModel();
    m.moveB3({ x: m.posture.B3.x + 0.02, y: m.posture.B3.y + 0.03 });
    m.setLeg(1, m.state.rho[1] + 0.05);
    const other = m.roots.find((r) => r.real && r.slot !== m.chosenSlot);
    if (!other) throw new Error('needs two real roots');
    m.chooseRoot(other.slot);
    const q = queryOf(m);
    expect(q.startsWith('robot=3rpr&mode=fk&A2x=')).toBe(true);
    const { m: back, notices } = restore(q);
    expect(notices).toEqual([]);
    for (const [k, v] of Object.entries(m.state.geometry)) expect(back.state.geometry[k as keyof typeof m.state.geometry]).toBeCloseTo(v, 9);
    back.state.rho.forEach((r, i) => { expect(r).toBeCloseTo(m.state.rho[i] ?? NaN, 9); });
    const a = back.posture.pose, b = m.posture.pose;
    if (!a || !b) throw new Error('open');
    expect(a.x).toBeCloseTo(b.x, 8);
    expect(a.y).toBeCloseTo(b.y, 8);
    expect(wrapAngle(a.phi - b.phi)).toBeCloseTo(0, 8);
  });

  test('inverse mode', () => {
    const m = new ThreeRPRModel();
    m.setMode('ik');
    m.setTarget({ x: 1.47, y: 0.22, phi: 73 * DEG });
    const q = queryOf(m);
    expect(q).toContain('mode=ik');
    expect(q).toContain('phi=73');
    const { m: back, notices } = restore(q);
    expect(notices).toEqual([]);
    expect(back.state.mode).toBe('ik');
    expect(back.state.target.x).toBeCloseTo(1.47, 12);
    expect(back.state.target.phi).toBeCloseTo(73 * DEG, 12);
    expect(back.posture.closed).toBe(true);
  });

  test('φ picks the forward root nearest it', () => {
    const m = new ThreeRPRModel();
    const { rho, geometry } = m.state;
    const real = threeRPRForward(geometry, rho).filter((r) => r.real);
    expect(real.length).toBeGreaterThan(1);
    for (const root of real) {
      const { m: back } = restore(`r1=${rho[0]}&r2=${rho[1]}&r3=${rho[2]}&phi=${(root.pose.phi / DEG).toFixed(6)}`);
      expect(wrapAngle((back.posture.pose?.phi ?? 99) - root.pose.phi)).toBeCloseTo(0, 6);
    }
  });

  test('the keys the lab reads', () => {
    for (const key of ['mode', 'A2x', 'A3x', 'A3y', 'd1', 'd2', 'd3', 'rmin', 'rmax', 'r1', 'r2', 'r3', 'x', 'y', 'phi', 'view']) expect(THREE_RPR_KEYS).toContain(key);
  });
});

describe('refused values keep the state and say why', () => {
  const cases: [string, string, RegExp][] = [
    ['not a number', 'd1=abc', /^d1=abc is not a number$/],
    ['a length out of range', 'd2=0.01', /^d2=0.01 is outside 0.05…10$/],
    ['no triangle', 'd1=3', /^d1=3 is outside 0.2…1.6$/],
    ['rmin above rmax', 'rmin=3', /^rmin=3 is outside 0…2$/],
    ['a leg past its stroke', 'r1=2.5', /^r1=2.5 is outside 0.2…2$/],
    ['a leg below its stroke', 'r3=0.1', /^r3=0.1 is outside 0.2…2$/],
    ['a bad mode', 'mode=xx', /^mode=xx must be one of: fk, ik$/],
  ];
  test.each(cases)('%s', (_, query, message) => {
    const m = new ThreeRPRModel();
    const before = m.state;
    const { m: back, notices } = restore(query, m);
    expect(notices).toHaveLength(1);
    expect(notices[0]).toMatch(message);
    expect(back.state.geometry).toEqual(before.geometry);
    back.state.rho.forEach((r, i) => { expect(r).toBeCloseTo(before.rho[i] ?? NaN, 12); });
    expect(back.posture.closed).toBe(true);
  });

  test('an inverse pose outside the stroke is kept, drawn broken, with no notice (as after a drag)', () => {
    const { m, notices } = restore('mode=ik&x=6&y=6&phi=0');
    expect(notices).toEqual([]);
    expect(m.posture.closed).toBe(false);
    expect(m.state.target.x).toBe(6);
  });

  test('forward lengths as the fallback of inverse mode must close', () => {
    const m = new ThreeRPRModel();
    m.setMode('ik');
    const { notices } = restore('mode=ik&r1=0.2&r2=2&r3=0.2', m);
    expect(notices.some((n) => n.includes('give no real posture'))).toBe(true);
  });

  test('the view key', () => {
    const notices: Notice[] = [];
    expect(parseP2View(new URLSearchParams('view=slice'), notices)).toBe('slice');
    expect(parseP2View(new URLSearchParams('view=x'), notices)).toBeUndefined();
    expect(notices).toHaveLength(1);
  });
});

describe('the roots in a link (roots, phiIm)', () => {
  const linkOf = (m: ThreeRPRModel): string => {
    const p = m.posture;
    return threeRPRQuery(m.state, p.rho, { x: p.B1.x, y: p.B1.y, phi: p.phi }, { roots: m.roots, chosen: m.chosenRoot });
  };
  const numbering = (m: ThreeRPRModel): [number, number][] => m.roots.map((r) => [r.slot, Math.round(r.phi.re * 1e6) / 1e6]);

  test('a link rebuilds the numbering the lab had after legs moved, and the same chosen root', () => {
    const m = new ThreeRPRModel();
    // Long moves renumber nothing in the lab, but a fresh numbering of the end state would differ from the lab's.
    for (let k = 0; k < 20; k++) m.setLeg(0, m.state.rho[0] - 0.03);
    for (let k = 0; k < 20; k++) m.setLeg(2, m.state.rho[2] + 0.03);
    const link = new URLSearchParams(linkOf(m));
    expect(link.get('roots')).toMatch(/^[1-6]{6}$/);
    const { state, notices, slotsInLinkOrder } = parseThreeRPRQuery(link, new ThreeRPRModel().state);
    expect(notices).toEqual([]);
    const back = new ThreeRPRModel();
    back.apply(state, slotsInLinkOrder);
    expect(back.chosenSlot).toBe(m.chosenSlot);
    expect(numbering(back)).toEqual(numbering(m));
    // Without the key the roots are numbered afresh, the chosen one still the one nearest φ.
    link.delete('roots');
    const fresh = parseThreeRPRQuery(link, new ThreeRPRModel().state);
    expect(fresh.slotsInLinkOrder).toBeNull();
    const renumbered = new ThreeRPRModel();
    renumbered.apply(fresh.state, fresh.slotsInLinkOrder);
    expect(numbering(renumbered)).not.toEqual(numbering(m));
  });

  test('a typed ρ (a query of leg lengths alone, as the Values sheet sends) is followed as a drag: no root renumbered, past a merge of two roots too', () => {
    // The default's ρ1 from 1.513 to 1.6 takes two real roots into a complex pair; the shown root 4 (φ ≈ 70°) stays real.
    const typed = new ThreeRPRModel();
    const dragged = new ThreeRPRModel();
    const before = numbering(typed);
    for (const value of [1.55, 1.6]) {
      const read = parseThreeRPRQuery(new URLSearchParams([['r1', String(value)]]), typed.state);
      expect(read.notices).toEqual([]);
      expect(read.followJoints).toBe(true);
      typed.apply(read.state, read.slotsInLinkOrder, read.followJoints);
      dragged.setLeg(0, value);
    }
    expect(typed.state.rho).toEqual(dragged.state.rho);
    expect(typed.chosenSlot).toBe(dragged.chosenSlot);
    expect(typed.chosenSlot).toBe(3);
    expect(numbering(typed)).toEqual(numbering(dragged));
    expect(typed.roots.filter((r) => r.real)).toHaveLength(2);
    // The shown root is the one that was shown, moved on (not the nearest of a fresh numbering).
    expect(Math.abs(wrapAngle((typed.chosenRoot?.phi.re ?? NaN) - (before[3]?.[1] ?? NaN)))).toBeLessThan(2 * (Math.PI / 180));
    // A fresh numbering of the same lengths differs: this is what a typed value used to do.
    const fresh = new ThreeRPRModel();
    fresh.apply(typed.state);
    expect(numbering(fresh)).not.toEqual(numbering(typed));
  });

  test('a query that names more than leg lengths (a link, a mode, a design key) is not followed', () => {
    const m = new ThreeRPRModel();
    for (const q of ['r1=1.6&phi=28.6', 'r1=1.6&roots=123456', 'd1=0.9', 'mode=ik', 'robot=3rpr&r1=1.6']) {
      expect(parseThreeRPRQuery(new URLSearchParams(q), m.state).followJoints, q).toBe(false);
    }
    m.setMode('ik');
    expect(parseThreeRPRQuery(new URLSearchParams('r1=1.6'), m.state).followJoints).toBe(false);
  });

  test('phiIm picks a complex root, and the link says it', () => {
    const m = new ThreeRPRModel();
    const complex = m.roots.find((r) => !r.real);
    if (!complex) throw new Error('the default has complex roots');
    m.chooseRoot(complex.slot);
    const link = new URLSearchParams(linkOf(m));
    expect(Number(link.get('phiIm'))).toBeCloseTo((complex.phi.im * 180) / Math.PI, 6);
    const { state, slotsInLinkOrder } = parseThreeRPRQuery(link, new ThreeRPRModel().state);
    const back = new ThreeRPRModel();
    back.apply(state, slotsInLinkOrder);
    expect(back.chosenRoot?.real).toBe(false);
    expect(back.chosenRoot?.phi.im).toBeCloseTo(complex.phi.im, 8);
    expect(back.chosenSlot).toBe(complex.slot);
  });

  test('a bad roots value gets a notice and numbers afresh; inverse mode writes neither key', () => {
    const m = new ThreeRPRModel();
    const link = new URLSearchParams(linkOf(m));
    link.set('roots', '112345');
    const { notices, slotsInLinkOrder } = parseThreeRPRQuery(link, new ThreeRPRModel().state);
    expect(notices.map((n) => formatNotice(en, n)).join(' ')).toMatch(/roots=112345/);
    expect(slotsInLinkOrder).toBeNull();
    m.setMode('ik');
    const ik = new URLSearchParams(linkOf(m));
    expect(ik.has('roots')).toBe(false);
    expect(ik.has('phiIm')).toBe(false);
  });
});
