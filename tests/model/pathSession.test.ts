// The path tool's pure logic (issue 13): new paths start at the robot, s → nearest sample, steps stop at events, playback ends at s = 1, the plots' series have gaps (never NaN) where the robot cannot follow, and the 3RRR model shows a forward sample with the path's own root.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { fiveBarInversePath, threeRRRForwardPath, type PathEvent, type PathSample, type TrackedPath } from '../../src/core';
import { FIVE_BAR_DEFAULT } from '../../src/robots/fiveBar/model/FiveBarModel';
import { ThreeRRRModel, THREE_RRR_DEFAULT } from '../../src/robots/threeRRR/model/ThreeRRRModel';
import { advanceS, eventNear, newJointPath, newTaskShape, PLAY_SECONDS, plotAxis, plotSeries as seriesWith, readEndPhi, sampleIndexAt, seriesRange, STEP_S, stepS, sTicks } from '../../src/model/pathSession';
import { FIVE_BAR_PATH_SPEC } from '../../src/robots/fiveBar/tools/pathTools';
import { THREE_RRR_PATH_SPEC } from '../../src/robots/threeRRR/tools/pathTools';



// The shared path code is handed each robot's spec (issue 21); the cases name the robot by its id.
const SPECS = { 'five-bar': FIVE_BAR_PATH_SPEC, '3rrr': THREE_RRR_PATH_SPEC } as const;
type PathRobot = keyof typeof SPECS;
const plotSeries = (samples: readonly PathSample[], mode: 'ik' | 'fk', robot: PathRobot): ReturnType<typeof seriesWith> => seriesWith(samples, mode, SPECS[robot]);

const samplesAt = (s: readonly number[]): { s: number }[] => s.map((v) => ({ s: v }));
const event = (s: number, kind: PathEvent['kind'] = 'type2'): PathEvent => ({ s, kind, chain: null, sample: {} as PathSample });

describe('new paths', () => {
  test('a segment and a circle start at the gripper; the circle passes through it about a centre `size` away', () => {
    const at = { x: 0.5, y: 1.8 };
    expect(newTaskShape('segment', at, 0.6)).toEqual({ kind: 'segment', from: at, to: { x: 1.1, y: 1.8 } });
    const c = newTaskShape('circle', at, 0.6);
    expect(c).toEqual({ kind: 'circle', centre: { x: 1.1, y: 1.8 }, start: at, direction: 1 });
  });

  test('a joint segment starts at the current angles and turns them apart', () => {
    expect(newJointPath([1, 2, 3], 0.5)).toEqual({ mode: 'fk', path: { from: [1, 2, 3], to: [1.5, 1.5, 3.5] } });
  });
});

describe('s → sample', () => {
  test.each([
    [0, 0], [0.12, 0], [0.13, 1], [0.26, 1], [0.5, 2], [0.74, 3], [0.9, 4], [1, 4], [-1, 0], [2, 4],
  ])('s = %f is nearest sample %i of 0, 0.25, …, 1', (s, index) => {
    expect(sampleIndexAt(samplesAt([0, 0.25, 0.5, 0.75, 1]), s)).toBe(index);
  });

  test('the nearest sample of uneven s (an imported file), and none of an empty list', () => {
    expect(sampleIndexAt(samplesAt([0, 0.1, 0.1, 0.9]), 0.6)).toBe(3);
    // Two rows at one s are a jump: past it the later row holds (as tablePathFunction reads a file).
    expect(sampleIndexAt(samplesAt([0, 0.1, 0.1, 0.9]), 0.3)).toBe(2);
    expect(sampleIndexAt([], 0.3)).toBe(-1);
  });

  test('property: no other sample is nearer than the one returned', () => {
    fc.assert(
      fc.property(fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { minLength: 1, maxLength: 40 }), fc.double({ min: -0.5, max: 1.5, noNaN: true }), (values, s) => {
        const sorted = samplesAt([...values].sort((a, b) => a - b));
        const i = sampleIndexAt(sorted, s);
        const d = Math.abs((sorted[i] as { s: number }).s - s);
        return sorted.every((p) => Math.abs(p.s - s) >= d);
      }),
    );
  });
});

