// How many real forward solutions a robot has at each point of a grid over its joint-space slice (sliceProblem.ts): the slice's regions, and the seeds of its singular curves; one memo for every robot.
//
// The regions between the joint-space singular curves have a constant number of real assemblies (0, 2, 4 or 6); the
// count at each cell centre comes from the forward solver itself, so the shading agrees with what the lab shows when
// the joints are set there. The six roots of every node are kept too: where the count changes between two neighbours,
// the pair of roots that turned real or complex gives the φ at which a singular curve is sought.
import { FORWARD_FIELDS, FORWARD_STRIDE } from './legsTriangleForward';
import type { SliceProblem } from './sliceProblem';

/** The largest grid side accepted (a 1024² grid is already ~1.5 s of forward solves). */
export const REAL_COUNT_MAX_SIDE = 1024;

/** Normalised coordinate of grid index i on a side of n cells: the cell centre −π + (i + ½)·2π/n. */
export const realCountGridAngle = (n: number, i: number): number => -Math.PI + ((i + 0.5) * 2 * Math.PI) / n;

/** A solved grid: counts[j·n + i] at (u, v) = (angle(i), angle(j)); roots[12·(j·n + i) + 2k] = Re φ, + 1 = Im φ of root k (NaN when degenerate). */
export type RealCountGrid = { n: number; counts: Uint8Array; roots: Float64Array };

/** Nodes solved per step where the grid is built a step at a time (the slice tasks): well under a millisecond. */
export const GRID_STEP_NODES = 4;

const STRIDE = FORWARD_STRIDE;
const REAL = FORWARD_FIELDS.real;
const PHI_RE = FORWARD_FIELDS.phiRe;
const PHI_IM = FORWARD_FIELDS.phiIm;

const out = new Float64Array(6 * STRIDE);

/** One-entry memo: the slice view asks for the counts and the curves of the same slice in a row, and these solves are most of their cost. */
let memo: { key: string; grid: RealCountGrid } | null = null;

export function assertGridSide(n: number): void {
  if (!Number.isInteger(n) || n < 2 || n > REAL_COUNT_MAX_SIDE) throw new RangeError(`n must be an integer from 2 to ${REAL_COUNT_MAX_SIDE} (got ${String(n)})`);
}

/** The solved grid of side n for this slice if it is the last one solved (shared, do not modify), else null. */
export function sliceGridMemo(problem: SliceProblem, n: number): RealCountGrid | null {
  const m = memo;
  return m && m.grid.n === n && m.key === problem.key ? m.grid : null;
}

/** The solved grid of side n for this slice (shared, do not modify); inputs are not validated here. */
export function sliceGrid(problem: SliceProblem, n: number): RealCountGrid {
  const known = sliceGridMemo(problem, n);
  if (known) return known;
  const grid = { n, counts: new Uint8Array(n * n), roots: new Float64Array(12 * n * n) };
  sliceGridNodes(problem, grid, 0, n * n);
  sliceGridDone(problem, grid);
  return grid;
}

/** Solves nodes [k0, k1) of `grid` in place (node j·n + i, row by row): a few at a time, where a row is too long a step. */
export function sliceGridNodes(problem: SliceProblem, grid: RealCountGrid, k0: number, k1: number): void {
  const { n, counts, roots } = grid;
  for (let node = k0; node < k1; node++) {
    const i = node % n;
    const j = (node - i) / n;
    const solved = problem.forwardInto(realCountGridAngle(n, i), realCountGridAngle(n, j), out);
    let count = 0;
    for (let k = 0; k < 6; k++) {
      const o = k * STRIDE;
      if (solved === 0) {
        roots[12 * node + 2 * k] = NaN;
        roots[12 * node + 2 * k + 1] = NaN;
        continue;
      }
      const real = out[o + REAL] === 1;
      if (real) count++;
      roots[12 * node + 2 * k] = out[o + PHI_RE] as number;
      roots[12 * node + 2 * k + 1] = real ? 0 : (out[o + PHI_IM] as number);
    }
    counts[node] = count;
  }
}

/** Records a grid whose every node sliceGridNodes solved as this slice's (the one-entry memo). */
export function sliceGridDone(problem: SliceProblem, grid: RealCountGrid): void {
  memo = { key: problem.key, grid };
}
