// The joint-space slice of a legs-triangle robot at its fixed third joint (the 3RRR's (θ1, θ2) at θ3, issue 11 §2–3; the 3-RPR's (ρ1, ρ2) at ρ3, issue 22 S6), shared by each robot's lazy slice part (its adapter, sliceRobot.ts, is all a robot adds) — computed in a worker (this same file run as a classic worker) or, where none can run, by the core's resumable slice task in ≤ 4 ms slices between frames, drawn as a count raster (and, zoomed in, a finer one of the visible window, issue 20 §2) plus retained curves and cusps — and the "Go around the cusp" control (planned in cuspPlan.ts, run by cuspRun.ts, told by cuspMessage.ts; issue 20 §1).
//
// A lazy part has its own copy of every module it imports, so everything page-wide (the panel, the frame scheduler,
// the words) comes in through SliceViewDeps. Joint coordinates are the robot's own (radians or lengths).
import { FORWARD_FIELDS, FORWARD_STRIDE } from '../core/legsTriangleForward';
import { stepBudget } from '../core/stepBudget';
import { RasterImage } from '../view/rasterImage';
import { wrapAngle } from '../core/vec';
import type { LegsTriangleText } from '../view/legsTriangle/rootStyle';
import type { SliceWords } from '../i18n/sliceWords';
import type { LegsTriangleModel } from '../model/legsTriangleModel';
import type { CanvasPanel, DrawLayer } from '../view/CanvasPanel';
import type { RootOverlay } from '../view/legsTriangle/complexPlanePanel';
import { axisFont, axisFontPx, inputHandles, labelWidth } from '../view/draw';
import { ANGLE_TICKS, LENGTH_TICKS, valueTicks } from '../view/plotTicks';
import type { Handle } from '../view/Handle';
import type { LegendItem } from '../view/Legend';
import { NO_DASH, palette } from '../view/palette';
import type { Box } from '../view/panelFit';
import type { Sketch } from '../view/vectorSketch';
import type { ViewTransform } from '../view/ViewTransform';
import { cuspOutcome, cuspRefusalMessage, cuspRunMessage, type CuspSpeech, type ExchangedRoots } from './cuspMessage';
import { planCuspRun, type Angles, type CuspPlan } from './cuspPlan';
import { runCuspPlan, type CuspRunResult } from './cuspRun';
import type { SliceBox, SliceData, SliceRobot } from './sliceRobot';

const PI = Math.PI;
/** The fine grid of the count raster, and the coarse one shown first. */
export const SLICE_SIDE = 128;
const COARSE_SIDE = 32;
/** Time a main-thread slice may take between frames (ms), where no worker runs. */
const SLICE_BUDGET_MS = 4;
/** Region shades by real count 0, 2, 4, 6: lighter to darker, so the order also reads in grey; numbers say the count. */
const SHADES: Record<number, [number, number, number]> = { 0: [255, 255, 255], 2: [222, 233, 247], 4: [176, 204, 236], 6: [120, 164, 222] };
const ODD_SHADE: [number, number, number] = [236, 236, 236];

/** Counts on a grid of n columns (and `rows` rows, n by default): entry j·n + i. */
export type SliceCounts = { n: number; rows?: number; counts: Uint8Array };
export type SliceResult<C> = SliceData<C>;
/** A window of the slice's box and the grid of cells over it: nx × ny cells, counted at their centres. */
export type SliceWindow = { x0: number; x1: number; y0: number; y1: number; nx: number; ny: number };
/** What the counting needs of a robot's adapter. */
type SliceSolver<G> = Pick<SliceRobot<G, unknown>, 'forwardInto' | 'box'>;
/** A request to the worker: the slice (g, fixed joint), or the counts of a window of it. */
type Request<G> = { id: number; g: G; fixed: number; window?: SliceWindow };
/** Where the full raster's cells are over this many CSS px on screen, the visible window gets a raster of its own, of cells about WINDOW_CELL_PX. */
const COARSE_CELL_PX = 3;
const WINDOW_CELL_PX = 2;
/** The most cells of a window raster (about 0.15 s of forward solves in a worker on a desktop, 0.6 s on a slow phone). */
const WINDOW_MAX_CELLS = 200 * 200;
/** How long the view must rest after a pan or zoom before the window's raster is computed (ms). */
const WINDOW_SETTLE_MS = 250;

const buffer = new Float64Array(6 * FORWARD_STRIDE);

/** The first joint of column i and the second of row j of a window's grid: the cell centres. */
const windowX = (w: SliceWindow, i: number): number => w.x0 + ((i + 0.5) * (w.x1 - w.x0)) / w.nx;
const windowY = (w: SliceWindow, j: number): number => w.y0 + ((j + 0.5) * (w.y1 - w.y0)) / w.ny;

/** Counts real forward solutions at nodes [k0, k1) of a window's grid (node j·nx + i) into `counts`. */
export function countWindowNodes<G>(robot: SliceSolver<G>, g: G, fixed: number, w: SliceWindow, counts: Uint8Array, k0: number, k1: number): void {
  const forwardInto = robot.forwardInto;
  for (let node = k0; node < k1; node++) {
    const i = node % w.nx;
    const solved = forwardInto(g, windowX(w, i), windowY(w, (node - i) / w.nx), fixed, buffer);
    let count = 0;
    for (let k = 0; k < solved; k++) if (buffer[k * FORWARD_STRIDE + FORWARD_FIELDS.real] === 1) count++;
    counts[node] = count;
  }
}

/**
 * The window of the slice's box a view shows (width × height CSS px) and its grid, or null where the full raster is
 * fine enough already (its cells at most COARSE_CELL_PX on screen) or nothing of the box is in view.
 */
export function sliceWindow(t: ViewTransform, width: number, height: number, box: SliceBox): SliceWindow | null {
  if (((box.xMax - box.xMin) * t.scale) / SLICE_SIDE <= COARSE_CELL_PX) return null;
  const seen = t.visible(width, height);
  const x0 = Math.max(box.xMin, seen.xMin), x1 = Math.min(box.xMax, seen.xMax);
  const y0 = Math.max(box.yMin, seen.yMin), y1 = Math.min(box.yMax, seen.yMax);
  if (!(x1 > x0 && y1 > y0)) return null;
  let nx = Math.ceil(((x1 - x0) * t.scale) / WINDOW_CELL_PX);
  let ny = Math.ceil(((y1 - y0) * t.scale) / WINDOW_CELL_PX);
  const shrink = Math.min(1, Math.sqrt(WINDOW_MAX_CELLS / (nx * ny)));
  nx = Math.max(2, Math.floor(nx * shrink));
  ny = Math.max(2, Math.floor(ny * shrink));
  return { x0, x1, y0, y1, nx, ny };
}

/** A region's number and where it is drawn (joint coordinates). */
type RegionLabel = { x: number; y: number; count: number };

