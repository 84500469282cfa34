// Path tracking (issue 13): no jumps (a ten times finer path reaches the same solutions), FK/IK round trips, events that are exactly the sign changes, located to 1e-9.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import {
  angleDiff,
  fiveBarB1,
  fiveBarB2,
  fiveBarInversePath,
  signOf,
  threeRRRForward,
  threeRRRLinesMeet,
  type FiveBarGeometry,
  type PathEvent,
  type PathMeasures,
  type PathSample,
  type PathSolver,
  type Pose,
  type ThreeRRRGeometry,
  type TrackedPath,
} from '../../src/core';
import { ALL_CASES, threeRRRForwardCase, threeRRRInverseCase, fiveBarForwardCase, fiveBarInverseCase, track, type PathCase } from './pathCases';

const RUNS: Record<string, number> = { 'five-bar inverse': 40, 'five-bar forward': 40, '3RRR inverse': 20, '3RRR forward': 10 };
const SEED = 1313;

/** The last sample of `samples` strictly before s (the solver continues from it), or null. */
function before(samples: readonly PathSample[], s: number): PathSample | null {
  let last: PathSample | null = null;
  for (const p of samples) {
    if (p.s < s) last = p;
    else break;
  }
  return last;
}

type Measure = { kind: 'type1' | 'type2'; chain: number | null; pick: (m: PathMeasures) => number };
const measuresOf = (p: PathSample): Measure[] => [
  ...(p.measures?.type1 ?? []).map((_, i): Measure => ({ kind: 'type1', chain: i, pick: (m) => m.type1[i] as number })),
  { kind: 'type2', chain: null, pick: (m) => m.type2 },
];

/** The changes between consecutive samples that must be events: reachability, and measure signs between closed samples. */
function expectedChanges(samples: readonly PathSample[]): { kind: PathEvent['kind']; chain: number | null; lo: number; hi: number }[] {
  const changes: { kind: PathEvent['kind']; chain: number | null; lo: number; hi: number }[] = [];
  for (let k = 1; k < samples.length; k++) {
    const a = samples[k - 1] as PathSample, b = samples[k] as PathSample;
    if (a.reachable !== b.reachable) changes.push({ kind: a.reachable ? 'exit' : 'entry', chain: null, lo: a.s, hi: b.s });
    else if (a.measures && b.measures) {
      for (const m of measuresOf(a)) if (signOf(m.pick(a.measures)) !== signOf(m.pick(b.measures))) changes.push({ kind: m.kind, chain: m.chain, lo: a.s, hi: b.s });
    }
  }
  return changes;
}

/**
 * Each event is a change of its measure within 1e-9 of its s, on the continuous tracked posture. A 3RRR forward root
 * that meets another is still classed real (its loops close to 1e-9) a little past the double root, where the two
 * roots differ by less than √1e-9 in φ, so there the open side is looked for 1e-7 on.
 */
function checkEvent(solve: PathSolver, samples: readonly PathSample[], e: PathEvent, label: string): void {
  const near = (s: number): PathSample => solve(s, before(samples, s));
  const delta = 1e-9;
  if (e.kind === 'exit' || e.kind === 'entry') {
    const openDelta = label === '3RRR forward' ? 1e-7 : delta;
    const closed = near(e.s), open = near(e.kind === 'exit' ? e.s + openDelta : e.s - openDelta);
    expect(closed.reachable, `${e.kind} at ${e.s}: closed side`).toBe(true);
    expect(open.reachable, `${e.kind} at ${e.s}: open side`).toBe(false);
    return;
  }
  const pick = (m: PathMeasures): number => (e.kind === 'type2' ? m.type2 : (m.type1[e.chain ?? 0] as number));
  const lo = near(e.s - delta), hi = near(e.s + delta);
  expect(lo.measures && hi.measures, `${e.kind} at ${e.s} is between closed postures`).toBeTruthy();
  if (!lo.measures || !hi.measures) return;
  expect(signOf(pick(lo.measures)), `${e.kind}${e.chain ?? ''} at ${e.s} changes sign within 1e-9`).not.toBe(signOf(pick(hi.measures)));
}