describe('events and steps', () => {
  test('the event nearest s within the width, or none', () => {
    const events = [event(0.3, 'exit'), event(0.302, 'type1')];
    expect(eventNear(events, 0.3011, 0.002)?.kind).toBe('type1');
    expect(eventNear(events, 0.2995, 0.002)?.kind).toBe('exit');
    expect(eventNear(events, 0.31, 0.002)).toBeNull();
  });

  test('a step moves STEP_S, stops at an event on the way (either direction), and stays in [0, 1]', () => {
    const events = [event(0.3054)];
    expect(stepS(0.2, 1, events)).toBeCloseTo(0.2 + STEP_S, 12);
    expect(stepS(0.3, 1, events)).toBe(0.3054);
    // From the event itself the next step goes on.
    expect(stepS(0.3054, 1, events)).toBeCloseTo(0.3054 + STEP_S, 12);
    expect(stepS(0.31, -1, events)).toBe(0.3054);
    expect(stepS(0.995, 1, [])).toBe(1);
    expect(stepS(0.004, -1, [])).toBe(0);
  });

  test('playback takes PLAY_SECONDS at 1×, a quarter at 4×, and ends at exactly 1', () => {
    expect(advanceS(0, PLAY_SECONDS * 500, 1)).toEqual({ s: 0.5, done: false });
    expect(advanceS(0, PLAY_SECONDS * 250, 4)).toEqual({ s: 1, done: true });
    expect(advanceS(0.9, 10_000, 0.25)).toEqual({ s: 1, done: true });
    expect(advanceS(0.4, -5, 1)).toEqual({ s: 0.4, done: false });
  });
});

describe('plot series', () => {
  const g = FIVE_BAR_DEFAULT.geometry;
  // From inside the workspace out through its boundary (x ≈ 1.534 at y = 1.846).
  const path: TrackedPath = fiveBarInversePath(g, { shape: { kind: 'segment', from: { x: 0.5, y: 1.846 }, to: { x: 2.5, y: 1.846 } } }, FIVE_BAR_DEFAULT.workingModes, 201);

  test('inverse mode plots θ1, θ2 (degrees) and 1/κ, with null where P is out of reach', () => {
    const series = plotSeries(path.samples, 'ik', 'five-bar');
    expect(series.map((s) => s.key)).toEqual(['theta1', 'theta2', 'inverseKappa']);
    const theta1 = series[0]?.values ?? [];
    expect(theta1[0]).toBeCloseTo(((path.samples[0]?.theta[0] ?? 0) * 180) / Math.PI, 12);
    expect(theta1.at(-1)).toBeNull();
    expect(series.every((s) => s.values.every((v) => v === null || Number.isFinite(v)))).toBe(true);
    const reachable = path.samples.filter((p) => p.reachable).length;
    expect(reachable).toBeGreaterThan(0);
    expect(reachable).toBeLessThan(path.samples.length);
    expect(theta1.filter((v) => v !== null)).toHaveLength(reachable);
  });

  test('forward mode plots x, y (and φ for the 3RRR) and 1/κ', () => {
    const m = THREE_RRR_DEFAULT;
    const fk = threeRRRForwardPath(m.geometry, newJointPath(m.theta, 0.3).path as { from: number[]; to: number[] }, m.rootPhi.re, 51);
    expect(plotSeries(fk.samples, 'fk', '3rrr').map((s) => s.key)).toEqual(['x', 'y', 'phi', 'inverseKappa']);
  });

  test('a series range ignores gaps, widens a flat series, and is null without values', () => {
    expect(seriesRange([null, 2, -1, null, 3])).toEqual({ min: -1, max: 3 });
    expect(seriesRange([2, 2])).toEqual({ min: 1.5, max: 2.5 });
    expect(seriesRange([null, null])).toBeNull();
  });
});

