// Lazy part: the 3RRR's type-2 singular curves on p1 (issue 11 §1) — where det A = 0 for the drawn φ and working modes, red dashed — recomputed only when φ, the design or the working modes change; loaded when inverse mode is first shown or the legend asks for them in forward mode.
//
// The curves live on p1's curves layer (retained SVG), never on the per-frame layer. While a drag changes φ or the design
// they are recomputed at most every DRAFT_INTERVAL_MS (each solve is ~1 ms, the SVG rewrite is the dearer part on a
// phone), and exactly once when the finger lifts.
import type { Sign, ThreeRRRGeometry, Vec2 } from '../core';
import { threeRRRTaskSingularCurves } from '../core/threeRRRTaskSingular';
import type { ThreeRRRModel } from '../model/ThreeRRRModel';
import { strokePolylines } from '../view/draw';
import { NO_DASH, palette, SINGULAR_DASH } from '../view/palette';
import type { Sketch } from '../view/vectorSketch';
import type { ViewTransform } from '../view/ViewTransform';

const DRAFT_INTERVAL_MS = 120;

type Key = { g: ThreeRRRGeometry; phi: number; wm: readonly Sign[] };

export type TaskCurves = {
  /** Draws the curves (on p1's curves layer). */
  draw: (ctx: Sketch, t: ViewTransform) => void;
  /** After every model change; `dragging` says whether a drag is in progress. */
  update: (dragging: boolean) => void;
  /** Shows or hides them in forward mode (the legend's switch); inverse mode always shows them. */
  setShownInForward: (shown: boolean) => void;
};

/** The page lends p1's element (data-task-curves holds the count, for tests) and its curves layer's invalidation. */
export function createTaskCurves(model: ThreeRRRModel, element: HTMLElement, invalidateCurves: () => void): TaskCurves {
  let shownInForward = false;
  let curves: Vec2[][] = [];
  let key: Key | null = null;
  let computedAt = -Infinity;

  const wanted = (): boolean => model.state.mode === 'ik' || shownInForward;
  /** φ and working modes of the drawn posture: the target in inverse mode, the chosen real root in forward mode. */
  const current = (): Key | null => {
    const p = model.posture;
    if (model.state.mode === 'ik') return { g: model.state.geometry, phi: model.state.target.phi, wm: model.state.workingModes };
    return p.pose && p.workingModes ? { g: model.state.geometry, phi: p.pose.phi, wm: p.workingModes } : null;
  };
  const same = (a: Key | null, b: Key | null): boolean =>
    a === b || (a !== null && b !== null && a.g === b.g && a.phi === b.phi && a.wm[0] === b.wm[0] && a.wm[1] === b.wm[1] && a.wm[2] === b.wm[2]);

  const publish = (): void => {
    element.dataset.taskCurves = String(curves.length);
    invalidateCurves();
  };
  const recompute = (next: Key | null): void => {
    key = next;
    computedAt = performance.now();
    const fresh = next ? threeRRRTaskSingularCurves(next.g, next.phi, [next.wm[0] ?? 1, next.wm[1] ?? 1, next.wm[2] ?? 1]) : [];
    if (fresh.length === 0 && curves.length === 0) {
      element.dataset.taskCurves = '0';
      return;
    }
    curves = fresh;
    publish();
  };

  const update = (dragging: boolean): void => {
    if (!wanted()) {
      if (curves.length > 0 || key) {
        curves = [];
        key = null;
        publish();
      }
      return;
    }
    const next = current();
    if (same(next, key)) return;
    // Draft while dragging: at most one solve per interval; the drag's end calls update(false) and draws the exact curves.
    if (dragging && performance.now() - computedAt < DRAFT_INTERVAL_MS) return;
    recompute(next);
  };

  return {
    draw: (ctx, t) => {
      if (curves.length === 0 || !wanted()) return;
      ctx.lineWidth = 2;
      ctx.strokeStyle = palette.singular;
      ctx.setLineDash(SINGULAR_DASH);
      strokePolylines(ctx, t, curves);
      ctx.setLineDash(NO_DASH);
    },
    update,
    setShownInForward: (shown) => {
      shownInForward = shown;
      update(false);
    },
  };
}
