// The type-2 singular curves on p1 of a robot with a platform (the 3RRR's, the 3-RPR's; issue 11 §1, issue 22): recomputed only when what they depend on changes, in a worker (the robot's own part file run as a classic worker) where one can run, else on the main thread.
//
// The curves live on p1's curves layer (retained SVG), never on the per-frame layer. While a drag changes φ or the design
// they are recomputed at most every DRAFT_INTERVAL_MS, and exactly once when the finger lifts. A solve is a few ms,
// more on a throttled phone: on the main thread it cost a drag that turns φ about a millisecond per move, so it runs in
// a worker, one request at a time, the latest state winning. A robot's part gives its solver and what the curves
// depend on (its key); the key travels to the worker as the request's fields, so it must be plain data.
import type { Vec2 } from '../core';
import { strokePolylines } from '../view/draw';
import { NO_DASH, palette, SINGULAR_DASH } from '../view/palette';
import { packPolylines, unpackPolylines, type PackedPolylines } from '../view/polylinePack';
import type { Sketch } from '../view/vectorSketch';
import type { ViewTransform } from '../view/ViewTransform';

const DRAFT_INTERVAL_MS = 120;

type Request<K> = { id: number } & K;
type Reply = { id: number; curves?: PackedPolylines; failed?: true };

/**
 * Run as a classic worker (no document): answers each request with its curves, packed and their buffers transferred.
 * Call it at the top of the robot's part file; on the page it does nothing.
 */
// eslint-disable-next-line @typescript-eslint/no-unnecessary-type-parameters -- K ties the solver to the requests it is sent.
export function serveTaskCurves<K extends object>(solve: (key: K) => Vec2[][]): void {
  const scope =
    typeof document === 'undefined' && typeof self !== 'undefined'
      ? (self as unknown as { onmessage: unknown; postMessage: (m: Reply, transfer: Transferable[]) => void })
      : null;
  if (!scope) return;
  scope.onmessage = (e: MessageEvent<Request<K>>) => {
    const { id, ...key } = e.data;
    try {
      // The request is the key's fields and its id.
      const curves = packPolylines(solve(key as unknown as K));
      scope.postMessage({ id, curves }, [curves.xy.buffer, curves.lengths.buffer]);
    } catch {
      // A design the core refuses: answered, so the page never waits for curves that will not come.
      scope.postMessage({ id, failed: true }, []);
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

/** What the curves of one robot depend on, and how to solve them. */
export type TaskCurvesSource<K> = {
  /** Inverse mode (the curves are always shown there). */
  inverse: () => boolean;
  /** The key of the drawn posture (its φ, design, branches), or null when there is no posture to draw them for. */
  current: () => K | null;
  same: (a: K, b: K) => boolean;
  solve: (key: K) => Vec2[][];
};

/** The page lends p1's element (data-task-curves holds the count, for tests) and its curves layer's invalidation. */
export function taskCurvesOf<K extends object>(source: TaskCurvesSource<K>, element: HTMLElement, invalidateCurves: () => void, workerUrl: string | null): TaskCurves {
  let shownInForward = false;
  let curves: Vec2[][] = [];
  /** The state the curves were last asked for (drawn, or on their way from the worker). */
  let key: K | null = null;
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

  const wanted = (): boolean => source.inverse() || shownInForward;
  const { current, solve } = source;
  const same = (a: K | null, b: K | null): boolean => a === b || (a !== null && b !== null && source.same(a, b));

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
  const recompute = (next: K | null): void => {
    key = next;
    if (next && worker) {
      if (inFlight !== 0) {
        owed = true;
        return;
      }
      computedAt = performance.now();
      inFlight = ++nextId;
      worker.postMessage({ id: inFlight, ...next } satisfies Request<K>);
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
