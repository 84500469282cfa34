// stepBudget: a run stops before a step as long as the longest one seen would pass the budget.
import { describe, expect, test } from 'vitest';
import { stepBudget } from '../../src/core';

/** Runs steps of the given lengths (ms) on a fake clock until the budget says stop; returns how many ran and when it ended. */
function run(budget: ReturnType<typeof stepBudget>, clock: { t: number }, lengths: number[]): { steps: number; end: number } {
  const start = clock.t;
  budget.begin();
  let steps = 0;
  for (const length of lengths) {
    clock.t += length;
    steps++;
    if (budget.stop()) break;
  }
  return { steps, end: clock.t - start };
}

describe('stepBudget', () => {
  test('even steps: it stops once one more would pass the budget, never past it', () => {
    const clock = { t: 100 };
    const budget = stepBudget(4, () => clock.t);
    const r = run(budget, clock, Array<number>(20).fill(0.7));
    // 5 steps end at 3.5 ms; a 6th would end at 4.2.
    expect(r.steps).toBe(5);
    expect(r.end).toBeCloseTo(3.5, 12);
    expect(budget.longestStep).toBeCloseTo(0.7, 12);
  });

  test('after a long step the run stops before another one that long would pass the budget; the next run starts afresh', () => {
    const clock = { t: 0 };
    const budget = stepBudget(4, () => clock.t);
    const first = run(budget, clock, [0.5, 2, 0.5, 0.5]);
    // After the 2 ms step (at 2.5 ms) another one that long would pass 4 ms; stopping once over would have run to 3.5.
    expect(first).toEqual({ steps: 2, end: 2.5 });
    expect(budget.longestStep).toBe(2);
    // A pause that was not the work's does not slow the next runs: they fill the budget again.
    const second = run(budget, clock, Array<number>(20).fill(0.5));
    expect(second).toEqual({ steps: 7, end: 3.5 });
  });

  test('a step longer than the budget still makes progress: the run ends after it, the next one runs on', () => {
    const clock = { t: 0 };
    const budget = stepBudget(4, () => clock.t);
    expect(run(budget, clock, [6, 1, 1]).steps).toBe(1);
    // 1 + 1 + 1 ms: a fourth step of 1 ms would end at 4.
    expect(run(budget, clock, [1, 1, 1, 1, 1]).steps).toBe(3);
  });
});
