// Cusps of a joint-space slice (sliceProblem.ts): triple roots of the forward closure, where three real solutions meet (DESIGN.md §3); one search for the 3RRR and the 3-RPR.
//
// Along a traced curve of double roots (sliceCurves.ts) ∂²f/∂φ² changes sign exactly where the curve's 3-D tangent
// turns vertical, i.e. where its projection onto (u, v) turns back: a cusp. Newton on the three equations
// f = ∂f/∂φ = ∂²f/∂φ² = 0 in (u, v, φ), with the exact Jacobian from the closure jet, converges there quadratically
// (a generic cusp is a regular solution of these three equations). Written as steps (sliceCurves.ts) so the fallback
// without a worker can find them a few ms at a time.
import { runSliceToEnd, sliceBranchSteps, type SliceSteps } from './sliceCurves';
import type { SliceProblem } from './sliceProblem';
import { wrapAngle } from './vec';

/** A cusp in normalised coordinates (u, v) and φ the triple root. */
export type SliceCusp = { u: number; v: number; phi: number };

const DEG = Math.PI / 180;
const jet = new Float64Array(12);
/** Newton has converged when its step is below this (radians): the cusps are wanted to 1e-9. */
const NEWTON_DONE = 1e-13;
/** A converged cusp more than this far from the vertex it was seeded at is another one's, found from its own seed. */
const SEED_REACH = 3 * DEG;
/** Two cusps closer than this are the same. */
const SAME_CUSP = 1e-7;
/** Below this a triple root is two assemblies crossing in φ beside a third (SliceProblem.degeneracy), not a cusp. */
const CROSSING = 1e-8;

/** Newton on f = f′ = f″ = 0 from (x, y, z); the cusp, or null when Newton fails or lands off the triple root. */
function newtonCusp(problem: SliceProblem, x: number, y: number, z: number): SliceCusp | null {
  for (let it = 0; it < 25; it++) {
    problem.jet(x, y, z, jet);
    // Rows (∂/∂u, ∂/∂v, ∂/∂φ) of f, f′, f″, each scaled to unit length so Cramer's determinant is meaningful.
    let ax = jet[4] as number, ay = jet[8] as number, az = jet[1] as number;
    let bx = jet[5] as number, by = jet[9] as number, bz = jet[2] as number;
    let cx = jet[6] as number, cy = jet[10] as number, cz = jet[3] as number;
    const na = Math.hypot(ax, ay, az), nb = Math.hypot(bx, by, bz), nc = Math.hypot(cx, cy, cz);
    if (!(na > 0 && nb > 0 && nc > 0) || !Number.isFinite(na + nb + nc)) return null;
    const e1 = -(jet[0] as number) / na, e2 = -(jet[1] as number) / nb, e3 = -(jet[2] as number) / nc;
    ax /= na;
    ay /= na;
    az /= na;
    bx /= nb;
    by /= nb;
    bz /= nb;
    cx /= nc;
    cy /= nc;
    cz /= nc;
    // x = (e1·(b × c) + e2·(c × a) + e3·(a × b)) / (a·(b × c)).
    const bcx = by * cz - bz * cy, bcy = bz * cx - bx * cz, bcz = bx * cy - by * cx;
    const cax = cy * az - cz * ay, cay = cz * ax - cx * az, caz = cx * ay - cy * ax;
    const abx = ay * bz - az * by, aby = az * bx - ax * bz, abz = ax * by - ay * bx;
    const det = ax * bcx + ay * bcy + az * bcz;
    if (!(Math.abs(det) > 1e-14)) return null;
    const dx = (e1 * bcx + e2 * cax + e3 * abx) / det;
    const dy = (e1 * bcy + e2 * cay + e3 * aby) / det;
    const dz = (e1 * bcz + e2 * caz + e3 * abz) / det;
    const step = Math.hypot(dx, dy, dz);
    if (!(step < 0.2)) return null;
    x += dx;
    y += dy;
    z += dz;
    if (step <= NEWTON_DONE) {
      problem.jet(x, y, z, jet);
      const scale = problem.scale(x, y);
      const ok = scale > 0 && Math.abs(jet[0] as number) <= 1e-11 * scale && Math.abs(jet[1] as number) <= 1e-11 * scale && Math.abs(jet[2] as number) <= 1e-9 * scale;
      if (!ok) return null;
      // A box's cusp must lie in the box; on a torus the angles wrap.
      if (!problem.periodic) return Math.abs(x) <= Math.PI && Math.abs(y) <= Math.PI && problem.degeneracy(x, y, z) >= CROSSING ? { u: x, v: y, phi: wrapAngle(z) } : null;
      return { u: wrapAngle(x), v: wrapAngle(y), phi: wrapAngle(z) };
    }
  }
  return null;
}

/** The difference of two u or v coordinates: the short way round on a torus, as it is in a box. */
const uvDifference = (problem: SliceProblem, d: number): number => (problem.periodic ? wrapAngle(d) : d);

/** Cusps of the slice, unvalidated inputs (shared by the cusp loop). */
export function sliceCuspsUnchecked(problem: SliceProblem): SliceCusp[] {
  return runSliceToEnd(sliceCuspSteps(problem), problem);
}

/** The steps of sliceCuspsUnchecked (run with runSliceSteps): the slice's branches, then one Newton solve a step. */
export function* sliceCuspSteps(problem: SliceProblem): SliceSteps<SliceCusp[]> {
  const cusps: SliceCusp[] = [];
  for (const b of yield* sliceBranchSteps(problem)) {
    const p = b.points, c = b.curvature;
    for (let k = 0; k + 1 < c.length; k++) {
      const here = c[k] as number, next = c[k + 1] as number;
      if (!(here * next < 0 || (here === 0 && k > 0))) continue;
      const s = Math.abs(here) <= Math.abs(next) ? k : k + 1;
      const sx = p[3 * s] as number, sy = p[3 * s + 1] as number, sz = p[3 * s + 2] as number;
      const cusp = newtonCusp(problem, sx, sy, sz);
      yield;
      if (!cusp) continue;
      if (Math.hypot(uvDifference(problem, cusp.u - sx), uvDifference(problem, cusp.v - sy), wrapAngle(cusp.phi - sz)) > SEED_REACH) continue;
      const seen = cusps.some(
        (q) => Math.hypot(uvDifference(problem, q.u - cusp.u), uvDifference(problem, q.v - cusp.v), wrapAngle(q.phi - cusp.phi)) < SAME_CUSP,
      );
      if (!seen) cusps.push(cusp);
    }
  }
  return cusps;
}
