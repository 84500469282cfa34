// The 3RRR URL schema: serialise → parse round trips in both modes, φ choosing the forward root, and refused values with notices (the roots' numbers: threeRRRLinks.test.ts), and the view key.
import { formatNotice } from '../../../src/i18n';
import { en } from '../../../src/i18n/en';
import { describe, expect, test } from 'vitest';
import { threeRRRForward, wrapAngle } from '../../../src/core';
import { THREE_RRR_DEFAULT, ThreeRRRModel } from '../../../src/robots/threeRRR/model/ThreeRRRModel';
import { notice, type Notice } from '../../../src/model/notice';
import { parseP2View, parseThreeRRRQuery, threeRRRQuery } from '../../../src/robots/threeRRR/model/threeRRRQuery';

const DEG = Math.PI / 180;

/** The lab's own serialisation of the model (ThreeRRRLab.query). */
function queryOf(m: ThreeRRRModel): string {
  const p = m.posture;
  const s = m.state;
  return threeRRRQuery(s, p.theta, { x: p.G.x, y: p.G.y, phi: p.phi }, p.workingModes ?? s.workingModes, { roots: m.roots, chosen: m.chosenRoot });
}

/** Restores a query into a fresh model, as a page load does. */
function restore(query: string): { m: ThreeRRRModel; notices: string[] } {
  const m = new ThreeRRRModel();
  const { state, notices: refused, slotsInLinkOrder } = parseThreeRRRQuery(new URLSearchParams(query), m.state);
  const notices = refused.map((n) => formatNotice(en, n));
  m.apply(state, slotsInLinkOrder);
  return { m, notices };
}

describe('round trip', () => {
  test('forward mode with the second real root chosen and a stretched design', () => {
    const m = new ThreeRRRModel();
    m.moveElbow(0, { x: m.posture.D.x + 0.05, y: m.posture.D.y });
    const t = m.state.theta;
    m.setTheta([t[0] + 3 * DEG, t[1] - 2 * DEG, t[2]]);
    const other = m.roots.find((r) => r.real && r.slot !== m.chosenSlot);
    if (!other) throw new Error('needs two real roots');
    m.chooseRoot(other.slot);
    const { m: back, notices } = restore(queryOf(m));
    expect(notices).toEqual([]);
    expect(back.state.mode).toBe('fk');
    for (const [k, v] of Object.entries(m.state.geometry)) expect(back.state.geometry[k as keyof typeof m.state.geometry]).toBeCloseTo(v, 9);
    back.posture.theta.forEach((v, i) => { expect(wrapAngle(v - (m.posture.theta[i] ?? 0))).toBeCloseTo(0, 9); });
    const a = back.posture.pose;
    const b = m.posture.pose;
    expect(a && b).toBeTruthy();
    expect(a?.x).toBeCloseTo(b?.x ?? Number.NaN, 8);
    expect(a?.y).toBeCloseTo(b?.y ?? Number.NaN, 8);
    expect(wrapAngle((a?.phi ?? 0) - (b?.phi ?? 9))).toBeCloseTo(0, 8);
  });

  test('inverse mode with flipped working modes', () => {
    const m = new ThreeRRRModel();
    m.setMode('ik');
    m.flipWorkingMode(1);
    m.setTarget({ x: 1.02, y: 0.63, phi: 14 * DEG });
    const { m: back, notices } = restore(queryOf(m));
    expect(notices).toEqual([]);
    expect(back.state.mode).toBe('ik');
    expect(back.state.workingModes).toEqual(m.state.workingModes);
    expect(back.state.target.x).toBeCloseTo(1.02, 12);
    expect(back.state.target.phi).toBeCloseTo(14 * DEG, 12);
    back.posture.theta.forEach((v, i) => { expect(v).toBeCloseTo(m.posture.theta[i] ?? Number.NaN, 9); });
  });
});

test('in forward mode phi selects the root nearest to it', () => {
  const base = THREE_RRR_DEFAULT;
  const roots = threeRRRForward(base.geometry, base.theta).filter((r) => r.real);
  const far = roots.reduce((a, b) => (Math.abs(wrapAngle(b.phi.re - base.target.phi)) > Math.abs(wrapAngle(a.phi.re - base.target.phi)) ? b : a));
  const t = base.theta.map((v) => String(v / DEG));
  const { m, notices } = restore(`robot=3rrr&mode=fk&t1=${t[0] ?? ''}&t2=${t[1] ?? ''}&t3=${t[2] ?? ''}&phi=${String(far.phi.re / DEG + 1)}`);
  expect(notices).toEqual([]);
  expect(m.posture.pose?.phi).toBeCloseTo(far.phi.re, 9);
});