/** The raster's pixels (rows top down) of counts on an nx × ny grid (row j up from the second joint's low end): a shade per count. */
function shades(counts: Uint8Array, nx: number, ny: number): Uint8ClampedArray {
  const rgba = new Uint8ClampedArray(4 * nx * ny);
  for (let j = 0; j < ny; j++) {
    for (let i = 0; i < nx; i++) {
      const shade = SHADES[counts[j * nx + i] as number] ?? ODD_SHADE;
      const o = 4 * ((ny - 1 - j) * nx + i);
      rgba[o] = shade[0];
      rgba[o + 1] = shade[1];
      rgba[o + 2] = shade[2];
      rgba[o + 3] = 255;
    }
  }
  return rgba;
}

/** The whole box as a window of n × n cells: the core's count grid layout (for the 3RRR's square, realCountGridAngle's cell centres, to the bit). */
export const boxWindow = (box: SliceBox, n: number): SliceWindow => ({ x0: box.xMin, x1: box.xMax, y0: box.yMin, y1: box.yMax, nx: n, ny: n });

/** The coarse picture: real forward solutions at the centres of an n × n grid over the box (the core's grid layout). */
function countGrid<G>(robot: SliceSolver<G>, g: G, fixed: number, n: number): SliceCounts {
  const counts = new Uint8Array(n * n);
  countWindowNodes(robot, g, fixed, boxWindow(robot.box(g), n), counts, 0, n * n);
  return { n, counts };
}

/** The whole slice at once (the worker's job): the robot's core slice, its counts on the SLICE_SIDE² grid the curves and cusps are traced from. */
export function computeSlice<G, C>(robot: SliceRobot<G, C>, g: G, fixed: number): SliceResult<C> {
  return robot.slice(g, fixed);
}

/**
 * This part's own classic script, read while it runs (a build loads it with a script element), so the worker can run
 * the same file; null in dev, where the part is a module (the slice is then computed between frames).
 */
const OWN_URL = typeof document === 'undefined' ? null : ((document.currentScript as HTMLScriptElement | null)?.src ?? null);

/**
 * Run as a classic worker (no document), the robot's part answers each request with the coarse counts, then the whole
 * slice; a request with a window, with the counts of the window's grid. Nothing happens on a page.
 */
export function serveSliceWorker<G, C>(robot: SliceRobot<G, C>): void {
  const workerScope = typeof document === 'undefined' && typeof self !== 'undefined' ? (self as unknown as { onmessage: unknown; postMessage: (m: unknown) => void }) : null;
  if (!workerScope) return;
  workerScope.onmessage = (e: MessageEvent<Request<G>>) => {
    const { id, g, fixed, window } = e.data;
    try {
      if (window) {
        const counts = new Uint8Array(window.nx * window.ny);
        countWindowNodes(robot, g, fixed, window, counts, 0, counts.length);
        workerScope.postMessage({ id, window, counts });
        return;
      }
      workerScope.postMessage({ id, coarse: countGrid(robot, g, fixed, COARSE_SIDE) });
      workerScope.postMessage({ id, slice: computeSlice(robot, g, fixed) });
    } catch {
      workerScope.postMessage({ id, failed: true });
    }
  };
}

/** What the page lends the slice view. */
export type SliceViewDeps<G> = {
  model: LegsTriangleModel<G>;
  /** The panel's element (the raster canvas goes into it) and its layers' invalidation. */
  element: HTMLElement;
  invalidateCurves: () => void;
  invalidateDynamic: () => void;
  /** The page's frame scheduler (one requestAnimationFrame loop for the page). */
  requestFrame: (task: () => void) => void;
  /** The classic script of this part, to run as a worker; null where there is none (dev). */
  workerUrl: string | null;
  /** Region labels may be placed only where the panel's corner controls are not. */
  labelFont: () => string;
};

/**
 * Connected regions of equal count (4-neighbours, the square's edges not joined) with the cell nearest each region's
 * centroid. Typed arrays only and no allocation per cell: it runs on the main thread with every new slice (128² cells).
 */
export function regionLabels(s: SliceCounts): { i: number; j: number; count: number }[] {
  const { n, counts } = s;
  const rows = s.rows ?? n;
  const cellsTotal = n * rows;
  const seen = new Uint8Array(cellsTotal);
  const queue = new Int32Array(cellsTotal);
  const labels: { i: number; j: number; count: number }[] = [];
  for (let start = 0; start < cellsTotal; start++) {
    if (seen[start] === 1) continue;
    const count = counts[start] as number;
    let head = 0, tail = 0;
    queue[tail++] = start;
    seen[start] = 1;
    let sumI = 0, sumJ = 0;
    while (head < tail) {
      const c = queue[head++] as number;
      const i = c % n, j = (c - i) / n;
      sumI += i;
      sumJ += j;
      if (i + 1 < n && seen[c + 1] === 0 && counts[c + 1] === count) {
        seen[c + 1] = 1;
        queue[tail++] = c + 1;
      }
      if (i > 0 && seen[c - 1] === 0 && counts[c - 1] === count) {
        seen[c - 1] = 1;
        queue[tail++] = c - 1;
      }
      if (j + 1 < rows && seen[c + n] === 0 && counts[c + n] === count) {
        seen[c + n] = 1;
        queue[tail++] = c + n;
      }
      if (j > 0 && seen[c - n] === 0 && counts[c - n] === count) {
        seen[c - n] = 1;
        queue[tail++] = c - n;
      }
    }
    // Small regions (thin horns) are left to the legend: a number there would hide the curves.
    const size = tail;
    if (size < cellsTotal / 400) continue;
    // The region's cell nearest its centroid (the first of equals in visiting order), so the number sits inside even a curved region.
    const ci = sumI / size, cj = sumJ / size;
    let best = start, bestD = Infinity;
    for (let q = 0; q < size; q++) {
      const c = queue[q] as number;
      const i = c % n, j = (c - i) / n;
      const d = (i - ci) ** 2 + (j - cj) ** 2;
      if (d < bestD) {
        bestD = d;
        best = c;
      }
    }
    labels.push({ i: best % n, j: Math.floor(best / n), count });
  }
  return labels;
}

export type SliceView<C> = {
  /** Draws the curves, cusps and region numbers (retained SVG, redrawn only with a new slice or view), no number under a button. */
  drawCurves: (ctx: Sketch, t: ViewTransform, buttons?: readonly Box[]) => void;
  /** Draws the current point of the slice. */
  drawDynamic: (ctx: Sketch, t: ViewTransform) => void;
  /** Moves the raster image after a pan or zoom. */
  placeRaster: (t: ViewTransform) => void;
  /** After a model change: recomputes the slice when the design or the fixed joint changed. */
  update: () => void;
  /** Draws the cusp loop planned, running or run (null: none), until the design or the fixed joint changes. */
  setLoopMark: (mark: LoopMark | null) => void;
  /** The state for tests: "coarse", "ready", and the slice's counts of curves and cusps. */
  readonly status: string;
  readonly cusps: readonly C[];
};

/** The cusp loop as the slice draws it: the circle in the sense it is (or would be) gone round, the move to its start, where that move fails. */
export type LoopMark = {
  /** The loop's vertices in the sense it is gone round, first = last = its start. */
  loop: readonly Angles[];
  /** The straight move from the press to the loop's start, or null when there is none. */
  approach: readonly Angles[] | null;
  /** Where the shown solution fails on that move (null: it does not). */
  failAt: Angles | null;
  /** The start's label. */
  label: string;
};

