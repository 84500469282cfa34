// Runs a list of small jobs in the browser's idle time, a few per idle period, never delaying a frame or an input.

type IdleDeadline = { timeRemaining: () => number };
type IdleWindow = { requestIdleCallback?: (cb: (deadline: IdleDeadline) => void) => number };

/** `onDone` runs after the last job (the browser benchmark waits for it: a student's first drag comes after load). */
export function runWhenIdle(jobs: readonly (() => unknown)[], onDone?: () => void): void {
  let next = 0;
  const idle = (window as unknown as IdleWindow).requestIdleCallback?.bind(window);
  const schedule = (): void => {
    // Safari has no requestIdleCallback: a short timeout between single jobs is the polite substitute.
    // No timeout: a job must never be forced into a busy moment (a drag); if the page is never idle, it waits.
    if (idle) idle(run);
    else window.setTimeout(() => {
      run({ timeRemaining: () => 0 });
    }, 50);
  };
  const run = (deadline: IdleDeadline): void => {
    do {
      const job = jobs[next++];
      if (!job) {
        onDone?.();
        return;
      }
      try {
        job();
      } catch {
        // A warm-up job is optional work: a failure must never reach the page (the real paths report their own).
      }
    } while (deadline.timeRemaining() > 4);
    schedule();
  };
  schedule();
}
