// A 3RRR link brings back the root on screen (issue 10 §2): the same number, φ with its imaginary part, every root's number and the drawing.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { threeRRRInverseBranch, wrapAngle, type Complex, type Vec2 } from '../../../src/core';
import { formatNotice } from '../../../src/i18n';
import { en } from '../../../src/i18n/en';
import { ThreeRRRModel } from '../../../src/robots/threeRRR/model/ThreeRRRModel';
import { parseThreeRRRQuery, threeRRRQuery } from '../../../src/robots/threeRRR/model/threeRRRQuery';
import { THREE_RRR_PRESETS } from '../../../src/robots/threeRRR/model/threeRRRPresets';
import { linkOrder, parseRootOrder, rootOrderKey } from '../../../src/model/rootOrder';
import { phiDistance } from '../../../src/model/legsTriangleRoots';

const DEG = Math.PI / 180;

/** The lab's own link of the model (ThreeRRRLab.query). */
function queryOf(m: ThreeRRRModel): string {
  const p = m.posture;
  const s = m.state;
  return threeRRRQuery(s, p.theta, { x: p.G.x, y: p.G.y, phi: p.phi }, p.workingModes ?? s.workingModes, { roots: m.roots, chosen: m.chosenRoot });
}

/** Opens a link in a fresh lab, as a page load does (ThreeRRRLab.applyQuery). */
function open(query: string): { m: ThreeRRRModel; notices: string[] } {
  const m = new ThreeRRRModel();
  const { state, notices, slotsInLinkOrder } = parseThreeRRRQuery(new URLSearchParams(query), m.state);
  m.apply(state, slotsInLinkOrder);
  return { m, notices: notices.map((n) => formatNotice(en, n)) };
}

function fromPreset(id: string): ThreeRRRModel {
  const preset = THREE_RRR_PRESETS.find((p) => p.id === id);
  if (!preset) throw new Error(`no preset ${id}`);
  const m = new ThreeRRRModel();
  m.apply(preset.state);
  return m;
}

/**
 * A link's numbers are exact to ~1e-10 relative; near-double roots amplify that (the default design's complex pairs
 * 0.1° apart by ~1/0.002), so φ and the drawing agree to 1e-6: far below a pixel, far above a wrong root.
 */
const LINK = 1e-6;

function expectSamePhi(a: Complex | undefined, b: Complex | undefined): void {
  expect(a && b, 'both roots exist').toBeTruthy();
  if (!a || !b) return;
  expect(Math.abs(wrapAngle(a.re - b.re))).toBeLessThan(LINK);
  expect(Math.abs(a.im - b.im)).toBeLessThan(LINK);
}

const JOINTS = ['P', 'Q', 'R', 'D', 'E', 'F', 'A', 'B', 'C', 'G'] as const;

/** Same chosen number, same φ, every root in its slot, the same drawing. */
function expectSameScreen(back: ThreeRRRModel, m: ThreeRRRModel): void {
  expect(back.chosenSlot).toBe(m.chosenSlot);
  expect(back.chosenRoot?.real).toBe(m.chosenRoot?.real);
  expectSamePhi(back.chosenRoot?.phi, m.chosenRoot?.phi);
  expect(back.roots).toHaveLength(6);
  m.roots.forEach((r, slot) => {
    expectSamePhi(back.roots[slot]?.phi, r.phi);
  });
  const a = back.posture;
  const b = m.posture;
  expect(a.closed).toBe(b.closed);
  for (const j of JOINTS) {
    const p: Vec2 = a[j];
    const q: Vec2 = b[j];
    expect(Math.hypot(p.x - q.x, p.y - q.y), j).toBeLessThan(LINK);
  }
  for (let i = 0; i < 3; i++) expect(Math.hypot((a.ends[i]?.x ?? 0) - (b.ends[i]?.x ?? 9), (a.ends[i]?.y ?? 0) - (b.ends[i]?.y ?? 9))).toBeLessThan(LINK);
}

/** Turns θ1 a degree at a time until the chosen root is complex, then `past` degrees more. */
function crossSingularity(m: ThreeRRRModel, past: number): void {
  for (let k = 0; k < 200 && m.chosenRoot?.real !== false; k++) m.setTheta([m.state.theta[0] + DEG, m.state.theta[1], m.state.theta[2]]);
  expect(m.chosenRoot?.real).toBe(false);
  for (let k = 0; k < past; k++) m.setTheta([m.state.theta[0] + DEG, m.state.theta[1], m.state.theta[2]]);
}