/** The colour of the cusp loop's marks, on the slice and on the complex plane. */
const SWAP_COLOUR = '#b4009e';

/** A polyline; on a torus of angles in (−π, π], broken where it wraps, so no line crosses the whole square. */
function polyline(ctx: Sketch, t: ViewTransform, points: readonly Angles[], periodic: boolean): void {
  let last: Angles | null = null;
  for (const p of points) {
    const a: Angles = periodic ? [wrapAngle(p[0]), wrapAngle(p[1])] : p;
    const v = t.toView({ x: a[0], y: a[1] });
    if (!last || (periodic && (Math.abs(a[0] - last[0]) > PI || Math.abs(a[1] - last[1]) > PI))) ctx.moveTo(v.x, v.y);
    else ctx.lineTo(v.x, v.y);
    last = a;
  }
}

/** An arrowhead at view point (x, y) pointing along (dx, dy). */
function arrowhead(ctx: Sketch, x: number, y: number, dx: number, dy: number, size: number): void {
  const n = Math.hypot(dx, dy) || 1;
  const ux = dx / n, uy = dy / n;
  ctx.beginPath();
  ctx.moveTo(x + size * ux, y + size * uy);
  ctx.lineTo(x - size * ux - 0.6 * size * uy, y - size * uy + 0.6 * size * ux);
  ctx.lineTo(x - size * ux + 0.6 * size * uy, y - size * uy - 0.6 * size * ux);
  ctx.closePath();
  ctx.fill();
}

/** The loop on the slice: its circle with two arrows in its sense, a ring at its start (around the yellow point there), the move to it dashed, a cross where that move fails. */
function drawLoopMark(ctx: Sketch, t: ViewTransform, mark: LoopMark, periodic: boolean): void {
  ctx.save();
  ctx.strokeStyle = SWAP_COLOUR;
  ctx.fillStyle = SWAP_COLOUR;
  ctx.lineWidth = 2;
  if (mark.approach) {
    ctx.setLineDash([5, 4]);
    ctx.beginPath();
    polyline(ctx, t, mark.approach, periodic);
    ctx.stroke();
  }
  ctx.setLineDash(NO_DASH);
  ctx.beginPath();
  polyline(ctx, t, mark.loop, periodic);
  ctx.stroke();
  const n = mark.loop.length - 1;
  for (const f of [0.3, 0.8]) {
    const k = Math.min(n - 1, Math.round(f * n));
    const a = mark.loop[k] as Angles, b = mark.loop[k + 1] as Angles;
    // No arrow on a step that wraps round the square.
    if (periodic && (Math.abs(b[0] - a[0]) > PI || Math.abs(b[1] - a[1]) > PI)) continue;
    const va = t.toView({ x: a[0], y: a[1] }), vb = t.toView({ x: b[0], y: b[1] });
    arrowhead(ctx, (va.x + vb.x) / 2, (va.y + vb.y) / 2, vb.x - va.x, vb.y - va.y, 7);
  }
  const start = mark.loop[0] as Angles;
  const s = t.toView({ x: start[0], y: start[1] });
  ctx.beginPath();
  ctx.arc(s.x, s.y, 12, 0, 2 * PI);
  ctx.stroke();
  ctx.font = '700 12px system-ui, sans-serif';
  ctx.textAlign = 'left';
  ctx.textBaseline = 'bottom';
  ctx.fillText(mark.label, s.x + 10, s.y - 10);
  if (mark.failAt) {
    const f = periodic ? t.toView({ x: wrapAngle(mark.failAt[0]), y: wrapAngle(mark.failAt[1]) }) : t.toView({ x: mark.failAt[0], y: mark.failAt[1] });
    ctx.lineWidth = 3;
    ctx.beginPath();
    ctx.moveTo(f.x - 6, f.y - 6);
    ctx.lineTo(f.x + 6, f.y + 6);
    ctx.moveTo(f.x + 6, f.y - 6);
    ctx.lineTo(f.x - 6, f.y + 6);
    ctx.stroke();
  }
  ctx.restore();
}

