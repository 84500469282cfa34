// 3-RPR dexterity map at a fixed orientation φ: 1/κ of diag(1, 1, L)·J over a rectangle of positions of B1, on the shared 3×3 layout and its closed-form 1/κ (planarJacobian3.ts, as the 3RRR's map).
//
// At fixed φ the arms Bi − B1 are constant; each cell is three leg vectors Bi − Ai, their unit directions and moments
// (A's rows, B = I), and 1/κ from the two largest singular values of M = diag(1, 1, L)·adj(A) and of its inverse's
// multiple. Cells where a leg is outside the stroke are outside the workspace.
import { OUTSIDE_WORKSPACE, dexterityMapArray, type DexterityGrid } from '../dexterityGrid';
import { ADJUGATE_LENGTH, adjugateOfRows, inverseKappaOfAdjugate } from '../planarJacobian3';
import { assertFinite, assertPositiveLength } from '../validate';
import { assertThreeRPRGeometry, threeRPRInternal, threeRPRShape, type ThreeRPRGeometry } from './threeRPR';

const adjugate = new Float64Array(ADJUGATE_LENGTH);
const adjugateRows = adjugateOfRows;
const inverseKappa = inverseKappaOfAdjugate;

/**
 * 1/κ (κ of diag(1, 1, L)·J, L = the circumradius by default) at each cell centre B1 of `grid` (DexterityGrid) with
 * the platform at orientation `phi`; OUTSIDE_WORKSPACE where a leg is outside [rmin, rmax]; 0 exactly at a type-2
 * singularity or with a leg of length 0. Fills and returns `out` (or a new array). RangeError naming a bad field.
 */
export function threeRPRDexterityMap(g: ThreeRPRGeometry, phi: number, grid: DexterityGrid, out?: Float32Array, length?: number): Float32Array {
  assertThreeRPRGeometry(g);
  assertFinite(phi, 'phi');
  const shape = threeRPRShape(g);
  const L = length ?? shape.circumradius;
  assertPositiveLength(L, 'length');
  const values = dexterityMapArray(grid, out);
  const { columns, rows, xMin, yMin } = grid;
  const dx = (grid.xMax - xMin) / columns;
  const dy = (grid.yMax - yMin) / rows;
  const { B2, B3 } = threeRPRInternal.vertices(g, shape, 0, 0, phi);
  // Leg i is B1 + (Bi − B1) − Ai: constant offsets ci = (Bi − B1) − Ai.
  const c2x = B2.x - g.A2x, c2y = B2.y, c3x = B3.x - g.A3x, c3y = B3.y - g.A3y;
  const { rmin, rmax } = g;
  for (let j = 0, k = 0; j < rows; j++) {
    const y = yMin + (j + 0.5) * dy;
    for (let i = 0; i < columns; i++, k++) {
      const x = xMin + (i + 0.5) * dx;
      const w2x = x + c2x, w2y = y + c2y, w3x = x + c3x, w3y = y + c3y;
      const r1 = Math.sqrt(x * x + y * y), r2 = Math.sqrt(w2x * w2x + w2y * w2y), r3 = Math.sqrt(w3x * w3x + w3y * w3y);
      if (r1 < rmin || r1 > rmax || r2 < rmin || r2 > rmax || r3 < rmin || r3 > rmax) {
        values[k] = OUTSIDE_WORKSPACE;
        continue;
      }
      if (r1 === 0 || r2 === 0 || r3 === 0) {
        values[k] = 0;
        continue;
      }
      const u1x = x / r1, u1y = y / r1, u2x = w2x / r2, u2y = w2y / r2, u3x = w3x / r3, u3y = w3y / r3;
      // Moments cross(Bi − B1, ui) (leg 1's arm is 0).
      adjugateRows(adjugate, u1x, u1y, 0, 1, u2x, u2y, B2.x * u2y - B2.y * u2x, 1, u3x, u3y, B3.x * u3y - B3.y * u3x, 1);
      values[k] = inverseKappa(adjugate, u1x, u1y, u2x, u2y, u3x, u3y, L);
    }
  }
  return values;
}
