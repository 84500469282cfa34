// 3RRR dexterity map at a fixed orientation φ: 1/κ of diag(1, 1, L)·A⁻¹B over a rectangle of positions of G, each chain in its working mode (issue 12 point 2).
//
// At fixed φ the platform arms ρi = Vi − G are constant; each cell is three circle intersections (the elbows), the
// adj(A)·B columns (threeRRRConditioning.ts) and 1/κ = σmin/σmax of M = diag(1, 1, L)·adj(A)·B as
// |det A|/(σmax(M)·σmax(N)) with N = B⁻¹·A·diag(1, 1, 1/L) = det A·M⁻¹: two largest singular values, each the largest
// eigenvalue of a 3×3 Gram matrix in closed form. Only smallest eigenvalues of Gram matrices lose digits (κ²), so this
// keeps ~1e-8 relative or better, below the map's float32 resolution, at 2.5× less cost than the per-posture Jacobi.
import { circleIntersectionPoints, intersectionPoints } from '../circleIntersection';
import { OUTSIDE_WORKSPACE, dexterityMapArray, type DexterityGrid } from '../dexterityGrid';
import { assertThreeRRRGeometry, platformRadius, threeRRRInternal, type ThreeRRRGeometry, type ThreeRRRWorkingModes } from './threeRRR';
import { inverseKappaOfAdjugate } from '../planarJacobian3';
import { ADJUGATE_LENGTH, CHAIN_VECTORS_LENGTH, threeRRRAdjugateColumns } from './threeRRRConditioning';
import { assertFinite, assertPositiveLength } from '../validate';

// Module-local handles (see fiveBar.ts: one lookup at load rather than one per cell where imports are property reads).
const intersect = circleIntersectionPoints;
const points = intersectionPoints;
const adjugateColumns = threeRRRAdjugateColumns;
const inverseKappa = inverseKappaOfAdjugate;

const chainVectors = new Float64Array(CHAIN_VECTORS_LENGTH);
const adjugate = new Float64Array(ADJUGATE_LENGTH);

/**
 * Solves chain `chain` (base (ox, oy), crank a, distal bar b) for the vertex at (vx, vy) in the working mode whose
 * intersection side starts at `side`, and writes its crank and distal vectors; false when the vertex is out of reach.
 */
function solveChain(chain: number, ox: number, oy: number, a: number, vx: number, vy: number, b: number, side: number): boolean {
  if (!intersect(ox, oy, a, vx, vy, b)) return false;
  const dx = points[side] as number;
  const dy = points[side + 1] as number;
  const at = 6 * chain;
  chainVectors[at] = dx - ox;
  chainVectors[at + 1] = dy - oy;
  chainVectors[at + 2] = vx - dx;
  chainVectors[at + 3] = vy - dy;
  return true;
}

/**
 * 1/κ (κ of diag(1, 1, L)·A⁻¹B, L = h/√3 by default) at each cell centre G of `grid` (DexterityGrid) with the platform
 * at orientation `phi`, every chain solved in `workingModes`; OUTSIDE_WORKSPACE where a chain cannot reach its
 * vertex. Fills and returns `out` (or a new array).
 */
export function threeRRRDexterityMap(
  g: ThreeRRRGeometry,
  phi: number,
  workingModes: ThreeRRRWorkingModes,
  grid: DexterityGrid,
  out?: Float32Array,
  length?: number,
): Float32Array {
  assertThreeRRRGeometry(g);
  assertFinite(phi, 'phi');
  const L = length ?? platformRadius(g);
  assertPositiveLength(L, 'length');
  const values = dexterityMapArray(grid, out);
  const { columns, rows, xMin, yMin } = grid;
  const dx = (grid.xMax - xMin) / columns;
  const dy = (grid.yMax - yMin) / rows;
  const { A, B, C } = threeRRRInternal.vertices(0, 0, Math.cos(phi), Math.sin(phi), platformRadius(g));
  const arms = [A.x, A.y, B.x, B.y, C.x, C.y];
  for (let i = 0; i < 3; i++) {
    chainVectors[6 * i + 4] = arms[2 * i] as number;
    chainVectors[6 * i + 5] = arms[2 * i + 1] as number;
  }
  // Working mode + is the elbow on the right of base→vertex, the side −1 intersection (chainAngles in threeRRR.ts).
  const side1 = workingModes[0] === 1 ? 2 : 0;
  const side2 = workingModes[1] === 1 ? 2 : 0;
  const side3 = workingModes[2] === 1 ? 2 : 0;
  const { Qx, Rx, Ry, a1, b1, a2, b2, a3, b3 } = g;
  for (let j = 0, k = 0; j < rows; j++) {
    const y = yMin + (j + 0.5) * dy;
    for (let i = 0; i < columns; i++, k++) {
      const x = xMin + (i + 0.5) * dx;
      const reached =
        solveChain(0, 0, 0, a1, x + A.x, y + A.y, b1, side1) &&
        solveChain(1, Qx, 0, a2, x + B.x, y + B.y, b2, side2) &&
        solveChain(2, Rx, Ry, a3, x + C.x, y + C.y, b3, side3);
      if (!reached) {
        values[k] = OUTSIDE_WORKSPACE;
        continue;
      }
      adjugateColumns(chainVectors, adjugate);
      values[k] = inverseKappa(adjugate, chainVectors[2] as number, chainVectors[3] as number, chainVectors[8] as number, chainVectors[9] as number, chainVectors[14] as number, chainVectors[15] as number, L);
    }
  }
  return values;
}