export function createSliceView<G, C>(robot: SliceRobot<G, C>, deps: SliceViewDeps<G>): SliceView<C> {
  const { model } = deps;
  // Not a 2D canvas: see RasterImage.
  const rasterImage = new RasterImage('slice-raster');
  const raster = rasterImage.element;
  // Under the grid layer (the panel's own background shows around it), so the tick labels stay over the shading when
  // zoomed in (issue 20 §2); under the curves.
  deps.element.querySelector('.panel-grid')?.before(raster);
  let shown: SliceCounts | null = null;
  let curves: [number, number][][] = [];
  let cusps: C[] = [];
  /** The region numbers (model points) of the full raster, and of the window's. */
  let labels: RegionLabel[] = [];
  let windowLabels: RegionLabel[] = [];
  let status = 'loading';
  let key: { g: G; fixed: number } | null = null;
  /** The box's full and coarse windows, of the slice last asked for. */
  let fullWindow = boxWindow(robot.box(model.state.geometry), SLICE_SIDE);
  let coarseWindow = boxWindow(robot.box(model.state.geometry), COARSE_SIDE);
  let nextId = 0;
  let lastTransform: ViewTransform | null = null;
  let loopMark: LoopMark | null = null;
  // Zoomed in, the visible window's own raster over the full one (issue 20 §2), so the shading follows the red curves
  // at every zoom: computed once the view rests, for the slice it was asked for, and kept (with the full raster around
  // it) while a newer one computes.
  const windowImage = new RasterImage('slice-window');
  const windowRaster = windowImage.element;
  windowRaster.hidden = true;
  raster.after(windowRaster);
  let shownWindow: SliceWindow | null = null;
  /** The last window asked for, with the slice it is of: a view that rests asks once. */
  let askedWindow = '';
  let settleTimer: ReturnType<typeof setTimeout> | null = null;

  const paint = (s: SliceCounts): void => {
    shown = s;
    rasterImage.show(shades(s.counts, s.n, s.n), s.n, s.n);
    const n = s.n;
    const w = boxWindow(robot.box(key?.g ?? model.state.geometry), n);
    labels = regionLabels(s).map((l) => ({ x: windowX(w, l.i), y: windowY(w, l.j), count: l.count }));
    if (lastTransform) placeRaster(lastTransform);
  };
  /** Sizes and places a raster over its window. */
  const place = (el: HTMLElement, t: ViewTransform, w: SliceWindow): void => {
    const a = t.toView({ x: w.x0, y: w.y1 });
    const b = t.toView({ x: w.x1, y: w.y0 });
    el.style.left = `${String(a.x)}px`;
    el.style.top = `${String(a.y)}px`;
    el.style.width = `${String(b.x - a.x)}px`;
    el.style.height = `${String(b.y - a.y)}px`;
  };
  const placeRaster = (t: ViewTransform): void => {
    lastTransform = t;
    place(raster, t, fullWindow);
    if (shownWindow) place(windowRaster, t, shownWindow);
    // Not on every frame of a pan or zoom: once the view rests.
    if (settleTimer !== null) clearTimeout(settleTimer);
    settleTimer = setTimeout(askWindow, WINDOW_SETTLE_MS);
  };
  const dropWindow = (): void => {
    shownWindow = null;
    askedWindow = '';
    windowLabels = [];
    windowRaster.hidden = true;
    windowImage.clear();
  };
  /** The window's counts arrived: shown if they are of the current slice and the window last asked for. */
  const showWindow = (id: number, w: SliceWindow, counts: Uint8Array): void => {
    if (id !== nextId || `${String(id)} ${JSON.stringify(w)}` !== askedWindow) return;
    windowImage.show(shades(counts, w.nx, w.ny), w.nx, w.ny);
    shownWindow = w;
    windowRaster.hidden = false;
    windowLabels = regionLabels({ n: w.nx, rows: w.ny, counts }).map((l) => ({ x: windowX(w, l.i), y: windowY(w, l.j), count: l.count }));
    deps.element.dataset.sliceWindow = `${String(w.x0)} ${String(w.x1)} ${String(w.y0)} ${String(w.y1)} ${String(w.nx)} ${String(w.ny)}`;
    deps.invalidateCurves();
  };
  /** The view rests: asks for the raster of the window it shows, where the full one is too coarse there. */
  const askWindow = (): void => {
    settleTimer = null;
    const t = lastTransform;
    if (!t || status !== 'ready' || !key) return;
    const r = deps.element.getBoundingClientRect();
    const w = sliceWindow(t, r.width, r.height, robot.box(key.g));
    if (!w) {
      deps.element.dataset.sliceWindow = 'none';
      if (shownWindow) {
        dropWindow();
        deps.invalidateCurves();
      }
      askedWindow = '';
      return;
    }
    const asked = `${String(nextId)} ${JSON.stringify(w)}`;
    if (asked === askedWindow) return;
    askedWindow = asked;
    deps.element.dataset.sliceWindow = 'computing';
    if (worker) worker.postMessage({ id: nextId, g: key.g, fixed: key.fixed, window: w });
    else windowInFrames(nextId, key.g, key.fixed, w);
  };
  const publish = (s: SliceResult<C>): void => {
    paint(s);
    curves = s.curves;
    cusps = s.cusps;
    status = 'ready';
    deps.element.dataset.slice = `ready ${String(curves.length)} ${String(cusps.length)}`;
    deps.invalidateCurves();
  };

  let worker: Worker | null = null;
  /** The request the worker is on (one at a time: a θ3 drag asks every frame, and only the latest matters). */
  let inFlight = 0;
  const ask = (): void => {
    if (!worker || inFlight !== 0 || !key) return;
    inFlight = nextId;
    worker.postMessage({ id: nextId, g: key.g, fixed: key.fixed });
  };
  if (deps.workerUrl && typeof Worker !== 'undefined') {
    try {
      worker = new Worker(deps.workerUrl);
      deps.element.dataset.sliceRoute = 'worker';
      worker.onmessage = (e: MessageEvent<{ id: number; coarse?: SliceCounts; slice?: SliceResult<C>; failed?: boolean; window?: SliceWindow; counts?: Uint8Array }>) => {
        if (e.data.window && e.data.counts) {
          showWindow(e.data.id, e.data.window, e.data.counts);
          return;
        }
        const current = e.data.id === nextId;
        if (e.data.coarse) {
          // A coarse picture of an older request still beats a stale fine one while θ3 is being dragged.
          paint(e.data.coarse);
          if (current && status !== 'ready') {
            status = 'coarse';
            deps.element.dataset.slice = 'coarse';
          }
          deps.invalidateCurves();
          return;
        }
        inFlight = 0;
        if (e.data.slice && current) publish(e.data.slice);
        else if (e.data.failed) worker = null;
        // The design or θ3 moved on meanwhile: ask again for the latest.
        if (!current) ask();
      };
      worker.onerror = () => {
        // A worker that cannot run here (a blocked script): the main-thread slices take over.
        worker = null;
        deps.element.dataset.sliceRoute = 'frames';
        key = null;
        askedWindow = '';
        update();
      };
    } catch {
      // A sandboxed frame refuses workers: computed in time slices below.
      worker = null;
    }
  }
  if (!worker) deps.element.dataset.sliceRoute = 'frames';

  /**
   * Main-thread route: the coarse grid first, then the whole slice (counts, curves, cusps) by a resumable core task,
   * at most SLICE_BUDGET_MS of it per frame; the longest slice is kept for tests (data-slice-max-ms).
   */
  let longestSlice = 0;
  const sliced = (id: number, g: G, fixed: number): void => {
    const task = robot.sliceTask(g, fixed);
    const coarse: SliceCounts = { n: COARSE_SIDE, counts: new Uint8Array(COARSE_SIDE * COARSE_SIDE) };
    // A coarse picture of an older request still shown is kept while the fine one is computed.
    let coarseAt = status === 'coarse' ? coarse.counts.length : 0;
    // Stops before a step that would pass the budget (0.5 ms kept for the frame's own work), judged by the longest step
    // of the frame's run so far (see stepBudget).
    const budget = stepBudget(SLICE_BUDGET_MS - 0.5, () => performance.now());
    const over = budget.stop;
    const step = (): void => {
      if (id !== nextId) return;
      const start = performance.now();
      budget.begin();
      if (coarseAt < coarse.counts.length) {
        do {
          countWindowNodes(robot, g, fixed, coarseWindow, coarse.counts, coarseAt, Math.min(coarse.counts.length, coarseAt + 4));
          coarseAt += 4;
        } while (coarseAt < coarse.counts.length && !over());
        if (coarseAt >= coarse.counts.length) {
          paint(coarse);
          status = 'coarse';
          deps.element.dataset.slice = 'coarse';
          deps.invalidateCurves();
        }
      } else {
        const done = task.run(over);
        if (done) publish(done);
      }
      longestSlice = Math.max(longestSlice, performance.now() - start);
      deps.element.dataset.sliceMaxMs = longestSlice.toFixed(2);
      if (task.done) return;
      setTimeout(() => {
        deps.requestFrame(step);
      }, 0);
    };
    deps.requestFrame(step);
  };

  /** The window's counts where no worker runs: a few nodes at a time, at most SLICE_BUDGET_MS of them per frame. */
  const windowInFrames = (id: number, g: G, fixed: number, w: SliceWindow): void => {
    const counts = new Uint8Array(w.nx * w.ny);
    const asked = askedWindow;
    const budget = stepBudget(SLICE_BUDGET_MS - 0.5, () => performance.now());
    let at = 0;
    const step = (): void => {
      // A newer window or slice was asked for meanwhile.
      if (asked !== askedWindow) return;
      budget.begin();
      do {
        countWindowNodes(robot, g, fixed, w, counts, at, Math.min(counts.length, at + 8));
        at += 8;
      } while (at < counts.length && !budget.stop());
      if (at >= counts.length) showWindow(id, w, counts);
      else
        setTimeout(() => {
          deps.requestFrame(step);
        }, 0);
    };
    deps.requestFrame(step);
  };

  const update = (): void => {
    const g = model.state.geometry;
    const fixed = model.joints[2];
    if (key && key.g === g && key.fixed === fixed) return;
    key = { g, fixed };
    const box = robot.box(g);
    fullWindow = boxWindow(box, SLICE_SIDE);
    coarseWindow = boxWindow(box, COARSE_SIDE);
    // Another slice: the loop drawn belongs to the old one.
    loopMark = null;
    // Another slice: the window's raster is of the old one (the full raster shows until the new window's is computed).
    dropWindow();
    const id = ++nextId;
    status = status === 'ready' ? 'stale' : status;
    if (worker) ask();
    else sliced(id, g, fixed);
  };

  return {
    drawCurves: (ctx, t, buttons) => {
      placeRaster(t);
      if (shown) {
        // Region numbers: the count of real solutions, so the shading is not told by colour alone. Zoomed in, the
        // window's (placed in the regions it shows), and the full raster's outside it; none under a button.
        ctx.font = deps.labelFont();
        ctx.fillStyle = palette.text;
        ctx.textAlign = 'center';
        ctx.textBaseline = 'middle';
        const w = shownWindow;
        const outside = (l: RegionLabel): boolean => !w || l.x < w.x0 || l.x > w.x1 || l.y < w.y0 || l.y > w.y1;
        for (const l of [...windowLabels, ...labels.filter(outside)]) {
          const v = t.toView(l);
          if (!buttons?.some((b) => v.x > b.x0 - 8 && v.x < b.x1 + 8 && v.y > b.y0 - 10 && v.y < b.y1 + 10)) ctx.fillText(String(l.count), v.x, v.y);
        }
      }
      ctx.lineWidth = 2;
      ctx.strokeStyle = palette.singular;
      ctx.setLineDash(NO_DASH);
      ctx.beginPath();
      for (const line of curves) {
        line.forEach(([x, y], i) => {
          const v = t.toView({ x, y });
          if (i === 0) ctx.moveTo(v.x, v.y);
          else ctx.lineTo(v.x, v.y);
        });
      }
      ctx.stroke();
      // Cusps: a black diamond with a white edge, drawn over the curves.
      ctx.lineWidth = 1.5;
      ctx.strokeStyle = '#ffffff';
      ctx.fillStyle = '#000000';
      for (const c of cusps) {
        const [a, b] = robot.cuspAt(c);
        const v = t.toView({ x: a, y: b });
        ctx.beginPath();
        ctx.moveTo(v.x, v.y - 7);
        ctx.lineTo(v.x + 7, v.y);
        ctx.lineTo(v.x, v.y + 7);
        ctx.lineTo(v.x - 7, v.y);
        ctx.closePath();
        ctx.fill();
        ctx.stroke();
      }
      if (loopMark) drawLoopMark(ctx, t, loopMark, robot.periodic);
    },
    drawDynamic: (ctx, t) => {
      const [t1, t2] = model.joints;
      inputHandles(ctx, t, [{ x: t1, y: t2 }], 8);
    },
    placeRaster,
    update,
    setLoopMark: (mark) => {
      loopMark = mark;
      deps.invalidateCurves();
    },
    get status() {
      return status;
    },
    get cusps() {
      return cusps;
    },
  };
}

