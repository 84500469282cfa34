// Lazy part: the 3-RPR's type-2 singular curves on p1 (issue 22) — B1 where the three leg lines meet in a point or are parallel at the drawn φ, inside the workspace, red dashed — through the shared task-curves machinery, in a worker (this same file run as a classic worker) where one can run.
import type { ThreeRPRGeometry, Vec2 } from '../../../core';
import { threeRPRTaskSingularCurves } from '../../../core/threeRPR/threeRPRTaskSingular';
import { serveTaskCurves, taskCurvesOf, type TaskCurves } from '../../../lazy/taskCurves';
import type { ThreeRPRModel } from '../model/ThreeRPRModel';

type Key = { g: ThreeRPRGeometry; phi: number };

const solve = (k: Key): Vec2[][] => threeRPRTaskSingularCurves(k.g, k.phi);

/** This part's own classic script (a build loads it with a script element), so a worker can run the same file; null in dev. */
const OWN_URL = typeof document === 'undefined' ? null : ((document.currentScript as HTMLScriptElement | null)?.src ?? null);

serveTaskCurves(solve);

/** The page lends p1's element (data-task-curves holds the count, for tests) and its curves layer's invalidation. */
export function createTaskCurves(model: ThreeRPRModel, element: HTMLElement, invalidateCurves: () => void, workerUrl: string | null = OWN_URL): TaskCurves {
  return taskCurvesOf<Key>(
    {
      inverse: () => model.state.mode === 'ik',
      // The 3-RPR has no working modes: the curves depend on the design and the drawn φ only (the target's in inverse
      // mode, the chosen real root's in forward mode).
      current: () => {
        const phi = model.state.mode === 'ik' ? model.state.target.phi : model.posture.pose?.phi;
        return phi === undefined ? null : { g: model.state.geometry, phi };
      },
      same: (a, b) => a.g === b.g && a.phi === b.phi,
      solve,
    },
    element,
    invalidateCurves,
    workerUrl,
  );
}
