// p1's hook for a legs-triangle robot's type-2 singular curves (the 3RRR's since issue 11 §1, the 3-RPR's): loads the robot's task-curves part when they are first wanted (inverse mode, or the legend's switch in forward mode) and passes it every change.
import type { KinematicsMode } from '../../model/labTypes';
import type { TaskCurves } from '../../lazy/taskCurves';
import type { CanvasPanel } from '../CanvasPanel';

export type TaskCurvesLayer = Pick<TaskCurves, 'draw' | 'update' | 'setShownInForward'> & { readonly shownInForward: boolean };

/** A robot's task-curves part (src/robots/<robot>/lazy/taskCurvesPart.ts). */
export type TaskCurvesPartModule<M> = { createTaskCurves: (model: M, element: HTMLElement, invalidateCurves: () => void) => TaskCurves };

/** `load`: the robot's part (loadPart of its name). */
export function taskCurvesLayer<M extends { readonly state: { readonly mode: KinematicsMode } }>(model: M, panel: CanvasPanel, load: () => Promise<TaskCurvesPartModule<M>>): TaskCurvesLayer {
  let part: TaskCurves | null = null;
  let loading = false;
  let shownInForward = false;
  const ensure = (): void => {
    if (part || loading || (model.state.mode !== 'ik' && !shownInForward)) return;
    loading = true;
    load()
      .then((p) => {
        part = p.createTaskCurves(model, panel.element, () => {
          panel.invalidateCurves();
        });
        part.setShownInForward(shownInForward);
      })
      .catch(() => {
        // Offline before the part was cached: no curves this time; a later change tries again.
        loading = false;
      });
  };
  return {
    draw: (ctx, t) => part?.draw(ctx, t),
    update: (dragging) => {
      ensure();
      part?.update(dragging);
    },
    setShownInForward: (shown) => {
      shownInForward = shown;
      ensure();
      part?.setShownInForward(shown);
    },
    get shownInForward() {
      return shownInForward;
    },
  };
}
