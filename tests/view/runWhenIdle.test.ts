// runWhenIdle: idle-time jobs run in order, a few per idle period, survive a failing job, and report when all are done.
import { afterEach, describe, expect, it, vi } from 'vitest';
import { runWhenIdle } from '../../src/view/runWhenIdle';

type IdleCallback = (deadline: { timeRemaining: () => number }) => void;

/** A window whose idle periods the test hands out one at a time, with the idle time it chooses. */
function idleWindow(): { periods: IdleCallback[]; window: { requestIdleCallback: (cb: IdleCallback) => number } } {
  const periods: IdleCallback[] = [];
  return { periods, window: { requestIdleCallback: (cb) => periods.push(cb) } };
}

afterEach(() => {
  vi.unstubAllGlobals();
  vi.useRealTimers();
});

describe('runWhenIdle', () => {
  it('runs the jobs in order, as many per idle period as its time allows, then calls onDone once', () => {
    const idle = idleWindow();
    vi.stubGlobal('window', idle.window);
    const ran: number[] = [];
    const done = vi.fn();
    runWhenIdle([1, 2, 3, 4, 5].map((n) => () => ran.push(n)), done);
    expect(ran).toEqual([]);
    // A period with 10 ms left, then 3 ms: two jobs, then a new period is asked for.
    let remaining = [10, 3];
    idle.periods.shift()?.({ timeRemaining: () => remaining.shift() ?? 0 });
    expect(ran).toEqual([1, 2]);
    expect(done).not.toHaveBeenCalled();
    remaining = [];
    while (idle.periods.length > 0) idle.periods.shift()?.({ timeRemaining: () => 0 });
    expect(ran).toEqual([1, 2, 3, 4, 5]);
    expect(done).toHaveBeenCalledTimes(1);
  });

  it('keeps going after a job throws (warm-up work is optional)', () => {
    const idle = idleWindow();
    vi.stubGlobal('window', idle.window);
    const ran: string[] = [];
    const done = vi.fn();
    runWhenIdle([() => ran.push('a'), () => { throw new Error('boom'); }, () => ran.push('c')], done);
    while (idle.periods.length > 0) idle.periods.shift()?.({ timeRemaining: () => 50 });
    expect(ran).toEqual(['a', 'c']);
    expect(done).toHaveBeenCalledTimes(1);
  });

  it('falls back to one job per timeout where there is no requestIdleCallback (Safari)', () => {
    vi.useFakeTimers();
    vi.stubGlobal('window', { setTimeout: (f: () => void, ms: number) => setTimeout(f, ms) });
    const ran: number[] = [];
    const done = vi.fn();
    runWhenIdle([() => ran.push(1), () => ran.push(2)], done);
    vi.advanceTimersByTime(50);
    expect(ran).toEqual([1]);
    vi.advanceTimersByTime(100);
    expect(ran).toEqual([1, 2]);
    expect(done).toHaveBeenCalledTimes(1);
  });
});