const ROOTS = [1, 2, 3, 4, 5, 6] as const;

describe('a typed θ (a query of cranks alone, as the Values sheet sends) is followed as a drag', () => {
  const numbering = (m: ThreeRRRModel): string[] => m.roots.map((r) => `${String(r.slot)}:${r.phi.re.toFixed(6)}:${r.phi.im.toFixed(6)}`);
  test.each([-10, -20])('θ1 typed %i° away: the same numbers and the same shown root as a drag there (a fresh numbering differs)', (delta) => {
    const typed = new ThreeRRRModel();
    const dragged = new ThreeRRRModel();
    const t = typed.state.theta;
    const to: [number, number, number] = [t[0] + delta * DEG, t[1], t[2]];
    const read = parseThreeRRRQuery(new URLSearchParams([['t1', String(to[0] / DEG)]]), typed.state);
    expect(read.notices).toEqual([]);
    expect(read.followJoints).toBe(true);
    typed.apply(read.state, read.slotsInLinkOrder, read.followJoints);
    dragged.setTheta(to);
    expect(typed.chosenSlot).toBe(dragged.chosenSlot);
    expect(numbering(typed)).toEqual(numbering(dragged));
    const fresh = new ThreeRRRModel();
    fresh.apply(typed.state);
    expect(fresh.chosenSlot !== typed.chosenSlot || numbering(fresh).join() !== numbering(typed).join()).toBe(true);
  });

  test('a query that names more than cranks, or inverse mode, is read afresh', () => {
    const m = new ThreeRRRModel();
    for (const q of ['t1=10&phi=20', 't1=10&roots=123456', 'a1=0.9', 'mode=ik']) expect(parseThreeRRRQuery(new URLSearchParams(q), m.state).followJoints, q).toBe(false);
    m.setMode('ik');
    expect(parseThreeRRRQuery(new URLSearchParams('t1=10'), m.state).followJoints).toBe(false);
  });
});

describe('a link brings back the chosen root, its number and every other root\'s number', () => {
  test.each(THREE_RRR_PRESETS.flatMap((p) => ROOTS.map((k) => [p.id, k] as const)))('preset %s, root %i chosen', (id, k) => {
    const m = fromPreset(id);
    m.chooseRoot(k - 1);
    expect(m.chosenSlot).toBe(k - 1);
    const { m: back, notices } = open(queryOf(m));
    expect(notices).toEqual([]);
    expectSameScreen(back, m);
  });

  test.each(ROOTS)('after a crank crossed a singularity and renumbered the roots: root %i chosen', (k) => {
    const m = fromPreset('default');
    crossSingularity(m, 3);
    // The slots now follow the drag, not the order a fresh solve gives: without the link's order they would come back renumbered.
    const fresh = new ThreeRRRModel();
    fresh.apply(m.state);
    expect(fresh.roots.some((r, slot) => phiDistance(r.phi, m.roots[slot]?.phi ?? r.phi) > 1e-3)).toBe(true);
    m.chooseRoot(k - 1);
    const { m: back, notices } = open(queryOf(m));
    expect(notices).toEqual([]);
    expectSameScreen(back, m);
  });

  test('the root followed across the singularity itself, not tapped, comes back too', () => {
    const m = fromPreset('default');
    const slot = m.chosenSlot;
    crossSingularity(m, 3);
    expect(m.chosenSlot).toBe(slot);
    const query = queryOf(m);
    expect(new URLSearchParams(query).get('phiIm')).not.toBeNull();
    const { m: back } = open(query);
    expectSameScreen(back, m);
  });

  test.each(ROOTS)('with a root at φ = 180°, where rounding may write it as −180°: root %i chosen', (k) => {
    const m = new ThreeRRRModel();
    const g = m.state.geometry;
    const theta = threeRRRInverseBranch(g, { x: 1, y: 0.6, phi: Math.PI }, [1, 1, 1]);
    if (!theta) throw new Error('the pose with φ = 180° must be reachable');
    m.apply({ theta, rootPhi: { re: Math.PI, im: 0 } });
    expect(m.roots.some((r) => Math.abs(wrapAngle(r.phi.re - Math.PI)) < 1e-9 && r.real)).toBe(true);
    m.chooseRoot(k - 1);
    const { m: back, notices } = open(queryOf(m));
    expect(notices).toEqual([]);
    expectSameScreen(back, m);
  });

  test('after any drag of the three cranks, whichever root is chosen (property)', () => {
    const turn = fc.double({ min: -60, max: 60, noNaN: true });
    fc.assert(
      fc.property(fc.constantFrom('default', 'six-real'), turn, turn, turn, fc.integer({ min: 0, max: 5 }), (id, d1, d2, d3, slot) => {
        const m = fromPreset(id);
        const t = m.state.theta;
        // A drag in ten moves, so the roots are followed (and renumbered) along the way.
        for (let k = 1; k <= 10; k++) m.setTheta([t[0] + (d1 * k * DEG) / 10, t[1] + (d2 * k * DEG) / 10, t[2] + (d3 * k * DEG) / 10]);
        m.chooseRoot(slot);
        const { m: back, notices } = open(queryOf(m));
        expect(notices).toEqual([]);
        expectSameScreen(back, m);
      }),
      { numRuns: 200, seed: 10 },
    );
  });

  test('a link written twice is the same link: nothing drifts through the rounding', () => {
    const m = fromPreset('default');
    crossSingularity(m, 2);
    m.chooseRoot(4);
    const once = queryOf(m);
    const { m: back } = open(once);
    const twice = new URLSearchParams(queryOf(back));
    const first = new URLSearchParams(once);
    expect(twice.get('roots')).toBe(first.get('roots'));
    expect(Number(twice.get('phiIm'))).toBeCloseTo(Number(first.get('phiIm')), 6);
  });
});

