// How many real forward solutions the 3RRR has at each point of a grid over (θ1, θ2) at fixed θ3: the joint-space slice's regions, and the seeds of its singular curves.
//
// The regions between the joint-space singular curves have a constant number of real assemblies (0, 2, 4 or 6); the
// count at each cell centre comes from the forward solver itself (threeRRRForwardInto), so the shading agrees with
// what the lab shows when the cranks are set there. The six roots of every node are kept too: where the count changes
// between two neighbours, the pair of roots that turned real or complex gives the φ at which a singular curve is sought.
import { FORWARD_FIELDS, FORWARD_STRIDE, threeRRRForwardInto } from './threeRRRForward';
import { assertThreeRRRGeometry, type ThreeRRRGeometry } from './threeRRR';
import { assertFinite } from './validate';

/** The largest grid side accepted (a 1024² grid is already ~1.5 s of forward solves). */
export const REAL_COUNT_MAX_SIDE = 1024;

/** θ of grid index i on a side of n cells: the cell centre −π + (i + ½)·2π/n. */
export const realCountGridAngle = (n: number, i: number): number => -Math.PI + ((i + 0.5) * 2 * Math.PI) / n;

/** A solved grid: counts[j·n + i] at (θ1, θ2) = (angle(i), angle(j)); roots[12·(j·n + i) + 2k] = Re φ, + 1 = Im φ of root k (NaN when degenerate). */
export type RealCountGrid = { n: number; counts: Uint8Array; roots: Float64Array };

// Module-local handles on the imports used per node: one namespace lookup at load instead of one per use where imports
// are compiled to namespace property reads (test runners, dev servers); a bundler makes them plain references anyway.
const solve = threeRRRForwardInto;
const STRIDE = FORWARD_STRIDE;
const REAL = FORWARD_FIELDS.real;
const PHI_RE = FORWARD_FIELDS.phiRe;
const PHI_IM = FORWARD_FIELDS.phiIm;

const out = new Float64Array(6 * STRIDE);

/** One-entry memo: the slice view asks for the counts and the curves of the same slice in a row, and these solves are most of their cost. */
let memo: { g: ThreeRRRGeometry; theta3: number; grid: RealCountGrid } | null = null;

const sameGeometry = (a: ThreeRRRGeometry, b: ThreeRRRGeometry): boolean =>
  a.Qx === b.Qx && a.Rx === b.Rx && a.Ry === b.Ry && a.h === b.h && a.a1 === b.a1 && a.b1 === b.b1 && a.a2 === b.a2 && a.b2 === b.b2 && a.a3 === b.a3 && a.b3 === b.b3;

function assertSide(n: number): void {
  if (!Number.isInteger(n) || n < 2 || n > REAL_COUNT_MAX_SIDE) throw new RangeError(`n must be an integer from 2 to ${REAL_COUNT_MAX_SIDE} (got ${String(n)})`);
}

/** The solved grid of side n for this slice if it is the last one solved (shared, do not modify), else null. */
export function realCountGridMemo(g: ThreeRRRGeometry, theta3: number, n: number): RealCountGrid | null {
  const m = memo;
  return m && m.grid.n === n && m.theta3 === theta3 && sameGeometry(m.g, g) ? m.grid : null;
}

/** The solved grid of side n for this slice (shared, do not modify); inputs are not validated here. */
export function realCountGrid(g: ThreeRRRGeometry, theta3: number, n: number): RealCountGrid {
  const known = realCountGridMemo(g, theta3, n);
  if (known) return known;
  const grid = { n, counts: new Uint8Array(n * n), roots: new Float64Array(12 * n * n) };
  realCountGridRows(g, theta3, grid, 0, n);
  realCountGridDone(g, theta3, grid);
  return grid;
}

/**
 * Solves rows [j0, j1) of `grid` (θ2 = angle(j)) in place: with realCountGridDone, a grid built a few rows at a time
 * between frames (where no worker runs) is the one the curves and cusps of the slice then start from.
 */
export function realCountGridRows(g: ThreeRRRGeometry, theta3: number, grid: RealCountGrid, j0: number, j1: number): void {
  realCountGridNodes(g, theta3, grid, j0 * grid.n, j1 * grid.n);
}

/** Nodes solved per step where the grid is built a step at a time (threeRRRJointSliceTask): well under a millisecond. */
export const GRID_STEP_NODES = 4;

/** Solves nodes [k0, k1) of `grid` in place (node j·n + i, row by row): a few at a time, where a row is too long a step. */
export function realCountGridNodes(g: ThreeRRRGeometry, theta3: number, grid: RealCountGrid, k0: number, k1: number): void {
  const { n, counts, roots } = grid;
  for (let node = k0; node < k1; node++) {
    const i = node % n;
    const j = (node - i) / n;
    const solved = solve(g, realCountGridAngle(n, i), realCountGridAngle(n, j), theta3, out);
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

/** Records a grid whose every row realCountGridRows solved as this slice's (the one-entry memo). */
export function realCountGridDone(g: ThreeRRRGeometry, theta3: number, grid: RealCountGrid): void {
  memo = { g: { ...g }, theta3, grid };
}

/**
 * The number of real forward solutions (0–6) at the centres of an n × n grid over (θ1, θ2) ∈ (−π, π]² at this θ3:
 * entry j·n + i is at θ1 = −π + (i + ½)·2π/n, θ2 = −π + (j + ½)·2π/n (row j from θ2 = −π up). A degenerate cell (a
 * continuum of assemblies) counts 0. RangeError for a bad geometry, a non-finite θ3 or n not an integer in 2…1024.
 */
export function threeRRRRealCountGrid(g: ThreeRRRGeometry, theta3: number, n: number): Uint8Array {
  assertThreeRRRGeometry(g);
  assertFinite(theta3, 'theta3');
  assertSide(n);
  return realCountGrid(g, theta3, n).counts.slice();
}