describe('refused values leave the rest and say why', () => {
  test.each([
    ['h=-1', 'h', 'h=-1'],
    ['a1=abc', 'a1', 'a1=abc'],
    ['Qx=99', 'Qx', 'Qx=99'],
    ['b3=0.01', 'b3', 'b3=0.01'],
  ] as const)('%s', (query, key, notice) => {
    const { m, notices } = restore(`robot=3rrr&${query}&a2=0.85`);
    expect(notices.join('; ')).toContain(notice);
    expect(m.state.geometry[key]).toBe(THREE_RRR_DEFAULT.geometry[key]);
    expect(m.state.geometry.a2).toBe(0.85);
  });

  test.each([
    ['mode=xy', 'mode=xy'],
    ['wm=+-', 'wm=+-'],
    ['wm=+x+', 'wm=+x+'],
    ['t1=1000', 't1=1000'],
    ['phi=NaN', 'phi=NaN'],
  ])('%s', (query, notice) => {
    const { m, notices } = restore(`robot=3rrr&${query}`);
    expect(notices.join('; ')).toContain(notice);
    expect(m.state.mode).toBe('fk');
    expect(m.posture.closed).toBe(true);
  });

  test('the other mode\'s input, used when the mode\'s own is absent, is refused when it cannot close', () => {
    // Forward mode from a pose alone (no angles): it must be reachable, or the previous posture stays.
    const fk = restore('robot=3rrr&mode=fk&x=30&y=30&phi=0');
    expect(fk.notices.join('; ')).toContain('outside the workspace');
    expect(fk.m.posture.closed).toBe(true);
    // Inverse mode from angles alone: they must have a real assembly.
    const ik = restore('robot=3rrr&mode=ik&t1=180&t2=0&t3=-90');
    expect(ik.notices.join('; ')).toContain('no real posture');
    expect(ik.m.posture.closed).toBe(true);
  });
});

describe('a link restores a broken robot as it was drawn', () => {
  test('inverse mode outside the workspace: the pose is taken, drawn broken, with the link\'s angles', () => {
    const { m, notices } = restore('robot=3rrr&mode=ik&x=30&y=30&phi=0&t1=10&t2=20&t3=30');
    expect(notices).toEqual([]);
    expect(m.state.target).toEqual({ x: 30, y: 30, phi: 0 });
    expect(m.posture.closed).toBe(false);
    expect(Number.isFinite(m.posture.theta[0] + m.posture.theta[1] + m.posture.theta[2])).toBe(true);
  });

  test('forward angles with no real assembly: taken, the chosen root complex, drawn from its real parts', () => {
    const { m, notices } = restore('robot=3rrr&mode=fk&t1=180&t2=0&t3=-90');
    expect(notices).toEqual([]);
    expect(m.state.theta[0]).toBeCloseTo(Math.PI, 12);
    expect(m.roots.length).toBe(6);
    expect(m.roots.every((r) => !r.real)).toBe(true);
    expect(m.posture.closed).toBe(false);
  });

  test('every state the lab writes loads back without a notice, broken ones included', () => {
    // A complex chosen root, as after a drag across a singularity; its link loads back the same broken drawing.
    const { m } = restore('robot=3rrr&mode=fk&t1=180&t2=0&t3=-90');
    expect(m.chosenRoot?.real).toBe(false);
    const { m: back, notices } = restore(queryOf(m));
    expect(notices).toEqual([]);
    expect(back.chosenRoot?.real).toBe(false);
    expect(back.posture.G.x).toBeCloseTo(m.posture.G.x, 6);
    expect(back.posture.G.y).toBeCloseTo(m.posture.G.y, 6);
  });
});

describe('notices name only the values the link gave', () => {
  test('a refused pose without phi says x and y only, not an empty "phi="', () => {
    const { notices } = restore('robot=3rrr&mode=fk&x=30&y=30');
    const text = notices.join('; ');
    expect(text).toContain('x=30, y=30');
    expect(text).not.toContain('phi=');
  });

  test('refused angles list the ones given', () => {
    const { notices } = restore('robot=3rrr&mode=ik&t1=180&t3=-90');
    const text = notices.join('; ');
    expect(text).toContain('t1=180, t3=-90');
    expect(text).not.toContain('t2=');
  });
});

describe('view: p2’s view in forward mode (issue 11)', () => {
  test.each([
    ['view=slice', 'slice'],
    ['view=complex', 'complex'],
    ['', undefined],
  ] as const)('%s reads as %s with no notice', (query, view) => {
    const notices: Notice[] = [];
    expect(parseP2View(new URLSearchParams(query), notices)).toBe(view);
    expect(notices).toEqual([]);
  });

  test.each(['plane', 'SLICE', ''])('view=%s is refused with a notice naming the choices', (raw) => {
    const notices: Notice[] = [];
    expect(parseP2View(new URLSearchParams({ view: raw }), notices)).toBeUndefined();
    expect(notices).toEqual([notice('noticeChoice', { key: 'view', raw, choices: 'complex, slice' })]);
  });
});
