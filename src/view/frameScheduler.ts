// One requestAnimationFrame loop for the page: changes mark work dirty, the next frame does it once; input handling time is measured with it.

type FrameTask = () => void;

const pending = new Set<FrameTask>();
let scheduled = false;
let frameListener: ((ms: number) => void) | null = null;
/** Main-thread time spent handling input since the last frame (counted into that frame's work). */
let inputWork = 0;

/** Runs `task` on the next animation frame; asking twice before it runs does it once. */
export function requestFrame(task: FrameTask): void {
  pending.add(task);
  if (scheduled) return;
  scheduled = true;
  requestAnimationFrame(runFrame);
}

/** Runs an input handler, counting its time into the next frame's work when a benchmark listens. */
export function timedInput(handler: () => void): void {
  if (!frameListener) {
    handler();
    return;
  }
  const start = performance.now();
  handler();
  inputWork += performance.now() - start;
}

function runFrame(): void {
  scheduled = false;
  const start = performance.now();
  const tasks = [...pending];
  pending.clear();
  for (const task of tasks) task();
  if (frameListener) {
    frameListener(performance.now() - start + inputWork);
    inputWork = 0;
  }
}

/** Reports the main-thread work of each frame, input handling included (used by the browser benchmark). */
export function onFrameWork(listener: ((ms: number) => void) | null): void {
  frameListener = listener;
}
