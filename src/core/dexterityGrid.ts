// The grid a dexterity map fills (cell layout, checks, the outside marker) and the global conditioning index over it (issue 12 points 2 and 5).
import { assertFinite } from './validate';

/**
 * A rectangle of the plane cut into `columns` × `rows` equal cells. Cell (i, j), stored at j·columns + i, is sampled
 * at its centre x = xMin + (i + ½)·(xMax − xMin)/columns, y = yMin + (j + ½)·(yMax − yMin)/rows: row 0 is the bottom
 * (y = yMin side, +y up as in the model); a canvas whose rows run downwards draws it flipped. For a joint-space map,
 * x is θ1 and y is θ2 (radians).
 */
export type DexterityGrid = { xMin: number; xMax: number; yMin: number; yMax: number; columns: number; rows: number };

/**
 * Value of a cell outside the workspace (no inverse solution in the chosen working modes, or no forward solution in
 * the chosen assembly mode). Cells inside hold 1/κ in [0, 1]: 0 exactly at a singularity, 1 at an isotropic posture.
 */
export const OUTSIDE_WORKSPACE = -1;

/** Largest cell count a map accepts (4096²), so a bad request cannot allocate gigabytes. */
export const MAX_GRID_CELLS = 1 << 24;

/** Checks the grid (RangeError naming the field) and returns the array to fill: `out` when given, else a new one. */
export function dexterityMapArray(grid: DexterityGrid, out?: Float32Array): Float32Array {
  assertFinite(grid.xMin, 'xMin');
  assertFinite(grid.xMax, 'xMax');
  assertFinite(grid.yMin, 'yMin');
  assertFinite(grid.yMax, 'yMax');
  if (!(grid.xMax > grid.xMin)) throw new RangeError(`xMax must be > xMin (got ${grid.xMax} and ${grid.xMin})`);
  if (!(grid.yMax > grid.yMin)) throw new RangeError(`yMax must be > yMin (got ${grid.yMax} and ${grid.yMin})`);
  for (const field of ['columns', 'rows'] as const) {
    const n = grid[field];
    if (!Number.isInteger(n) || n < 1) throw new RangeError(`${field} must be an integer ≥ 1 (got ${String(n)})`);
  }
  const cells = grid.columns * grid.rows;
  if (cells > MAX_GRID_CELLS) throw new RangeError(`columns × rows must be ≤ ${MAX_GRID_CELLS} (got ${cells})`);
  if (!out) return new Float32Array(cells);
  if (out.length < cells) throw new RangeError(`out must hold columns × rows = ${cells} values (got ${out.length})`);
  return out;
}

/** Mean of 1/κ over the cells inside the workspace, the number of those cells and the area they cover. */
export type ConditioningIndex = { index: number; insideCells: number; area: number };

/**
 * Global conditioning index (Gosselin & Angeles 1991): the area-weighted mean of 1/κ over the workspace. The cells
 * are equal, so it is the plain mean over the cells inside; 0 (with insideCells 0) when no cell is inside. `values`
 * is a map of that grid (cells marked OUTSIDE_WORKSPACE are skipped).
 */
export function globalConditioningIndex(values: Float32Array, grid: DexterityGrid): ConditioningIndex {
  dexterityMapArray(grid, values);
  const cells = grid.columns * grid.rows;
  let sum = 0;
  let inside = 0;
  for (let k = 0; k < cells; k++) {
    const v = values[k] as number;
    if (v >= 0) {
      sum += v;
      inside++;
    }
  }
  const cellArea = ((grid.xMax - grid.xMin) / grid.columns) * ((grid.yMax - grid.yMin) / grid.rows);
  return { index: inside > 0 ? sum / inside : 0, insideCells: inside, area: inside * cellArea };
}
