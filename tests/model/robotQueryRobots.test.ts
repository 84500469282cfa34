// Both robots' links through the one query mechanism: their key lists, and random states of each surviving write → read, checked against the core's own forward and inverse solutions.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { fiveBarForwardBranch, fiveBarInverseBranch, threeRRRForward, threeRRRInverseBranch, type Sign } from '../../src/core';
import { FIVE_BAR_DEFAULT, FiveBarModel } from '../../src/robots/fiveBar/model/FiveBarModel';
import { FIVE_BAR_PRESETS } from '../../src/robots/fiveBar/model/fiveBarPresets';
import { FIVE_BAR_KEYS, fiveBarQuery, parseFiveBarQuery } from '../../src/robots/fiveBar/model/fiveBarQuery';
import type { FiveBarInputs } from '../../src/robots/fiveBar/model/fiveBarPosture';
import type { KinematicsMode } from '../../src/model/labTypes';
import { LENGTH_RANGE, OFFSET_RANGE } from '../../src/model/limits';
import { THREE_RRR_DEFAULT } from '../../src/robots/threeRRR/model/ThreeRRRModel';
import type { ThreeRRRInputs } from '../../src/robots/threeRRR/model/threeRRRPosture';
import { THREE_RRR_PRESETS } from '../../src/robots/threeRRR/model/threeRRRPresets';
import { parseThreeRRRQuery, PHI_IM_RANGE, THREE_RRR_KEYS, threeRRRQuery } from '../../src/robots/threeRRR/model/threeRRRQuery';
import { phiDistance } from '../../src/model/legsTriangleRoots';

const DEG = Math.PI / 180;

/** Equal up to a link's rounding (1e-10 relative), with room for a degree ↔ radian round trip. */
function expectNear(actual: number | undefined, expected: number | undefined, what = ''): void {
  const e = expected ?? Number.NaN;
  expect(Math.abs((actual ?? Number.NaN) - e), what).toBeLessThanOrEqual(1e-9 * Math.max(1, Math.abs(e)));
}
function expectNearAll(actual: readonly number[], expected: readonly number[]): void {
  expected.forEach((v, i) => {
    expectNear(actual[i], v, String(i));
  });
}

const within = (r: { min: number; max: number }) => fc.double({ min: r.min, max: r.max, noNaN: true });
const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
const sign = fc.constantFrom<Sign>(1, -1);
const mode = fc.constantFrom<KinematicsMode>('fk', 'ik');

test('the key lists a link may hold are today\'s, in today\'s order (README: URL keys)', () => {
  expect(FIVE_BAR_KEYS).toEqual(['mode', 'b', 'L1', 'L2', 'L3', 'L4', 't1', 't2', 'x', 'y', 'asm', 'wm', 'dex', 'load', 'path', 'at']);
  expect(THREE_RRR_KEYS).toEqual([
    'mode', 'Qx', 'Rx', 'Ry', 'h', 'a1', 'b1', 'a2', 'b2', 'a3', 'b3', 't1', 't2', 't3', 'x', 'y', 'phi', 'phiIm', 'wm', 'roots', 'view', 'dex', 'load', 'path', 'at',
  ]);
});

describe('five-bar: any state written reads back (property)', () => {
  // Any design in the ranges, or a preset's stretched by up to 30 % per key (most random designs do not close at all).
  const anyDesign = fc.record({ b: within(OFFSET_RANGE), L1: within(LENGTH_RANGE), L2: within(LENGTH_RANGE), L3: within(LENGTH_RANGE), L4: within(LENGTH_RANGE) });
  const nearPreset = fc.tuple(fc.constantFrom(...FIVE_BAR_PRESETS.map((p) => p.state.geometry)), fc.array(fc.double({ min: 0.7, max: 1.3, noNaN: true }), { minLength: 5, maxLength: 5 }))
    .map(([g, f]) => ({ b: g.b * (f[0] ?? 1), L1: g.L1 * (f[1] ?? 1), L2: g.L2 * (f[2] ?? 1), L3: g.L3 * (f[3] ?? 1), L4: g.L4 * (f[4] ?? 1) }));
  // The target is where the angles close, when `reachable` and they do: otherwise a point that is mostly out of reach.
  const state: fc.Arbitrary<FiveBarInputs> = fc
    .record({
      mode,
      geometry: fc.oneof(anyDesign, nearPreset, nearPreset),
      theta: fc.tuple(angle, angle),
      target: fc.record({ x: within({ min: -12, max: 12 }), y: within({ min: -12, max: 12 }) }),
      assemblyMode: sign,
      workingModes: fc.tuple(sign, sign),
      reachable: fc.boolean(),
    })
    .map(({ reachable, ...s }) => ({ ...s, target: (reachable && fiveBarForwardBranch(s.geometry, s.theta[0], s.theta[1], s.assemblyMode)) || s.target }));

  test('no notice; mode, design and branches as written; the mode\'s input closes as the core says, or is kept as written', () => {
    fc.assert(
      fc.property(state, (s) => {
        const { state: back, notices } = parseFiveBarQuery(new URLSearchParams(fiveBarQuery(s, s.theta)), FIVE_BAR_DEFAULT);
        expect(notices).toEqual([]);
        expect(back.mode).toBe(s.mode);
        expect(back.assemblyMode).toBe(s.assemblyMode);
        expect(back.workingModes).toEqual(s.workingModes);
        for (const k of ['b', 'L1', 'L2', 'L3', 'L4'] as const) expectNear(back.geometry[k], s.geometry[k], k);
        const g = back.geometry;
        if (s.mode === 'fk') {
          expectNearAll(back.theta, s.theta);
          const p = fiveBarForwardBranch(g, back.theta[0], back.theta[1], s.assemblyMode);
          expect(back.target).toEqual(p ?? back.target);
          if (!p) expectNearAll([back.target.x, back.target.y], [s.target.x, s.target.y]);
        } else {
          expectNearAll([back.target.x, back.target.y], [s.target.x, s.target.y]);
          const t = fiveBarInverseBranch(g, back.target, s.workingModes);
          if (t) expect(back.theta).toEqual(t);
          else expectNearAll(back.theta, s.theta);
        }
        // The lab's own cycle: a model of what was read writes a link that reads back without a notice.
        const m = new FiveBarModel(back);
        expect(parseFiveBarQuery(new URLSearchParams(fiveBarQuery(m.state, m.posture.theta)), FIVE_BAR_DEFAULT).notices).toEqual([]);
      }),
      { numRuns: 400, seed: 21 },
    );
  });
});