/** What the page lends the slice panel: its page-wide classes and scheduler, and its words. */
export type SlicePanelDeps<G> = {
  model: LegsTriangleModel<G>;
  language: 'en' | 'es';
  /** The page's catalogue, for the words it already has (reset view, the switch back, the 3RRR's drag hint). */
  text: LegsTriangleText;
  CanvasPanel: typeof CanvasPanel;
  Handle: typeof Handle;
  addLegend: (panel: CanvasPanel, items: readonly LegendItem[]) => HTMLElement;
  requestFrame: (task: () => void) => void;
  onDrag: (active: boolean) => void;
  onShowComplex: () => void;
  /** The notice the cusp loop leaves (null: none), said while `holds()` (the state is still the one it speaks of). */
  onCuspRun: (notice: CuspNotice | null) => void;
  /** Draws over the complex plane's roots (null: nothing). */
  setComplexOverlay: (layer: RootOverlay | null) => void;
  /** withComplex() changed (the window was resized): the page places p2's views again. */
  onLayoutChange: () => void;
  /** Drawn over the slice's moving layer: issue 13's forward path, projected on (θ1, θ2). */
  pathLayer?: DrawLayer;
};

export type CuspNotice = { text: string; holds: () => boolean };

/** `withComplex`: the screen has room for the complex plane above the slice (a desktop's side column). */
export type SliceParts = { element: HTMLElement; update: () => void; withComplex: () => boolean };

/** What a robot's slice part exports (src/robots/<robot>/lazy/slicePart.ts: slicePart(its adapter)). */
export type SlicePartModule<G> = { createSlicePanel: (deps: SlicePanelDeps<G>) => SliceParts };

/** A robot's slice part: its panel for the page, and (run as a worker) the slice's computing. */
export function slicePart<G, C>(robot: SliceRobot<G, C>): SlicePartModule<G> {
  serveSliceWorker(robot);
  return { createSlicePanel: (deps) => createSlicePanel(robot, deps) };
}

/** Screens where p2 shows the complex plane above the slice (SLICE_CSS sizes the two there), so its discs show the cusp loop's swap as it runs. */
const BOTH_VIEWS = '(min-width: 1100px) and (min-height: 700px)';

const clamp = (v: number, lo: number, hi: number): number => Math.max(lo, Math.min(hi, v));

function button(label: string, className: string, onClick: () => void): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.className = className;
  b.textContent = label;
  b.addEventListener('click', onClick);
  return b;
}

const SVG = 'http://www.w3.org/2000/svg';

/** A 28×14 legend sample drawn as the panel draws it: the four shades, a curve, a cusp. */
function legendSample(kind: 'regions' | 'curve' | 'cusp' | 'loop'): SVGElement {
  const el = (name: string, attrs: Record<string, string>): SVGElement => {
    const e = document.createElementNS(SVG, name);
    for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
    return e;
  };
  const box = el('svg', { width: '28', height: '14', viewBox: '0 0 28 14', 'aria-hidden': 'true', focusable: 'false' });
  if (kind === 'regions') {
    [0, 2, 4, 6].forEach((count, i) => {
      const [r, g, b] = SHADES[count] ?? ODD_SHADE;
      box.append(el('rect', { x: String(i * 7), y: '1', width: '7', height: '12', fill: `rgb(${String(r)},${String(g)},${String(b)})`, stroke: '#767f92', 'stroke-width': '0.5' }));
    });
  } else if (kind === 'curve') box.append(el('line', { x1: '2', y1: '7', x2: '26', y2: '7', stroke: palette.singular, 'stroke-width': '2' }));
  else if (kind === 'loop') {
    box.append(
      el('path', { d: 'M6 9 L3 7 L3 11 Z', fill: SWAP_COLOUR }),
      el('circle', { cx: '14', cy: '7', r: '5', fill: 'none', stroke: SWAP_COLOUR, 'stroke-width': '1.6' }),
      el('line', { x1: '19', y1: '7', x2: '27', y2: '7', stroke: SWAP_COLOUR, 'stroke-width': '1.6', 'stroke-dasharray': '2 1.5' }),
    );
  }
  else box.append(el('path', { d: 'M14 1 L20 7 L14 13 L8 7 Z', fill: '#000000', stroke: '#ffffff', 'stroke-width': '1.2' }));
  return box;
}

