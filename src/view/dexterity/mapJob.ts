// One dexterity map job, pure and DOM-free so the worker and the main-thread fallback run the same code: the grid a request covers, its rows computed in bands by the robot's kernel, and its colouring. The kernels live with each robot (src/robots/<robot>/tools/mapKernels.ts, issue 21).
import { globalConditioningIndex, OUTSIDE_WORKSPACE, type DexterityGrid } from '../../core';
import { VIRIDIS_TABLE } from './viridis';

/**
 * What a map shows, as a robot asks for it: `kind` names the robot's kernel, `size` the longer side in cells; the rest
 * (design, branches, φ) is the kernel's. Plain data: it is posted to the worker and compared as JSON.
 */
export type MapRequest = { readonly kind: string; readonly size: number; readonly [field: string]: unknown };

/** A robot's map: the rectangle a request covers (null for an empty workspace), and 1/κ per cell of a band of it. */
export type MapKernel<R extends MapRequest = MapRequest> = {
  /** The grid of the request with `size` cells along its longer side (fittedGrid for a workspace, a fixed box for joint space). */
  grid: (request: R, size: number) => DexterityGrid | null;
  /** Fills `out` (row-major, `band.columns × band.rows`) with 1/κ, OUTSIDE_WORKSPACE outside. */
  fill: (request: R, band: DexterityGrid, out: Float32Array) => void;
};

/** A robot's kernels by request kind (what its worker part runs and its dexterity adapter hands the main-thread fallback). */
export type MapKernels = Readonly<Record<string, MapKernel>>;

/** A kernel over its own request type, as the shared code keeps it (each request reaches only the kernel of its kind). */
export const mapKernel = <R extends MapRequest>(kernel: MapKernel<R>): MapKernel => kernel as unknown as MapKernel;

function kernelOf(kernels: MapKernels, request: MapRequest): MapKernel {
  const kernel = kernels[request.kind];
  if (!kernel) throw new RangeError(`no map kernel for ${request.kind}`);
  return kernel;
}

/**
 * A computed map: 1/κ per cell (OUTSIDE_WORKSPACE outside), its RGBA image (row 0 at the top, yMax, as a canvas
 * draws), the global conditioning index over the cells inside (task maps), and the compute time in ms. From the
 * worker it also brings `bitmap`, the image already squared (squareImage) and decoded, so the page only shows it.
 */
export type MapResult = { grid: DexterityGrid; values: Float32Array; rgba: Uint8ClampedArray; gci: number; ms: number; bitmap?: ImageBitmap };

/** Opacity of the field over the grid: the grid lines still show through faintly. */
const FIELD_ALPHA = 215;

/** The rectangle a request covers, cells square, the longer side `size` cells; null when the workspace is empty. */
export function mapGrid(kernels: MapKernels, request: MapRequest): DexterityGrid | null {
  const size = Math.max(8, Math.min(1024, Math.round(request.size)));
  return kernelOf(kernels, request).grid(request, size);
}

/**
 * The grid around a workspace's bounds (arcsBounds of its boundary): cells square, the longer side `size` cells, one
 * cell of margin each side; null when the workspace is empty.
 */
export function fittedGrid(b: { xMin: number; xMax: number; yMin: number; yMax: number } | null, size: number): DexterityGrid | null {
  if (!b || !(b.xMax > b.xMin) || !(b.yMax > b.yMin)) return null;
  const w = b.xMax - b.xMin;
  const h = b.yMax - b.yMin;
  const cell = Math.max(w, h) / (size - 2);
  // One cell of margin each side, so the boundary is never cut by the image's edge.
  const columns = Math.max(3, Math.ceil(w / cell) + 2);
  const rows = Math.max(3, Math.ceil(h / cell) + 2);
  const cx = (b.xMin + b.xMax) / 2;
  const cy = (b.yMin + b.yMax) / 2;
  return { xMin: cx - (columns * cell) / 2, xMax: cx + (columns * cell) / 2, yMin: cy - (rows * cell) / 2, yMax: cy + (rows * cell) / 2, columns, rows };
}

/** Fills rows [j0, j1) of `values` (the whole grid's array) by asking the robot's kernel for that band of the grid. */
export function computeRows(kernels: MapKernels, request: MapRequest, grid: DexterityGrid, values: Float32Array, j0: number, j1: number): void {
  const dy = (grid.yMax - grid.yMin) / grid.rows;
  const band: DexterityGrid = { ...grid, yMin: grid.yMin + j0 * dy, yMax: grid.yMin + j1 * dy, rows: j1 - j0 };
  const out = values.subarray(j0 * grid.columns, j1 * grid.columns);
  kernelOf(kernels, request).fill(request, band, out);
}

/** The RGBA image of a map: viridis of 1/κ, transparent outside; flipped so the image's top row is yMax. */
export function colourise(values: Float32Array, grid: DexterityGrid, rgba: Uint8ClampedArray): void {
  const { columns, rows } = grid;
  for (let j = 0; j < rows; j++) {
    let at = 4 * (rows - 1 - j) * columns;
    for (let i = 0, k = j * columns; i < columns; i++, k++, at += 4) {
      const v = values[k] as number;
      if (v === OUTSIDE_WORKSPACE || !(v >= 0)) {
        rgba[at + 3] = 0;
        continue;
      }
      const c = 3 * Math.round(Math.min(1, v) * 255);
      rgba[at] = VIRIDIS_TABLE[c] as number;
      rgba[at + 1] = VIRIDIS_TABLE[c + 1] as number;
      rgba[at + 2] = VIRIDIS_TABLE[c + 2] as number;
      rgba[at + 3] = FIELD_ALPHA;
    }
  }
}

/** The finished result of a grid whose rows are all computed. */
export function finishMap(grid: DexterityGrid, values: Float32Array, ms: number): MapResult {
  const rgba = new Uint8ClampedArray(4 * grid.columns * grid.rows);
  colourise(values, grid, rgba);
  const gci = globalConditioningIndex(values, grid).index;
  return { grid, values, rgba, gci, ms };
}

/** The whole job at once (the worker's way); null for an empty workspace. */
export function computeMap(kernels: MapKernels, request: MapRequest): MapResult | null {
  const start = performance.now();
  const grid = mapGrid(kernels, request);
  if (!grid) return null;
  const values = new Float32Array(grid.columns * grid.rows);
  computeRows(kernels, request, grid, values, 0, grid.rows);
  return finishMap(grid, values, performance.now() - start);
}

/**
 * The map's image in the top left corner of a transparent square of odd side `max(columns, rows) | 1`. Why square:
 * the map's shape follows the workspace's, but a canvas whose size changes lays out the whole page (its intrinsic
 * size), which every draft of a geometry drag did. Why that side: the longer side is the request's (even) size or one
 * more (mapGrid's rounding), and the odd one of the two serves both, so all drafts of a drag share one canvas size.
 */
export function squareImage(rgba: Uint8ClampedArray, columns: number, rows: number): { rgba: Uint8ClampedArray; side: number } {
  const side = Math.max(columns, rows) | 1;
  const out = new Uint8ClampedArray(4 * side * side);
  for (let j = 0; j < rows; j++) out.set(rgba.subarray(4 * j * columns, 4 * (j + 1) * columns), 4 * j * side);
  return { rgba: out, side };
}