describe('3RRR: any state written reads back (property)', () => {
  const designs = THREE_RRR_PRESETS.map((p) => p.state.geometry);
  // A preset's design stretched by up to 20 % per key, clipped to the ranges.
  const geometry = fc.tuple(fc.constantFrom(...designs), fc.array(fc.double({ min: 0.8, max: 1.2, noNaN: true }), { minLength: 10, maxLength: 10 })).map(([g, f]) => {
    const keys = Object.keys(g) as (keyof typeof g)[];
    const out = { ...g };
    keys.forEach((k, i) => {
      const r = k === 'Qx' || k === 'Rx' || k === 'Ry' ? OFFSET_RANGE : LENGTH_RANGE;
      out[k] = Math.max(r.min, Math.min(r.max, g[k] * (f[i] ?? 1)));
    });
    return out;
  });
  // The pose is one the angles close at, when `reachable` and they do: otherwise a pose that is mostly out of reach.
  const state: fc.Arbitrary<ThreeRRRInputs> = fc
    .record({
      mode,
      geometry,
      theta: fc.tuple(angle, angle, angle),
      target: fc.record({ x: within({ min: -2, max: 3 }), y: within({ min: -2, max: 3 }), phi: angle }),
      rootPhi: fc.constant({ re: 0, im: 0 }),
      workingModes: fc.tuple(sign, sign, sign),
      reachable: fc.boolean(),
    })
    .map(({ reachable, ...s }) => ({ ...s, target: (reachable && threeRRRForward(s.geometry, s.theta).find((r) => r.real)?.pose) || s.target }));

  test('no notice; mode, design and working modes as written; the forward root nearest φ, or the inverse as the core says, or the pose kept', () => {
    fc.assert(
      fc.property(state, (s) => {
        const { state: back, notices, slotsInLinkOrder } = parseThreeRRRQuery(new URLSearchParams(threeRRRQuery(s, s.theta, s.target, s.workingModes)), THREE_RRR_DEFAULT);
        expect(notices).toEqual([]);
        expect(slotsInLinkOrder).toBeNull();
        expect(back.mode).toBe(s.mode);
        expect(back.workingModes).toEqual(s.workingModes);
        for (const [k, v] of Object.entries(s.geometry)) expectNear(back.geometry[k as keyof typeof s.geometry], v, k);
        const g = back.geometry;
        if (s.mode === 'fk') {
          expectNearAll(back.theta, s.theta);
          // Of the roots, the one nearest the link's φ (no Im φ written: a real φ).
          const roots = threeRRRForward(g, back.theta);
          const gap = (r: (typeof roots)[number]): number => phiDistance(r.phi, { re: s.target.phi, im: 0 });
          const chosen = roots.find((r) => r.pose.x === back.target.x && r.pose.y === back.target.y && r.phi.re === back.rootPhi.re && r.phi.im === back.rootPhi.im);
          expect(chosen, 'the state holds one of the forward roots').toBeDefined();
          if (chosen) for (const r of roots) expect(gap(r)).toBeGreaterThanOrEqual(gap(chosen) - 1e-9);
        } else {
          expectNearAll([back.target.x, back.target.y, back.target.phi], [s.target.x, s.target.y, s.target.phi]);
          expect(back.rootPhi).toEqual({ re: back.target.phi, im: 0 });
          const t = threeRRRInverseBranch(g, back.target, s.workingModes);
          if (t) expect(back.theta).toEqual(t);
          else expectNearAll(back.theta, s.theta);
        }
      }),
      { numRuns: 300, seed: 21 },
    );
  });

  test('Im φ is written clipped to its range, so the link still loads', () => {
    const s = THREE_RRR_DEFAULT;
    const pose = s.target;
    const link = (im: number): URLSearchParams =>
      new URLSearchParams(threeRRRQuery(s, s.theta, pose, s.workingModes, { roots: [], chosen: { slot: 0, phi: { re: pose.phi, im }, real: false, pose } }));
    expect(link(1000).get('phiIm')).toBe(String(PHI_IM_RANGE.max));
    expect(link(-1000).get('phiIm')).toBe(String(PHI_IM_RANGE.min));
    expect(Number(link(0.5).get('phiIm'))).toBeCloseTo(0.5 / DEG, 8);
    expect(link(0).get('phiIm')).toBeNull();
    expect(parseThreeRRRQuery(link(1000), s).notices).toEqual([]);
  });
});