/** Styles only the slice panel needs, added with it (kept out of the first load's stylesheet). */
const SLICE_CSS =
  '.slice-raster,.slice-window{position:absolute;image-rendering:pixelated;pointer-events:none}' +
  '.p2-switch:disabled{opacity:.6;cursor:progress}.panel-slice[hidden]{display:none}' +
  // The buttons (issue 20 §2): Legend and the switch back to the φ plane top left, reset view top right, the cusp loop
  // bottom right, or top right beside reset view where the row has room for all four (the square then loses no height).
  '.panel-slice .legend{display:flex;flex-wrap:wrap;gap:0 6px;align-items:flex-start}.panel-slice .legend-list{order:1;flex-basis:100%}' +
  '.legend .p2-switch{position:static}.p2-switch.cusp-go{top:auto;left:auto;right:6px;bottom:6px}' +
  '.panel-slice{container-type:inline-size}@container (min-width:400px){.p2-switch.cusp-go{top:8px;bottom:auto;right:calc(var(--touch) + 14px)}}' +
  // A phone: the square takes the full width (over 300 px on a 390 px phone), the buttons their rows above and below.
  '@media (max-width:599px) and (min-height:641px){.panel-slice{aspect-ratio:.83}}' +
  // A short screen (an embedded 320×480 frame) shows p2 on its own tab: the slice takes more of the height there.
  '@media (max-width:599px) and (max-height:640px){.panel-slice{height:min(58svh,300px)}}' +
  // Where both views show (BOTH_VIEWS), p2's two views get a column of their own, the complex plane above the slice,
  // and the mode and values another beside it: the square is over 300 px from 1280×800 and 1366×768 up and the
  // solution line stays in view.
  '@media (min-width:1100px) and (min-height:700px){' +
  '.lab-side:has(>.p2-with-slice){width:auto;display:grid;grid-template:auto minmax(0,1fr)/clamp(400px,30vw,560px) 250px;gap:6px 8px;align-items:stretch}' +
  '.lab-side:has(>.p2-with-slice)>.lab-controls{display:flex;grid-area:1/2/3/3}.lab-side:has(>.p2-with-slice)>.panel-complex{grid-column:1}' +
  '.panel-complex.p2-with-slice{flex:none;min-height:0;aspect-ratio:1.7;max-height:38svh}.panel-slice{min-height:0}}';

/**
 * The cusp loop's marks on the complex plane: where the tracked root started (once the loop's start is reached) and,
 * once the loop is over, whether the state is still its end (the marks are drawn only while it is).
 */
type SwapMarks = { startPhi: number | null; ended: (() => boolean) | null };

/**
 * The before/after of the cusp loop over the complex plane's roots. While the loop runs, a dashed square where the
 * tracked root stood; once it is over (and as long as the cranks stay where it ended), the dashed square on the disc
 * that now stands there ("before": the tracked root was that solution) and a ring on the tracked root's disc ("after"),
 * with an arrow from one to the other.
 */
function swapMarksLayer(model: LegsTriangleModel<unknown>, words: SliceWords, marks: SwapMarks): RootOverlay {
  return (ctx, t, disc) => {
    const start = marks.startPhi;
    const end = marks.ended;
    if (start === null || !Number.isFinite(start)) return;
    if (end && !end()) return;
    const chosen = model.chosenRoot;
    // The real root now where the tracked one started (the same angles have the same solutions).
    let here: number | null = null;
    if (end) {
      let best = 1e-3;
      for (const r of model.roots) {
        const d = Math.abs(wrapAngle(r.phi.re - start));
        if (r.real && r.slot !== chosen?.slot && d < best) {
          best = d;
          here = r.slot;
        }
      }
    }
    const a = (here !== null ? disc(here) : null) ?? t.toView({ x: wrapAngle(start), y: 0 });
    const b = end && chosen?.real ? disc(chosen.slot) : null;
    ctx.save();
    ctx.strokeStyle = SWAP_COLOUR;
    ctx.fillStyle = SWAP_COLOUR;
    ctx.lineWidth = 2.5;
    ctx.setLineDash([4, 3]);
    ctx.strokeRect(a.x - 15, a.y - 15, 30, 30);
    ctx.setLineDash(NO_DASH);
    ctx.font = '700 12px system-ui, sans-serif';
    ctx.textBaseline = 'bottom';
    // Labels above, each pushed outward: the two discs may be side by side.
    const leftFirst = !b || a.x <= b.x;
    ctx.textAlign = b ? (leftFirst ? 'right' : 'left') : 'center';
    ctx.fillText(words.swapBefore, a.x + (b ? (leftFirst ? 6 : -6) : 0), a.y - 18);
    if (b) {
      ctx.beginPath();
      ctx.arc(b.x, b.y, 17, 0, 2 * PI);
      ctx.stroke();
      ctx.textAlign = leftFirst ? 'left' : 'right';
      ctx.fillText(words.swapAfter, b.x + (leftFirst ? -6 : 6), b.y - 20);
      // The arrow: an arc below the discs from before to after.
      const cx = (a.x + b.x) / 2, cy = Math.max(a.y, b.y) + 34 + 0.15 * Math.abs(b.x - a.x);
      const at = (u: number): { x: number; y: number } => ({
        x: (1 - u) * (1 - u) * a.x + 2 * u * (1 - u) * cx + u * u * b.x,
        y: (1 - u) * (1 - u) * (a.y + 16) + 2 * u * (1 - u) * cy + u * u * (b.y + 18),
      });
      ctx.lineWidth = 2;
      ctx.beginPath();
      for (let k = 0; k <= 16; k++) {
        const p = at(k / 16);
        if (k === 0) ctx.moveTo(p.x, p.y);
        else ctx.lineTo(p.x, p.y);
      }
      ctx.stroke();
      const tip = at(1), back = at(0.85);
      const dx = tip.x - back.x, dy = tip.y - back.y, n = Math.hypot(dx, dy) || 1;
      const ux = dx / n, uy = dy / n;
      ctx.beginPath();
      ctx.moveTo(tip.x, tip.y);
      ctx.lineTo(tip.x - 9 * ux - 5 * uy, tip.y - 9 * uy + 5 * ux);
      ctx.lineTo(tip.x - 9 * ux + 5 * uy, tip.y - 9 * uy - 5 * ux);
      ctx.closePath();
      ctx.fill();
    }
    ctx.restore();
  };
}

