// Lazy part: the 3RRR's type-2 singular curves on p1 (issue 11 §1) — where det A = 0 for the drawn φ and working modes, red dashed — recomputed only when φ, the design or the working modes change, in a worker (this same file run as a classic worker) where one can run; loaded when inverse mode is first shown or the legend asks for them in forward mode.
//
// The curves live on p1's curves layer (retained SVG), never on the per-frame layer. While a drag changes φ or the design
// they are recomputed at most every DRAFT_INTERVAL_MS, and exactly once when the finger lifts. A solve is about 1 ms,
// 4 ms on a throttled phone: on the main thread it cost a B drag (which turns φ) about a millisecond per move, so it
// runs in a worker, one request at a time, the latest state winning; where none can run (a sandboxed frame, dev) it runs
// on the main thread as before.
import type { Sign, ThreeRRRGeometry, Vec2 } from '../../../core';
import { threeRRRTaskSingularCurves } from '../../../core/threeRRR/threeRRRTaskSingular';
import type { ThreeRRRModel } from '../model/ThreeRRRModel';
import { strokePolylines } from '../../../view/draw';
import { NO_DASH, palette, SINGULAR_DASH } from '../../../view/palette';
import { packPolylines, unpackPolylines, type PackedPolylines } from '../../../view/polylinePack';
import type { Sketch } from '../../../view/vectorSketch';
import type { ViewTransform } from '../../../view/ViewTransform';

const DRAFT_INTERVAL_MS = 120;

type Key = { g: ThreeRRRGeometry; phi: number; wm: readonly Sign[] };
type Request = { id: number; g: ThreeRRRGeometry; phi: number; wm: [Sign, Sign, Sign] };
type Reply = { id: number; curves?: PackedPolylines; failed?: true };

const solve = (k: Key): Vec2[][] => threeRRRTaskSingularCurves(k.g, k.phi, [k.wm[0] ?? 1, k.wm[1] ?? 1, k.wm[2] ?? 1]);

/**
 * This part's own classic script, read while it runs (a build loads it with a script element), so a worker can run the
 * same file; null in dev, where the part is a module (the curves are then solved on the main thread).
 */
const OWN_URL = typeof document === 'undefined' ? null : ((document.currentScript as HTMLScriptElement | null)?.src ?? null);

// Run as a classic worker (no document): answer each request with its curves, packed and their buffers transferred.
const workerScope =
  typeof document === 'undefined' && typeof self !== 'undefined'
    ? (self as unknown as { onmessage: unknown; postMessage: (m: Reply, transfer: Transferable[]) => void })
    : null;
if (workerScope) {
  workerScope.onmessage = (e: MessageEvent<Request>) => {
    const { id, g, phi, wm } = e.data;
    try {
      const curves = packPolylines(solve({ g, phi, wm }));
      workerScope.postMessage({ id, curves }, [curves.xy.buffer, curves.lengths.buffer]);
    } catch {
      // A design the core refuses: answered, so the page never waits for curves that will not come.
      workerScope.postMessage({ id, failed: true }, []);
    }
  };
}

export type TaskCurves = {
  /** Draws the curves (on p1's curves layer). */
  draw: (ctx: Sketch, t: ViewTransform) => void;
  /** After every model change; `dragging` says whether a drag is in progress. */
  update: (dragging: boolean) => void;
  /** Shows or hides them in forward mode (the legend's switch); inverse mode always shows them. */
  setShownInForward: (shown: boolean) => void;
};

/** The page lends p1's element (data-task-curves holds the count, for tests) and its curves layer's invalidation. */
export function createTaskCurves(model: ThreeRRRModel, element: HTMLElement, invalidateCurves: () => void, workerUrl: string | null = OWN_URL): TaskCurves {
  let shownInForward = false;
  let curves: Vec2[][] = [];
  /** The state the curves were last asked for (drawn, or on their way from the worker). */
  let key: Key | null = null;
  let computedAt = -Infinity;
  /** The last update's drag flag, for the update a worker's answer makes when the state moved on meanwhile. */
  let lastDragging = false;
  let worker: Worker | null = null;
  /** The id of the request the worker is on (0: none); later states wait for its answer (only the latest matters). */
  let inFlight = 0;
  let nextId = 0;
  let owed = false;
  /** The timer that asks again once a throttled drag's interval is over (the finger may rest meanwhile). */
  let retry: ReturnType<typeof setTimeout> | null = null;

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
  const show = (fresh: Vec2[][]): void => {
    if (fresh.length === 0 && curves.length === 0) {
      element.dataset.taskCurves = '0';
      return;
    }
    curves = fresh;
    publish();
  };
  const recompute = (next: Key | null): void => {
    key = next;
    if (next && worker) {
      if (inFlight !== 0) {
        owed = true;
        return;
      }
      computedAt = performance.now();
      inFlight = ++nextId;
      worker.postMessage({ id: inFlight, g: next.g, phi: next.phi, wm: [next.wm[0] ?? 1, next.wm[1] ?? 1, next.wm[2] ?? 1] } satisfies Request);
      return;
    }
    computedAt = performance.now();
    let fresh: Vec2[][] = [];
    try {
      fresh = next ? solve(next) : [];
    } catch {
      // A design the core refuses (RangeError) has no curves to draw; nothing is thrown into the page.
    }
    show(fresh);
  };
  /** The worker is gone (its script could not load): the main thread takes over from the current state. */
  const dropWorker = (): void => {
    worker?.terminate();
    worker = null;
    inFlight = 0;
    owed = false;
    element.dataset.taskCurvesRoute = 'main';
    key = null;
    update(lastDragging);
  };
  if (workerUrl && typeof Worker !== 'undefined') {
    try {
      worker = new Worker(workerUrl);
      worker.onmessage = (e: MessageEvent<Reply>) => {
        if (e.data.id !== inFlight) return;
        inFlight = 0;
        // Drawn even if the state moved on meanwhile (a draft a moment old beats older curves while a finger drags),
        // but not once they were cleared (hidden, or no posture: key null). A refused design has none.
        if (wanted() && key !== null) show(e.data.curves ? unpackPolylines(e.data.curves) : []);
        if (owed) {
          owed = false;
          key = null;
          update(lastDragging);
        }
      };
      worker.onerror = (e) => {
        e.preventDefault();
        dropWorker();
      };
    } catch {
      // A sandboxed frame refuses workers: the curves are solved on the main thread.
      worker = null;
    }
  }
  element.dataset.taskCurvesRoute = worker ? 'worker' : 'main';

  function update(dragging: boolean): void {
    lastDragging = dragging;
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
    // Draft while dragging: at most one solve per interval, the latest state asked for when it is over even if the
    // finger rests; the drag's end calls update(false) and draws the exact curves.
    const wait = computedAt + DRAFT_INTERVAL_MS - performance.now();
    if (dragging && wait > 0) {
      retry ??= setTimeout(() => {
        retry = null;
        update(lastDragging);
      }, wait);
      return;
    }
    recompute(next);
  }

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
