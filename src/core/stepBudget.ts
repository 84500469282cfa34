// A stop rule for work done a step at a time between frames: stop before the next step would pass the budget, judged by the longest step of the run so far.

export type StepBudget = {
  /** Starts a run (a frame's share of the work). */
  begin: () => void;
  /** Asked after every step: true when the next step, if as long as the run's longest so far, would end past the budget. */
  stop: () => boolean;
  /** The longest step of the current run, in ms. */
  readonly longestStep: number;
};

/**
 * Why predict rather than stop once over: a long step near the end of the budget would otherwise run past it by its
 * own length. Why only the run's own steps: a pause that was not the work's (a garbage collection, the tab switched out)
 * would otherwise make every later run stop after one step. `now` is a clock in ms (the core has no timer of its own).
 */
export function stepBudget(budgetMs: number, now: () => number): StepBudget {
  let start = 0;
  let last = 0;
  let longest = 0;
  return {
    begin: () => {
      start = last = now();
      longest = 0;
    },
    stop: () => {
      const t = now();
      longest = Math.max(longest, t - last);
      last = t;
      return t - start + longest >= budgetMs;
    },
    get longestStep() {
      return longest;
    },
  };
}