describe.each(ALL_CASES)('%s paths', (name, arb) => {
  const runs = RUNS[name] ?? 20;

  test('never jump: every sample is the solution a ten times finer path reaches', () => {
    fc.assert(
      fc.property(arb, (c) => {
        const coarse = track(c, 21).samples, fine = track(c, 201).samples;
        coarse.forEach((p, k) => {
          const q = fine[10 * k] as PathSample;
          expect(q.s).toBe(p.s);
          expect(q.reachable, `s = ${p.s}`).toBe(p.reachable);
          if (!p.reachable) return;
          p.theta.forEach((t, i) => {
            expect(Math.abs(angleDiff(t, q.theta[i] as number)), `θ${i + 1} at s = ${p.s}`).toBeLessThan(1e-9);
          });
          expect(Math.hypot(p.pose.x - q.pose.x, p.pose.y - q.pose.y), `pose at s = ${p.s}`).toBeLessThan(1e-9);
          expect(Math.abs(angleDiff(p.pose.phi ?? 0, q.pose.phi ?? 0))).toBeLessThan(1e-9);
        });
      }),
      { seed: SEED, numRuns: runs },
    );
  });

  test('round trip at every closed sample: the solution solves the other problem', () => {
    fc.assert(
      fc.property(arb, (c) => {
        for (const p of track(c, 100).samples) if (p.reachable) expect(c.roundTripError(p), `s = ${p.s}`).toBeLessThan(1e-8);
      }),
      { seed: SEED + 1, numRuns: runs },
    );
  });

  test('every marked event is a sign change (or a loop opening) within 1e-9, and every one between samples is marked', () => {
    let events = 0;
    fc.assert(
      fc.property(arb, (c: PathCase) => {
        const solve = c.solver();
        const { samples, events: marked } = track(c, 100);
        const expected = expectedChanges(samples);
        expect(marked.map((e) => `${e.kind}${e.chain ?? ''}`).sort()).toEqual(expected.map((e) => `${e.kind}${e.chain ?? ''}`).sort());
        for (const x of expected) {
          expect(marked.some((e) => e.kind === x.kind && e.chain === x.chain && e.s >= x.lo && e.s <= x.hi), `${x.kind} in [${x.lo}, ${x.hi}]`).toBe(true);
        }
        for (const e of marked) checkEvent(solve, samples, e, c.label);
        events += marked.length;
      }),
      { seed: SEED + 2, numRuns: runs },
    );
    // The property must have met events to mean anything.
    expect(events).toBeGreaterThan(runs / 4);
  });
});

/** Events of `path` of one kind, with the geometry, for the references below. */
const eventsOf = (path: TrackedPath, kinds: readonly PathEvent['kind'][]): PathEvent[] => path.events.filter((e) => kinds.includes(e.kind));