/** The slice panel of p2: the page's CanvasPanel with this part's drawing, the slice point's handle (the 3RRR's θ1θ2), its legend and buttons. */
export function createSlicePanel<G, C>(robot: SliceRobot<G, C>, deps: SlicePanelDeps<G>): SliceParts {
  const { model } = deps;
  const words: SliceWords = robot.words[deps.language];
  const ticks = robot.ticks === 'angle' ? ANGLE_TICKS : LENGTH_TICKS;
  const box = (): SliceBox => robot.box(model.state.geometry);
  const style = document.createElement('style');
  style.textContent = SLICE_CSS;
  document.head.append(style);
  const holder: { view: SliceView<C> | null; handle: Handle | null } = { view: null, handle: null };
  const roomForBoth = typeof matchMedia === 'function' ? matchMedia(BOTH_VIEWS) : null;
  roomForBoth?.addEventListener('change', deps.onLayoutChange);
  const withComplex = (): boolean => roomForBoth?.matches === true;
  const panel = new deps.CanvasPanel({
    className: 'panel-complex panel-slice',
    label: words.slicePanel,
    zoomable: true,
    resetLabel: deps.text.resetView,
    // The cusp loop's window when it is being shown, else the slice's box.
    home: box,
    // The tick labels' room around the box (its buttons never cover them, issue 20 §2).
    room: () => {
      const px = axisFontPx();
      return { left: labelWidth(ticks.widest, px) + 8, right: labelWidth(ticks.widest.replace('−', ''), px) / 2, top: 4, bottom: px + 6 };
    },
    onViewChange: () => {
      holder.handle?.refresh();
    },
    // No background fill: the panel's own (the same colour) shows, and the count raster under this layer (see createSliceView).
    drawStatic: (ctx, t, w, h, buttons) => {
      valueTicks(ctx, t, w, h, buttons, box(), robot.axisNames, ticks);
    },
    drawCurves: (ctx, t, _w, _h, buttons) => holder.view?.drawCurves(ctx, t, buttons),
    drawDynamic: (ctx, t, w, h) => {
      holder.view?.drawDynamic(ctx, t);
      deps.pathLayer?.(ctx, t, w, h);
    },
  });
  const view = createSliceView(robot, {
    model,
    element: panel.element,
    invalidateCurves: () => {
      panel.invalidateCurves();
    },
    invalidateDynamic: () => {
      panel.invalidateDynamic();
    },
    requestFrame: deps.requestFrame,
    workerUrl: OWN_URL,
    labelFont: axisFont,
  });
  holder.view = view;
  const handle = new deps.Handle(panel, {
    name: robot.handleName,
    position: () => ({ x: model.joints[0], y: model.joints[1] }),
    role: () => (model.state.mode === 'fk' ? 'drag' : 'inactive'),
    hint: () => robot.dragHint(deps.text, deps.language),
    drag: (q) => {
      const b = box();
      model.setJoints([clamp(q.x, b.xMin, b.xMax), clamp(q.y, b.yMin, b.yMax), model.joints[2]]);
    },
    nudge: (dx, dy, fine) => {
      const d = robot.nudge(model.state.geometry, fine);
      const t = model.joints;
      model.setJoints([t[0] + dx * d, t[1] + dy * d, t[2]]);
    },
    dragState: deps.onDrag,
  });
  holder.handle = handle;
  const go = button(words.goAroundCusp, 'p2-switch cusp-go', () => {
    cusp.press();
  });
  /**
   * Brings the cusp loop into view when it is drawn small (a whole slice shows an 8° loop a few px across) or off
   * screen: the panel fits a window about it once and keeps it as a chosen view (a later refit, as when the notice
   * makes room, would undo it otherwise); the fit button then shows the whole slice again.
   */
  const showLoop = (points: readonly Angles[], radius: number): void => {
    const t = panel.transform;
    const seen = t.visible(panel.width, panel.height);
    let xMin = Infinity, xMax = -Infinity, yMin = Infinity, yMax = -Infinity;
    for (const [a, b] of points) {
      xMin = Math.min(xMin, a);
      xMax = Math.max(xMax, a);
      yMin = Math.min(yMin, b);
      yMax = Math.max(yMax, b);
    }
    const inView = xMin >= seen.xMin && xMax <= seen.xMax && yMin >= seen.yMin && yMax <= seen.yMax;
    if (inView && radius * t.scale >= LOOP_MIN_PX) return;
    // At least three loop diameters across, so the horn and the curves crossed show; more room below for the buttons.
    const side = Math.max(xMax - xMin, yMax - yMin, 6 * radius);
    const cx = (xMin + xMax) / 2, cy = (yMin + yMax) / 2;
    panel.showBounds({ xMin: cx - 0.7 * side, xMax: cx + 0.7 * side, yMin: cy - 0.95 * side, yMax: cy + 0.7 * side });
  };
  const cusp = cuspControl({ robot, model, words, language: deps.language, element: panel.element, go, view, handle, deps, withComplex, showLoop });
  panel.element.append(go);
  const legend = deps.addLegend(panel, [
    { kind: 'input', label: words.legendRegions, sample: () => legendSample('regions') },
    { kind: 'input', label: words.legendSliceCurve, sample: () => legendSample('curve') },
    { kind: 'input', label: words.legendCusp, sample: () => legendSample('cusp') },
    { kind: 'input', label: words.legendPoint },
    { kind: 'input', label: words.legendLoop, sample: () => legendSample('loop') },
  ]);
  // The switch back to the φ plane sits beside the Legend button: one row of buttons above the square (issue 20 §2).
  legend.append(button(deps.text.showComplexPlane, 'p2-switch', deps.onShowComplex));
  view.update();
  return {
    element: panel.element,
    update: () => {
      view.update();
      panel.invalidateDynamic();
      handle.refresh();
    },
    withComplex,
  };
}

/** A loop drawn with a smaller radius (CSS px) is brought into view larger when it starts. */
const LOOP_MIN_PX = 30;

/** Keys that alone are not input (Ctrl of Ctrl+Z is, with its Z). */
const MODIFIER_KEYS = new Set(['Shift', 'Control', 'Alt', 'Meta', 'AltGraph', 'CapsLock']);

/** data-* of the slice that a press of "Go around the cusp" writes afresh (the meaning of each: see cuspControl). */
const CUSP_DATA = [
  'cuspRun', 'cuspRefused', 'cuspDirection', 'cuspOutcome', 'cuspPressRoot', 'cuspPressPhi', 'cuspStartRoot', 'cuspEndRoot', 'cuspStartPhi',
  'cuspEndPhi', 'cuspEndTheta', 'cuspAllReal', 'cuspMinType2', 'cuspMinInverseKappa', 'cuspSignKept', 'cuspApproach',
] as const;

type CuspControlDeps<G, C> = {
  robot: SliceRobot<G, C>;
  model: LegsTriangleModel<G>;
  words: SliceWords;
  language: 'en' | 'es';
  element: HTMLElement;
  go: HTMLButtonElement;
  view: SliceView<C>;
  handle: Handle;
  deps: SlicePanelDeps<G>;
  withComplex: () => boolean;
  /** Brings the loop (and the way to it) into view. */
  showLoop: (points: readonly Angles[], radius: number) => void;
};

