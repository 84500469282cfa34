// p1's hook for the 3-RPR's type-2 singular curves: loads the lazy part threeRPRTaskCurves when they are first wanted (inverse mode, or the legend's switch in forward mode) and passes it every change.
import type { TaskCurves } from '../../../lazy/taskCurves';
import type { CanvasPanel } from '../../../view/CanvasPanel';
import { loadPart } from '../../../view/robotKit';
import type { ThreeRPRModel } from '../model/ThreeRPRModel';

export type TaskCurvesLayer = Pick<TaskCurves, 'draw' | 'update' | 'setShownInForward'> & { readonly shownInForward: boolean };

export function taskCurvesLayer(model: ThreeRPRModel, panel: CanvasPanel): TaskCurvesLayer {
  let part: TaskCurves | null = null;
  let loading = false;
  let shownInForward = false;
  const ensure = (): void => {
    if (part || loading || (model.state.mode !== 'ik' && !shownInForward)) return;
    loading = true;
    loadPart('threeRPRTaskCurves')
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