describe('events against independent references', () => {
  test('five-bar: a horizontal segment enters and leaves the workspace where the outer circles cross it (closed form)', () => {
    const g: FiveBarGeometry = { b: 1, L1: 1, L2: 1.2, L3: 1.2, L4: 1 };
    const y = 1, x0 = -1, x1 = 2.5;
    const path = fiveBarInversePath(g, { shape: { kind: 'segment', from: { x: x0, y }, to: { x: x1, y } } }, [1, -1], 1000);
    const reach = g.L1 + g.L2;
    const half = Math.sqrt(reach * reach - y * y);
    // Enters the circle of radius L3 + L4 about A2 on its left, leaves the one of radius L1 + L2 about A1 on its right.
    const entry = (g.b - half - x0) / (x1 - x0), exit = (half - x0) / (x1 - x0);
    expect(path.events.map((e) => e.kind)).toEqual(['entry', 'exit']);
    expect(Math.abs((path.events[0] as PathEvent).s - entry)).toBeLessThan(1e-9);
    expect(Math.abs((path.events[1] as PathEvent).s - exit)).toBeLessThan(1e-9);
  });

  const fiveBarType2 = (g: FiveBarGeometry, p: PathSample): number => {
    const b1 = fiveBarB1(g, p.theta[0] as number), b2 = fiveBarB2(g, p.theta[1] as number);
    return ((p.pose.x - b1.x) * (p.pose.y - b2.y) - (p.pose.y - b1.y) * (p.pose.x - b2.x)) / (g.L2 * g.L3);
  };

  test('five-bar inverse: at a type-2 event B1P ∥ B2P; at an exit P is on a reach circle', () => {
    let seen = 0;
    fc.assert(
      fc.property(fiveBarInverseCase, (c) => {
        const g = c.geometry as FiveBarGeometry;
        const path = track(c, 100);
        for (const e of eventsOf(path, ['type2'])) {
          expect(Math.abs(fiveBarType2(g, e.sample))).toBeLessThan(1e-7);
          seen++;
        }
        for (const e of eventsOf(path, ['exit', 'entry'])) {
          const p = e.sample.pose;
          const d1 = Math.hypot(p.x, p.y), d2 = Math.hypot(p.x - g.b, p.y);
          const gap = Math.min(Math.abs(d1 - (g.L1 + g.L2)), Math.abs(d1 - Math.abs(g.L1 - g.L2)), Math.abs(d2 - (g.L3 + g.L4)), Math.abs(d2 - Math.abs(g.L3 - g.L4)));
          expect(gap).toBeLessThan(1e-7);
          seen++;
        }
      }),
      { seed: SEED + 3, numRuns: 40 },
    );
    expect(seen).toBeGreaterThan(10);
  });

  test('five-bar forward: at a type-1 event the chain is stretched or folded (Ai, Bi, P in line)', () => {
    let seen = 0;
    fc.assert(
      fc.property(fiveBarForwardCase, (c) => {
        const g = c.geometry as FiveBarGeometry;
        for (const e of eventsOf(track(c, 100), ['type1'])) {
          const p = e.sample.pose;
          const chain = e.chain ?? 0;
          const a = chain === 0 ? { x: 0, y: 0 } : { x: g.b, y: 0 };
          const b = chain === 0 ? fiveBarB1(g, e.sample.theta[0] as number) : fiveBarB2(g, e.sample.theta[1] as number);
          const sine = ((b.x - a.x) * (p.y - b.y) - (b.y - a.y) * (p.x - b.x)) / (chain === 0 ? g.L1 * g.L2 : g.L4 * g.L3);
          expect(Math.abs(sine)).toBeLessThan(1e-7);
          seen++;
        }
      }),
      { seed: SEED + 4, numRuns: 40 },
    );
    expect(seen).toBeGreaterThan(5);
  });

  test('3RRR inverse: at a type-2 event the lines DA, EB, FC meet in one point', () => {
    let seen = 0;
    fc.assert(
      fc.property(threeRRRInverseCase, (c) => {
        const g = c.geometry as ThreeRRRGeometry;
        for (const e of eventsOf(track(c, 100), ['type2'])) {
          expect(threeRRRLinesMeet(g, e.sample.theta as [number, number, number], e.sample.pose as Pose).spread).toBeLessThan(1e-6);
          seen++;
        }
      }),
      { seed: SEED + 5, numRuns: 30 },
    );
    expect(seen).toBeGreaterThan(2);
  });

  test('3RRR forward: an exit is where the tracked root meets another (two real roots of the full solver coincide there); curves where other roots meet are no events', () => {
    let exits = 0, othersMet = 0;
    fc.assert(
      fc.property(threeRRRForwardCase, (c) => {
        const g = c.geometry as ThreeRRRGeometry;
        const path = track(c, 100);
        for (const e of eventsOf(path, ['exit'])) {
          const roots = threeRRRForward(g, e.sample.theta as [number, number, number]).filter((r) => r.real);
          const phi = e.sample.pose.phi ?? 0;
          const close = roots.filter((r) => Math.abs(angleDiff(r.pose.phi, phi)) < 1e-3);
          expect(close.length, `roots near φ = ${phi} at s = ${e.s}`).toBeGreaterThanOrEqual(2);
          // Past the double root the path takes the root of the complex pair with Im φ > 0 (the rule of threeRRRPaths.ts).
          const after = path.samples.find((p) => p.s > e.s);
          if (after && !after.reachable) expect(after.phiIm, `Im φ after the exit at s = ${e.s}`).toBeGreaterThan(0);
          exits++;
        }
        // The number of real roots changed while the tracked one stayed real: other solutions met, no event may say so.
        const counts = path.samples.map((p) => threeRRRForward(g, p.theta as [number, number, number]).filter((r) => r.real).length);
        if (path.samples.every((p) => p.reachable) && new Set(counts).size > 1) {
          expect(eventsOf(path, ['exit', 'entry'])).toEqual([]);
          othersMet++;
        }
      }),
      { seed: SEED + 6, numRuns: 40 },
    );
    expect(exits).toBeGreaterThan(2);
    expect(othersMet).toBeGreaterThan(0);
  });
});
