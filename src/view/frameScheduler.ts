// One requestAnimationFrame loop for the page: changes mark work dirty, the next frame does it once; input handling time is measured with it.

type FrameTask = () => void;

const pending = new Set<FrameTask>();
let scheduled = false;
let frameListener: ((ms: number) => void) | null = null;
/** Main-thread time spent handling input since the last frame (counted into that frame's work). */
let inputWork = 0;
/** Tasks run in the frame now running: asked again during it, they wait for the next frame (an animation steps once per frame). */
const ranThisFrame = new Set<FrameTask>();
let inFrame = false;

/** Runs `task` on the next animation frame (in this one when asked by a task of this frame); asking twice before it runs does it once. */
export function requestFrame(task: FrameTask): void {
  pending.add(task);
  if (scheduled || inFrame) return;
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
  inFrame = true;
  const start = performance.now();
  try {
    const tasks = [...pending];
    pending.clear();
    for (const task of tasks) {
      ranThisFrame.add(task);
      task();
    }
    // What those tasks asked for (the notice placed once the handles moved, a panel's view listeners) is done in this
    // frame too, not one later: every extra frame costs its own style, layout, paint and commit (issue 9's root tap).
    for (const task of [...pending]) {
      if (ranThisFrame.has(task)) continue;
      pending.delete(task);
      task();
    }
  } finally {
    ranThisFrame.clear();
    inFrame = false;
    if (pending.size > 0) {
      scheduled = true;
      requestAnimationFrame(runFrame);
    }
  }
  if (frameListener) {
    frameListener(performance.now() - start + inputWork);
    inputWork = 0;
  }
}

/** Reports the main-thread work of each frame, input handling included (used by the browser benchmark). */
export function onFrameWork(listener: ((ms: number) => void) | null): void {
  frameListener = listener;
}