describe('what the link holds', () => {
  test('phiIm only for a complex chosen root, roots only in forward mode', () => {
    const m = fromPreset('default');
    const real = new URLSearchParams(queryOf(m));
    expect(real.get('phiIm')).toBeNull();
    expect(real.get('roots')).toMatch(/^[1-6]{6}$/);
    const complex = m.roots.find((r) => !r.real);
    if (!complex) throw new Error('the default design has complex roots');
    m.chooseRoot(complex.slot);
    const q = new URLSearchParams(queryOf(m));
    expect(Number(q.get('phiIm'))).toBeCloseTo(complex.phi.im / DEG, 8);
    expect(Number(q.get('phi'))).toBeCloseTo(complex.phi.re / DEG, 8);
    m.setMode('ik');
    const ik = new URLSearchParams(queryOf(m));
    expect(ik.get('phiIm')).toBeNull();
    expect(ik.get('roots')).toBeNull();
  });

  test('a hand-written link with phi and phiIm but no roots shows the complex root nearest to them', () => {
    const m = fromPreset('default');
    const complex = m.roots.find((r) => !r.real && r.phi.im > 0);
    if (!complex) throw new Error('the default design has complex roots');
    const t = m.state.theta.map((v) => String(v / DEG));
    const { m: back, notices } = open(
      `robot=3rrr&mode=fk&t1=${t[0] ?? ''}&t2=${t[1] ?? ''}&t3=${t[2] ?? ''}&phi=${String(complex.phi.re / DEG + 0.01)}&phiIm=${String(complex.phi.im / DEG)}`,
    );
    expect(notices).toEqual([]);
    expectSamePhi(back.chosenRoot?.phi, complex.phi);
  });
});

describe('bad roots and phiIm values are named and the rest of the link still applies', () => {
  test.each(['123', '1234567', '112345', '123457', 'abcdef', '12 456', ''])('roots=%s', (raw) => {
    const m = fromPreset('default');
    const complex = m.roots.find((r) => !r.real);
    if (!complex) throw new Error('the default design has complex roots');
    m.chooseRoot(complex.slot);
    const q = new URLSearchParams(queryOf(m));
    q.set('roots', raw);
    q.set('a2', '0.85');
    const { m: back, notices } = open(q.toString());
    expect(notices.join('; ')).toContain(`roots=${raw.trim()} must list the root numbers 1 to 6`);
    expect(back.state.geometry.a2).toBe(0.85);
    // Without the order the roots are numbered afresh, but φ still chooses the same root.
    expect(back.chosenRoot?.real).toBe(false);
  });

  test.each([
    ['abc', 'phiIm=abc is not a number'],
    ['1e9', 'phiIm=1e9 is outside -3600…3600°'],
    ['0x10', 'phiIm=0x10 is not a number'],
  ])('phiIm=%s', (raw, message) => {
    const { m, notices } = open(`robot=3rrr&phiIm=${raw}&a2=0.85`);
    expect(notices).toEqual([message]);
    expect(m.state.geometry.a2).toBe(0.85);
    expect(m.posture.closed).toBe(true);
  });

  test('in inverse mode a valid roots or phiIm is read and not used, without a notice', () => {
    const { m, notices } = open('robot=3rrr&mode=ik&x=1&y=0.6&phi=10&phiIm=5&roots=654321');
    expect(notices).toEqual([]);
    expect(m.state.target).toEqual({ x: 1, y: 0.6, phi: 10 * DEG });
    expect(m.posture.closed).toBe(true);
  });
});

