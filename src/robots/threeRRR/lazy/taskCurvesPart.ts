// Lazy part: the 3RRR's type-2 singular curves on p1 (issue 11 §1) — where det A = 0 for the drawn φ and working modes, red dashed — through the shared task-curves machinery (src/lazy/taskCurves.ts), in a worker (this same file run as a classic worker) where one can run; loaded when inverse mode is first shown or the legend asks for them in forward mode.
import type { Sign, ThreeRRRGeometry, Vec2 } from '../../../core';
import { threeRRRTaskSingularCurves } from '../../../core/threeRRR/threeRRRTaskSingular';
import { serveTaskCurves, taskCurvesOf, type TaskCurves } from '../../../lazy/taskCurves';
import type { ThreeRRRModel } from '../model/ThreeRRRModel';

export type { TaskCurves } from '../../../lazy/taskCurves';

type Key = { g: ThreeRRRGeometry; phi: number; wm: readonly [Sign, Sign, Sign] };

const solve = (k: Key): Vec2[][] => threeRRRTaskSingularCurves(k.g, k.phi, [k.wm[0], k.wm[1], k.wm[2]]);

/**
 * This part's own classic script, read while it runs (a build loads it with a script element), so a worker can run the
 * same file; null in dev, where the part is a module (the curves are then solved on the main thread).
 */
const OWN_URL = typeof document === 'undefined' ? null : ((document.currentScript as HTMLScriptElement | null)?.src ?? null);

serveTaskCurves(solve);

/** The page lends p1's element (data-task-curves holds the count, for tests) and its curves layer's invalidation. */
export function createTaskCurves(model: ThreeRRRModel, element: HTMLElement, invalidateCurves: () => void, workerUrl: string | null = OWN_URL): TaskCurves {
  return taskCurvesOf<Key>(
    {
      inverse: () => model.state.mode === 'ik',
      // φ and working modes of the drawn posture: the target in inverse mode, the chosen real root in forward mode.
      current: () => {
        const p = model.posture;
        const wm = model.state.mode === 'ik' ? model.state.workingModes : p.workingModes;
        const phi = model.state.mode === 'ik' ? model.state.target.phi : p.pose?.phi;
        return phi !== undefined && wm ? { g: model.state.geometry, phi, wm: [wm[0], wm[1], wm[2]] } : null;
      },
      same: (a, b) => a.g === b.g && a.phi === b.phi && a.wm[0] === b.wm[0] && a.wm[1] === b.wm[1] && a.wm[2] === b.wm[2],
      solve,
    },
    element,
    invalidateCurves,
    workerUrl,
  );
}