describe('plot axes (issue 20 §5)', () => {
  /** Is the step 1, 2, 2.5 or 5 times a power of ten (or, for angles past 5°, 10, 15, 30, 45, 90 or 180°)? */
  const nice = (step: number, unit: string): boolean => {
    if (unit === 'deg' && step > 5) return [10, 15, 30, 45, 90, 180, 360].includes(step);
    const m = step / 10 ** Math.floor(Math.log10(step) + 1e-12);
    return [1, 2, 2.5, 5].some((k) => Math.abs(m - k) < 1e-9);
  };
  const series = fc.tuple(
    fc.constantFrom('deg', 'length', 'ratio'),
    fc.array(fc.option(fc.double({ min: -1, max: 1, noNaN: true }), { nil: null }), { minLength: 1, maxLength: 60 }),
    fc.double({ min: -3, max: 3, noNaN: true }),
    fc.double({ min: 0, max: 1e3, noNaN: true }),
  );

  test('every value drawn lies inside the axis; the ends are ticks, the ticks evenly spaced by a round step, and their labels tell them apart', () => {
    fc.assert(
      fc.property(series, ([unit, raw, offset, spread]) => {
        // Angles within ±180° (the plots wrap them), 1/κ within [0, 1], lengths anywhere.
        const values = raw.map((v) => (v === null ? null : unit === 'deg' ? v * 180 : unit === 'ratio' ? Math.abs(v) : offset * 10 + v * spread));
        const axis = plotAxis(values, unit);
        if (values.every((v) => v === null)) {
          expect(axis).toBeNull();
          return;
        }
        if (!axis) throw new Error('no axis');
        for (const v of values) if (v !== null) expect(v >= axis.min && v <= axis.max).toBe(true);
        if (unit === 'ratio') {
          expect(axis.min).toBe(0);
          expect(axis.max).toBeLessThanOrEqual(1);
        }
        const { ticks } = axis;
        expect(ticks[0]).toBe(axis.min);
        expect(ticks.at(-1)).toBe(axis.max);
        expect(ticks.length).toBeGreaterThanOrEqual(2);
        expect(ticks.length).toBeLessThanOrEqual(7);
        // The end ticks may be moved by a rounding error (at most 1e-9 of a step) so they hold every value.
        const step = (ticks[1] as number) - (ticks[0] as number);
        expect(nice(Number(step.toPrecision(8)), unit)).toBe(true);
        ticks.forEach((t, k) => {
          if (k > 0) expect(Math.abs(t - (ticks[k - 1] as number) - step)).toBeLessThanOrEqual(step * 1e-8);
        });
        const labels = ticks.map((t) => t.toFixed(axis.digits));
        expect(new Set(labels).size).toBe(ticks.length);
        labels.forEach((l, k) => {
          expect(Math.abs(Number(l) - (ticks[k] as number))).toBeLessThan(step * 1e-6 + 1e-12);
        });
      }),
      { seed: 2005, numRuns: 1000 },
    );
  });

  test.each([
    // 1/κ from 0 even when the path never comes near a singularity, and up to 1 at most.
    [[0.31, 0.92], 'ratio', 0, 1],
    [[0.62, 0.7], 'ratio', 0, 0.75],
    [[0.001, 0.004], 'ratio', 0, 0.004],
    [[0, 0], 'ratio', 0, 1],
    [[-170, 175], 'deg', -180, 180],
    [[20, 80], 'deg', 0, 90],
    [[0.3, 0.7], 'length', 0.2, 0.8],
  ] as const)('%j (%s) is drawn over [%f, %f]', (values, unit, min, max) => {
    const axis = plotAxis(values, unit);
    expect(axis?.min).toBeCloseTo(min, 12);
    expect(axis?.max).toBeCloseTo(max, 12);
  });

  test('s has ticks from 0 to 1: quarters on a wide plot, halves on a narrow one', () => {
    expect(sTicks(300)).toEqual([0, 0.25, 0.5, 0.75, 1]);
    expect(sTicks(150)).toEqual([0, 0.5, 1]);
  });
});

describe('the end φ field', () => {
  test.each([
    ['12,5', 12.5],
    ['12.5', 12.5],
    [' -30 ', -30],
    ['\u221245', -45],
    [',5', 0.5],
    ['', null],
    ['1,2,3', null],
    ['12.5.1', null],
    ['pi', null],
    ['1e3', null],
  ] as const)('"%s" is %s', (typed, degrees) => {
    expect(readEndPhi(typed)).toBe(degrees);
  });
});

describe('ThreeRRRModel.showPathSample', () => {
  test('every sample of a forward path shows the path’s root (its φ), even when scrubbed to in random order', () => {
    const m = THREE_RRR_DEFAULT;
    const def = newJointPath(m.theta, 0.5).path as { from: number[]; to: number[] };
    const tracked = threeRRRForwardPath(m.geometry, def, m.rootPhi.re, 101);
    const model = new ThreeRRRModel(m);
    const order = [100, 3, 57, 0, 99, 42, 42, 12, 80];
    for (const k of order) {
      const p = tracked.samples[k] as PathSample;
      model.showPathSample([p.theta[0] as number, p.theta[1] as number, p.theta[2] as number], { re: p.pose.phi ?? 0, im: p.phiIm });
      const root = model.chosenRoot;
      expect(root).not.toBeNull();
      expect(Math.abs(Math.atan2(Math.sin((root?.phi.re ?? 0) - (p.pose.phi ?? 0)), Math.cos((root?.phi.re ?? 0) - (p.pose.phi ?? 0))))).toBeLessThan(1e-6);
      expect(Math.abs((root?.phi.im ?? 0) - p.phiIm)).toBeLessThan(1e-6);
      if (p.reachable) {
        expect(model.posture.pose?.x).toBeCloseTo(p.pose.x, 6);
        expect(model.posture.pose?.y).toBeCloseTo(p.pose.y, 6);
      }
    }
  });

  test('is refused in inverse mode and for non-finite input (the state stays)', () => {
    const model = new ThreeRRRModel({ ...THREE_RRR_DEFAULT, mode: 'ik' });
    const before = model.state;
    model.showPathSample([0, 0, 0], { re: 0, im: 0 });
    expect(model.state).toBe(before);
    const fk = new ThreeRRRModel(THREE_RRR_DEFAULT);
    const theta = fk.state.theta;
    fk.showPathSample([Number.NaN, 0, 0], { re: 0, im: 0 });
    expect(fk.state.theta).toBe(theta);
  });
});
