// How many real forward solutions the 3RRR has at each point of a grid over (θ1, θ2) at fixed θ3: the joint-space slice's regions, and the seeds of its singular curves (the shared slice grid, sliceCountGrid.ts, over the 3RRR's slice).
//
// The count at each cell centre comes from the forward solver itself (threeRRRForwardInto), so the shading agrees with
// what the lab shows when the cranks are set there; the six roots of every node are kept for the curves' seeds.
import { assertGridSide, sliceGrid, sliceGridDone, sliceGridMemo, sliceGridNodes, type RealCountGrid } from '../sliceCountGrid';
import { threeRRRSliceProblem } from './threeRRRSliceProblem';
import { assertThreeRRRGeometry, type ThreeRRRGeometry } from './threeRRR';
import { assertFinite } from '../validate';

export { GRID_STEP_NODES, REAL_COUNT_MAX_SIDE, realCountGridAngle, type RealCountGrid } from '../sliceCountGrid';

/** The solved grid of side n for this slice if it is the last one solved (shared, do not modify), else null. */
export function realCountGridMemo(g: ThreeRRRGeometry, theta3: number, n: number): RealCountGrid | null {
  return sliceGridMemo(threeRRRSliceProblem(g, theta3), n);
}

/** The solved grid of side n for this slice (shared, do not modify); inputs are not validated here. */
export function realCountGrid(g: ThreeRRRGeometry, theta3: number, n: number): RealCountGrid {
  return sliceGrid(threeRRRSliceProblem(g, theta3), n);
}

/**
 * Solves rows [j0, j1) of `grid` (θ2 = angle(j)) in place: with realCountGridDone, a grid built a few rows at a time
 * between frames (where no worker runs) is the one the curves and cusps of the slice then start from.
 */
export function realCountGridRows(g: ThreeRRRGeometry, theta3: number, grid: RealCountGrid, j0: number, j1: number): void {
  realCountGridNodes(g, theta3, grid, j0 * grid.n, j1 * grid.n);
}

/** Solves nodes [k0, k1) of `grid` in place (node j·n + i, row by row): a few at a time, where a row is too long a step. */
export function realCountGridNodes(g: ThreeRRRGeometry, theta3: number, grid: RealCountGrid, k0: number, k1: number): void {
  sliceGridNodes(threeRRRSliceProblem(g, theta3), grid, k0, k1);
}

/** Records a grid whose every row realCountGridRows solved as this slice's (the one-entry memo). */
export function realCountGridDone(g: ThreeRRRGeometry, theta3: number, grid: RealCountGrid): void {
  sliceGridDone(threeRRRSliceProblem({ ...g }, theta3), grid);
}

/**
 * The number of real forward solutions (0–6) at the centres of an n × n grid over (θ1, θ2) ∈ (−π, π]² at this θ3:
 * entry j·n + i is at θ1 = −π + (i + ½)·2π/n, θ2 = −π + (j + ½)·2π/n (row j from θ2 = −π up). A degenerate cell (a
 * continuum of assemblies) counts 0. RangeError for a bad geometry, a non-finite θ3 or n not an integer in 2…1024.
 */
export function threeRRRRealCountGrid(g: ThreeRRRGeometry, theta3: number, n: number): Uint8Array {
  assertThreeRRRGeometry(g);
  assertFinite(theta3, 'theta3');
  assertGridSide(n);
  return realCountGrid(g, theta3, n).counts.slice();
}
