// One requestAnimationFrame loop for the page: changes mark work dirty, the next frame does it once.

type FrameTask = () => void;

const pending = new Set<FrameTask>();
let scheduled = false;
let frameListener: ((ms: number) => void) | null = null;

/** Runs `task` on the next animation frame; asking twice before it runs does it once. */
export function requestFrame(task: FrameTask): void {
  pending.add(task);
  if (scheduled) return;
  scheduled = true;
  requestAnimationFrame(runFrame);
}

function runFrame(): void {
  scheduled = false;
  const start = performance.now();
  const tasks = [...pending];
  pending.clear();
  for (const task of tasks) task();
  frameListener?.(performance.now() - start);
}

/** Reports the main-thread time of each frame's work (used by the browser benchmark). */
export function onFrameWork(listener: ((ms: number) => void) | null): void {
  frameListener = listener;
}
