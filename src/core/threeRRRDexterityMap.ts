// 3RRR dexterity map at a fixed orientation φ: 1/κ of diag(1, 1, L)·A⁻¹B over a rectangle of positions of G, each chain in its working mode (issue 12 point 2).
//
// At fixed φ the platform arms ρi = Vi − G are constant; each cell is three circle intersections (the elbows), the
// adj(A)·B columns (threeRRRConditioning.ts) and 1/κ = σmin/σmax of M = diag(1, 1, L)·adj(A)·B as
// |det A|/(σmax(M)·σmax(N)) with N = B⁻¹·A·diag(1, 1, 1/L) = det A·M⁻¹: two largest singular values, each the largest
// eigenvalue of a 3×3 Gram matrix in closed form. Only smallest eigenvalues of Gram matrices lose digits (κ²), so this
// keeps ~1e-8 relative or better, below the map's float32 resolution, at 2.5× less cost than the per-posture Jacobi.
import { circleIntersectionPoints, intersectionPoints } from './circleIntersection';
import { OUTSIDE_WORKSPACE, dexterityMapArray, type DexterityGrid } from './dexterityGrid';
import { assertThreeRRRGeometry, platformRadius, threeRRRInternal, type ThreeRRRGeometry, type ThreeRRRWorkingModes } from './threeRRR';
import { symmetricLargestEigenvalue3 } from './singularValues';
import { ADJUGATE_LENGTH, CHAIN_VECTORS_LENGTH, threeRRRAdjugateColumns } from './threeRRRConditioning';
import { assertFinite, assertPositiveLength } from './validate';

// Module-local handles (see fiveBar.ts: one lookup at load rather than one per cell where imports are property reads).
const intersect = circleIntersectionPoints;
const points = intersectionPoints;
const adjugateColumns = threeRRRAdjugateColumns;
const largestEigenvalue = symmetricLargestEigenvalue3;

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
 * 1/κ of diag(1, 1, L)·A⁻¹B from the layout threeRRRAdjugateColumns wrote and the chain vectors: 0 exactly where
 * threeRRRConditionNumber is Infinity (det A or a bi is 0).
 */
function inverseKappa(adj: Float64Array, v: Float64Array, L: number): number {
  const detA = adj[9] as number, b0 = adj[10] as number, b1 = adj[11] as number, b2 = adj[12] as number;
  if (detA === 0 || b0 === 0 || b1 === 0 || b2 === 0) return 0;
  // Columns of M: the columns of adj(A)·B with their rotation row scaled by L.
  const m0 = adj[0] as number, m1 = adj[1] as number, m2 = (adj[2] as number) * L;
  const m3 = adj[3] as number, m4 = adj[4] as number, m5 = (adj[5] as number) * L;
  const m6 = adj[6] as number, m7 = adj[7] as number, m8 = (adj[8] as number) * L;
  const sigmaM = Math.sqrt(
    largestEigenvalue(
      m0 * m0 + m1 * m1 + m2 * m2,
      m3 * m3 + m4 * m4 + m5 * m5,
      m6 * m6 + m7 * m7 + m8 * m8,
      m0 * m3 + m1 * m4 + m2 * m5,
      m0 * m6 + m1 * m7 + m2 * m8,
      m3 * m6 + m4 * m7 + m5 * m8,
    ),
  );
  // Rows of N: row i of A, (wi.x, wi.y, cross(ρi, wi)), over bi, the moment entry also over L.
  const x0 = (v[2] as number) / b0, y0 = (v[3] as number) / b0, z0 = (adj[13] as number) / (b0 * L);
  const x1 = (v[8] as number) / b1, y1 = (v[9] as number) / b1, z1 = (adj[14] as number) / (b1 * L);
  const x2 = (v[14] as number) / b2, y2 = (v[15] as number) / b2, z2 = (adj[15] as number) / (b2 * L);
  const sigmaN = Math.sqrt(
    largestEigenvalue(
      x0 * x0 + y0 * y0 + z0 * z0,
      x1 * x1 + y1 * y1 + z1 * z1,
      x2 * x2 + y2 * y2 + z2 * z2,
      x0 * x1 + y0 * y1 + z0 * z1,
      x0 * x2 + y0 * y2 + z0 * z2,
      x1 * x2 + y1 * y2 + z1 * z2,
    ),
  );
  // σmin(M) = 1/σmax(M⁻¹) = |det A|/σmax(N); 1/κ ≤ 1 up to rounding.
  const value = Math.abs(detA) / (sigmaM * sigmaN);
  return value > 1 ? 1 : value;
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
      values[k] = inverseKappa(adjugate, chainVectors, L);
    }
  }
  return values;
}
