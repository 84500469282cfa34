// Five-bar dexterity maps: 1/κ over a rectangle of the task plane (working modes fixed) or of the (θ1, θ2) square (assembly mode fixed) (issue 12 point 2).
//
// Each cell is one or two circle intersections and the κ kernel of fiveBarConditioning.ts on plain numbers: the
// elbows (task map) or P (joint map) come straight from the intersection, so a cell costs no trigonometry.
import { circleIntersectionPoints, intersectionPoints } from '../circleIntersection';
import { OUTSIDE_WORKSPACE, dexterityMapArray, type DexterityGrid } from '../dexterityGrid';
import { assertFiveBarGeometry, type FiveBarGeometry, type WorkingModes } from './fiveBar';
import type { Sign } from '../chains';
import { fiveBarKappaOf } from './fiveBarConditioning';

// Module-local handles (see fiveBar.ts: one lookup at load rather than one per cell where imports are property reads).
const intersect = circleIntersectionPoints;
const points = intersectionPoints;
const kappaOf = fiveBarKappaOf;

/**
 * 1/κ of J = A⁻¹B at each cell centre P of `grid` (DexterityGrid), both chains solved by inverse kinematics in
 * `workingModes`; OUTSIDE_WORKSPACE where a chain cannot reach P. Fills and returns `out` (or a new array).
 */
export function fiveBarDexterityMap(g: FiveBarGeometry, workingModes: WorkingModes, grid: DexterityGrid, out?: Float32Array): Float32Array {
  assertFiveBarGeometry(g);
  const values = dexterityMapArray(grid, out);
  const { columns, rows, xMin, yMin } = grid;
  const dx = (grid.xMax - xMin) / columns;
  const dy = (grid.yMax - yMin) / rows;
  const { b, L1, L2, L3, L4 } = g;
  // Working mode + is the elbow on the right of base→P, the side −1 intersection (chainAngle in fiveBar.ts).
  const side1 = workingModes[0] === 1 ? 2 : 0;
  const side2 = workingModes[1] === 1 ? 2 : 0;
  for (let j = 0, k = 0; j < rows; j++) {
    const y = yMin + (j + 0.5) * dy;
    for (let i = 0; i < columns; i++, k++) {
      const x = xMin + (i + 0.5) * dx;
      if (!intersect(0, 0, L1, x, y, L2)) {
        values[k] = OUTSIDE_WORKSPACE;
        continue;
      }
      const b1x = points[side1] as number;
      const b1y = points[side1 + 1] as number;
      if (!intersect(b, 0, L4, x, y, L3)) {
        values[k] = OUTSIDE_WORKSPACE;
        continue;
      }
      const b2x = points[side2] as number;
      const b2y = points[side2 + 1] as number;
      values[k] = 1 / kappaOf(x - b1x, y - b1y, x - b2x, y - b2y, b1x, b1y, b2x - b, b2y, x, y, x - b, y);
    }
  }
  return values;
}

/**
 * 1/κ at each cell centre (θ1, θ2) of `grid` (x = θ1, y = θ2, radians; the usual square is [−π, π]²), P from the
 * forward kinematics in `assemblyMode`; OUTSIDE_WORKSPACE where the loop cannot close. Fills and returns `out`.
 */
export function fiveBarJointDexterityMap(g: FiveBarGeometry, assemblyMode: Sign, grid: DexterityGrid, out?: Float32Array): Float32Array {
  assertFiveBarGeometry(g);
  const values = dexterityMapArray(grid, out);
  const { columns, rows, xMin, yMin } = grid;
  const dx = (grid.xMax - xMin) / columns;
  const dy = (grid.yMax - yMin) / rows;
  const { b, L1, L2, L3, L4 } = g;
  // B1 per column and B2 per row: columns + rows cosines instead of one per cell.
  const cranks1 = new Float64Array(2 * columns);
  for (let i = 0; i < columns; i++) {
    const t = xMin + (i + 0.5) * dx;
    cranks1[2 * i] = L1 * Math.cos(t);
    cranks1[2 * i + 1] = L1 * Math.sin(t);
  }
  // Assembly mode + is P on the left of B1→B2, the side +1 intersection.
  const side = assemblyMode === 1 ? 0 : 2;
  for (let j = 0, k = 0; j < rows; j++) {
    const t = yMin + (j + 0.5) * dy;
    const c2x = L4 * Math.cos(t);
    const c2y = L4 * Math.sin(t);
    const b2x = b + c2x;
    for (let i = 0; i < columns; i++, k++) {
      const b1x = cranks1[2 * i] as number;
      const b1y = cranks1[2 * i + 1] as number;
      if (!intersect(b1x, b1y, L2, b2x, c2y, L3)) {
        values[k] = OUTSIDE_WORKSPACE;
        continue;
      }
      const px = points[side] as number;
      const py = points[side + 1] as number;
      values[k] = 1 / kappaOf(px - b1x, py - b1y, px - b2x, py - c2y, b1x, b1y, c2x, c2y, px, py, px - b, py);
    }
  }
  return values;
}