describe('link order', () => {
  const c = (re: number, im = 0): Complex => ({ re, im });
  test.each([
    ['by Re φ, real and complex alike', [c(0.5), c(-1, 0.2), c(2), c(-1, -0.2), c(0.1, 3), c(0.1, -3)], [3, 1, 5, 4, 0, 2]],
    ['a conjugate pair whose Re φ differ by rounding: negative Im φ first, either way round', [c(1 + 1e-12, 0.3), c(1, -0.3), c(0), c(2), c(-2), c(3)], [4, 2, 1, 0, 3, 5]],
    ['the same pair rounded the other way', [c(1 - 1e-12, 0.3), c(1, -0.3), c(0), c(2), c(-2), c(3)], [4, 2, 1, 0, 3, 5]],
    ['a root at −π (up to rounding) counts as +π: last', [c(-Math.PI + 1e-12), c(0), c(1), c(-1), c(2), c(-2)], [5, 3, 1, 2, 4, 0]],
    ['and so does +π', [c(Math.PI), c(0), c(1), c(-1), c(2), c(-2)], [5, 3, 1, 2, 4, 0]],
  ] as const)('%s', (_name, phis, expected) => {
    expect(linkOrder(phis)).toEqual(expected);
  });

  test('the key lists each slot\'s number in link order and reads back as the same slots', () => {
    const roots = [c(0.5), c(-1, 0.2), c(2), c(-1, -0.2), c(0.1, 3), c(0.1, -3)].map((phi, slot) => ({ slot, phi, real: phi.im === 0, pose: { x: 0, y: 0, phi: phi.re } }));
    expect(rootOrderKey(roots)).toBe('426513');
    expect(parseRootOrder('roots', '426513')).toEqual({ ok: true, value: [3, 1, 5, 4, 0, 2] });
    expect(rootOrderKey([])).toBe('');
  });
});

describe('the complex-root notice says only what is true', () => {
  test('a root followed into the complex plane met another one; a tapped or loaded complex root did not', () => {
    const m = fromPreset('default');
    expect(m.chosenTurnedComplex).toBe(false);
    crossSingularity(m, 1);
    expect(m.chosenTurnedComplex).toBe(true);
    // Still true while it is followed further; false once it is real again or another root is tapped.
    m.setTheta([m.state.theta[0] + DEG, m.state.theta[1], m.state.theta[2]]);
    expect(m.chosenTurnedComplex).toBe(true);
    const { m: back } = open(queryOf(m));
    expect(back.chosenRoot?.real).toBe(false);
    expect(back.chosenTurnedComplex).toBe(false);
    const other = m.roots.find((r) => !r.real && r.slot !== m.chosenSlot);
    if (!other) throw new Error('needs another complex root');
    m.chooseRoot(other.slot);
    expect(m.chosenTurnedComplex).toBe(false);
    const tapped = fromPreset('default');
    const complex = tapped.roots.find((r) => !r.real);
    if (!complex) throw new Error('the default design has complex roots');
    tapped.chooseRoot(complex.slot);
    expect(tapped.chosenTurnedComplex).toBe(false);
    tapped.setTheta([tapped.state.theta[0] + 0.1 * DEG, tapped.state.theta[1], tapped.state.theta[2]]);
    expect(tapped.chosenTurnedComplex).toBe(false);
  });

  test('one large change of θ across the singularity (a typed angle, a fast drag) says so too', () => {
    const stepped = fromPreset('default');
    const start = stepped.state.theta;
    crossSingularity(stepped, 3);
    const jumped = fromPreset('default');
    jumped.setTheta(stepped.state.theta);
    expect(wrapAngle(jumped.state.theta[0] - start[0])).toBeGreaterThan(2 * DEG);
    expect(jumped.chosenRoot?.real).toBe(false);
    expect(jumped.chosenTurnedComplex).toBe(true);
  });

  test('a checkpoint brings the flag back with the roots', () => {
    const m = fromPreset('default');
    crossSingularity(m, 1);
    const restore = m.checkpoint();
    const real = m.roots.find((r) => r.real);
    if (real) m.chooseRoot(real.slot);
    expect(m.chosenTurnedComplex).toBe(false);
    restore();
    expect(m.chosenTurnedComplex).toBe(true);
  });
});
