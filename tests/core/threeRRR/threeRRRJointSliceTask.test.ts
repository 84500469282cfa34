// The joint-space slice computed a few steps at a time (the no-worker fallback of issue 11 §6): paused after every step, with other slices computed during the pauses, it gives exactly the one-shot counts, curves and cusps.
import { describe, expect, test } from 'vitest';
import {
  JOINT_SEED_SIDE,
  threeRRRCusps,
  threeRRRJointSingularCurves,
  threeRRRJointSliceTask,
  threeRRRRealCountGrid,
  type ThreeRRRGeometry,
} from '../../../src/core';
import { THREE_RRR_PRESETS } from '../../../src/robots/threeRRR/model/threeRRRPresets';
import { singularCases } from './threeRRRSingularReference';

const SLOW = { timeout: 120_000 };

/** Another design and θ3, computed during the pauses: it replaces every memo and all the module scratch the slice uses. */
const other: { g: ThreeRRRGeometry; theta3: number } = {
  g: { Qx: 2, Rx: 1, Ry: 1.75, h: 0.7, a1: 0.8, b1: 0.8, a2: 0.8, b2: 0.8, a3: 0.8, b3: 0.8 },
  theta3: 0.4,
};
const disturb = (): void => {
  threeRRRJointSingularCurves(other.g, other.theta3);
  threeRRRCusps(other.g, other.theta3);
  threeRRRRealCountGrid(other.g, other.theta3, 12);
};

const cusp = THREE_RRR_PRESETS.find((p) => p.id === 'cusp');
const cases: [string, ThreeRRRGeometry, number][] = [
  ...singularCases.map((c): [string, ThreeRRRGeometry, number] => [c.name, c.geometry, c.joint.theta3]),
  ...(cusp ? [['cusp preset', cusp.state.geometry, cusp.state.theta[2]] as [string, ThreeRRRGeometry, number]] : []),
];

describe.each(cases)('%s', (_name, g, theta3) => {
  test('paused after every 1…40 steps, other slices computed in the pauses: the same counts, curves and cusps as the one-shot functions, exactly', SLOW, () => {
    const task = threeRRRJointSliceTask(g, theta3);
    let calls = 0;
    let steps = 0;
    let result = null;
    while (!result) {
      // Stops after a varying number of steps (a time budget stops at varying points too).
      let left = 1 + ((calls * 7) % 40);
      result = task.run(() => {
        steps++;
        return --left <= 0;
      });
      calls++;
      if (calls % 25 === 0) disturb();
    }
    expect(task.done).toBe(true);
    // The work was really split: a row of the count grid, a vertex of a curve, a seed or a cusp a step.
    expect(steps).toBeGreaterThan(JOINT_SEED_SIDE + 100);
    expect(calls).toBeGreaterThan(steps / 40);
    disturb();
    const curves = threeRRRJointSingularCurves(g, theta3);
    const cusps = threeRRRCusps(g, theta3);
    expect(curves.length).toBeGreaterThan(0);
    expect(result.curves).toEqual(curves);
    expect(result.cusps).toEqual(cusps);
    expect(result.n).toBe(JOINT_SEED_SIDE);
    expect([...result.counts]).toEqual([...threeRRRRealCountGrid(g, theta3, JOINT_SEED_SIDE)]);
    // Asked again once done, it returns the same slice without more work.
    expect(task.run(() => true)).toBe(result);
  });
});

test('bad input is refused when the task is made, naming the field', () => {
  const g = singularCases[0]?.geometry;
  if (!g) throw new Error('fixtures');
  expect(() => threeRRRJointSliceTask({ ...g, b2: 0 }, 0)).toThrow(/b2/);
  expect(() => threeRRRJointSliceTask(g, Number.NaN)).toThrow(/theta3/);
});