/**
 * "Go around the cusp" (issue 20 §1): a press plans the loop for the solution on screen (cuspPlan.ts) and either says
 * why it cannot be made, changing nothing, or runs it (cuspRun.ts) as one gesture — the lab is "dragging" all along, so
 * the whole run is one undo step — with the button as its Stop. Any other input (a press anywhere, a key, a change of
 * the model not made by the run) stops it where it is. The slice's data-* say what happened: data-cusp-run is
 * `running`, `done` (the loop was completed), `stopped`, `refused` (data-cusp-refused: `complex`, `unreachable`,
 * `middle`) or `none` (no cusp with a loop); data-cusp-outcome `other`, `itself` or `failed` (what the measured run did);
 * data-cusp-press-root / -press-phi, -start-root / -start-phi (at the loop's start), -end-root / -end-phi (φ in radians),
 * -end-theta (the first two joints where the run ended or was stopped: θ1,θ2 in radians, ρ1,ρ2), -all-real, -min-type2, -min-inverse-kappa,
 * -sign-kept, -direction (`ccw`, `cw`), -approach (the index of the loop's start in the run's vertices: 0, no move).
 */
function cuspControl<G, C>(c: CuspControlDeps<G, C>): { press: () => void } {
  const { robot, model, words, element: el, go, view, deps } = c;
  const say: CuspSpeech = { words, locale: c.language, jointText: robot.jointText };
  let running: { stop: () => void } | null = null;
  /** A test of whether the lab is still exactly as it is now: joints, shown root and its φ (what a notice speaks of). */
  const stillAsNow = (): (() => boolean) => {
    const theta = [...model.joints];
    const slot = model.chosenSlot;
    const re = model.chosenRoot?.phi.re, im = model.chosenRoot?.phi.im;
    return () => model.chosenSlot === slot && model.chosenRoot?.phi.re === re && model.chosenRoot?.phi.im === im && model.joints.every((v, i) => v === theta[i]);
  };
  /** The real roots now nearest the two solutions the loop exchanges, by number. */
  const exchangedRoots = (plan: Extract<CuspPlan<C>, { kind: 'run' }>): ExchangedRoots => {
    const near = (phi: number): number => {
      let best = -1, gap = 1e-3;
      for (const r of model.roots) {
        const d = Math.abs(wrapAngle(r.phi.re - phi));
        if (r.real && d < gap) {
          gap = d;
          best = r.slot;
        }
      }
      return best;
    };
    return { a: near(plan.loop.startPhi), phiA: plan.loop.startPhi, b: near(plan.loop.endPhi), phiB: plan.loop.endPhi };
  };
  const press = (): void => {
    if (running) {
      running.stop();
      return;
    }
    if (model.state.mode !== 'fk') return;
    for (const k of CUSP_DATA) el.removeAttribute(`data-${k.replace(/[A-Z]/g, (u) => `-${u.toLowerCase()}`)}`);
    const root = model.chosenRoot;
    const pressSlot = model.chosenSlot;
    const pressPhi = root?.phi.re ?? Number.NaN;
    const plan = planCuspRun(robot, model.state.geometry, model.joints, pressPhi, root?.real === true);
    el.dataset.cuspPressRoot = String(pressSlot + 1);
    el.dataset.cuspPressPhi = String(pressPhi);
    deps.setComplexOverlay(null);
    if (plan.kind === 'none') {
      el.dataset.cuspRun = 'none';
      c.view.setLoopMark(null);
      deps.onCuspRun({ text: words.noCuspLoop, holds: stillAsNow() });
      return;
    }
    const label = words.loopStart;
    if (plan.kind !== 'run') {
      // Planned, not run: the loop and the way to it are drawn, nothing moves, the notice says why.
      el.dataset.cuspRun = 'refused';
      el.dataset.cuspRefused = plan.kind;
      const approach = plan.kind === 'complex' ? null : plan.approach.length > 1 ? plan.approach : null;
      view.setLoopMark({ loop: plan.loop.points, approach, failAt: plan.kind === 'unreachable' ? plan.failAt : null, label });
      c.showLoop(approach ? [...plan.loop.points, ...approach] : plan.loop.points, plan.loop.radius);
      deps.onCuspRun({ text: cuspRefusalMessage(say, plan, pressSlot), holds: stillAsNow() });
      return;
    }
    view.setLoopMark({ loop: plan.path.slice(plan.loopFrom), approach: plan.loopFrom > 0 ? plan.path.slice(0, plan.loopFrom + 1) : null, failAt: null, label });
    c.showLoop(plan.path, plan.loop.radius);
    const marks: SwapMarks = { startPhi: null, ended: null };
    deps.setComplexOverlay(swapMarksLayer(model, words, marks));
    deps.onCuspRun(null);
    Object.assign(el.dataset, { cuspRun: 'running', cuspDirection: plan.direction === 1 ? 'ccw' : 'cw', cuspApproach: String(plan.loopFrom) });
    go.textContent = words.stopLoop;
    let driving = false;
    const stop = (): void => {
      running?.stop();
    };
    const onInput = (e: Event): void => {
      // A press of the button itself (pointer, Enter or Space) is its click, Stop; a modifier alone is not input yet.
      const key = e instanceof KeyboardEvent ? e.key : null;
      if (e.target === go && (key === null || key === 'Enter' || key === ' ')) return;
      if (key !== null && MODIFIER_KEYS.has(key)) return;
      stop();
    };
    const unsubscribe = model.changed.subscribe(() => {
      if (!driving) stop();
    });
    window.addEventListener('pointerdown', onInput, true);
    window.addEventListener('keydown', onInput, true);
    // One gesture from here to the end: nothing is recorded for undo until it is over.
    deps.onDrag(true);
    const end = (run: CuspRunResult): void => {
      running = null;
      unsubscribe();
      window.removeEventListener('pointerdown', onInput, true);
      window.removeEventListener('keydown', onInput, true);
      go.textContent = words.goAroundCusp;
      const outcome = cuspOutcome(run);
      Object.assign(el.dataset, {
        cuspRun: run.outcome,
        cuspOutcome: outcome,
        cuspStartRoot: run.startSlot >= 0 ? String(run.startSlot + 1) : '',
        cuspEndRoot: String(run.endSlot + 1),
        cuspStartPhi: String(run.startPhi),
        cuspEndPhi: String(run.endPhi),
        cuspEndTheta: `${String(model.joints[0])},${String(model.joints[1])}`,
        cuspAllReal: String(run.allReal),
        cuspMinType2: String(run.minType2),
        cuspMinInverseKappa: String(run.minInverseKappa),
        cuspSignKept: String(run.signKept),
      });
      const holds = stillAsNow();
      // The before/after marks only where the loop made another solution of the tracked one.
      if (outcome === 'other') marks.ended = holds;
      else deps.setComplexOverlay(null);
      deps.onCuspRun({ text: cuspRunMessage(say, plan, run, exchangedRoots(plan)), holds });
      // On a phone the loop ends on the complex plane, where the marks show the tracked root is another solution
      // (switched before the gesture ends, so the switch is part of the loop's one undo step).
      if (run.outcome === 'done' && !c.withComplex()) deps.onShowComplex();
      deps.onDrag(false);
    };
    running = runCuspPlan(robot, plan, {
      model,
      frame: (task) => requestAnimationFrame(task),
      move: (theta) => {
        driving = true;
        try {
          model.setJoints(theta);
        } finally {
          driving = false;
        }
      },
      onStep: () => {
        c.handle.refresh();
      },
      onLoopStart: () => {
        marks.startPhi = model.chosenRoot?.phi.re ?? null;
      },
      onEnd: end,
    });
  };
  return { press };
}
