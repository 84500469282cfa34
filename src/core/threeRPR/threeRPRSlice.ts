// The 3-RPR joint-space slice at fixed ρ3: real-solution counts, singular curves and cusps over (ρ1, ρ2) ∈ [rmin, rmax]², by the shared slice (sliceCurves.ts, sliceCusps.ts, sliceCountGrid.ts, sliceTask.ts) on the box of the legs' stroke.
//
// The slice's coordinates are normalised: u = −π + 2π·(ρ1 − rmin)/(rmax − rmin), v likewise for ρ2, so the shared step
// rule, grid and tolerances apply unchanged (a step of 0.5° is 1/720 of the stroke). The closure is the legs-to-
// triangle one with leg 1 first (base A1, the platform's sides d1, d3 about β): its bases are fixed and its legs move,
// ∂(ρ1²)/∂u = 2ρ1·(rmax − rmin)/(2π). Where the Cramer determinant and both numerators vanish together the closure has a
// double root that is two assemblies with the same φ, not two meeting: such points are neither curve nor cusp (the
// tracer drops seeds there, the cusp search such triple roots).
import { closureProblem, legsTriangleClosureDegeneracy, legsTriangleClosureJet, legsTriangleClosureScale } from '../legsTriangleClosure';
import { assertGridSide, sliceGrid } from '../sliceCountGrid';
import { sliceCuspsUnchecked, type SliceCusp } from '../sliceCusps';
import { runSliceToEnd, sliceBranchesUnchecked, sliceCurveSteps, type SliceBranch } from '../sliceCurves';
import type { SliceProblem } from '../sliceProblem';
import { sliceTask, type SliceTask } from '../sliceTask';
import { assertFinite } from '../validate';
import { assertThreeRPRGeometry, threeRPRDesignSize, threeRPRShape, type ThreeRPRGeometry } from './threeRPR';
import { threeRPRForwardInto } from './threeRPRForward';

export type ThreeRPRCusp = { rho1: number; rho2: number; phi: number };

/** The normalised coordinate's map to a leg length and back: ρ = rmin + (u + π)·k with k = (rmax − rmin)/(2π). */
export function threeRPRSliceScale(g: ThreeRPRGeometry): { toLength: (u: number) => number; toCoordinate: (rho: number) => number; perRadian: number } {
  const k = (g.rmax - g.rmin) / (2 * Math.PI);
  return { toLength: (u) => g.rmin + (u + Math.PI) * k, toCoordinate: (rho) => (rho - g.rmin) / k - Math.PI, perRadian: k };
}

/**
 * The slice (g, ρ3) as a SliceProblem over the stroke's box (geometry read at each call: pass a copy when it may
 * change). Inputs are not validated.
 */
export function threeRPRSliceProblem(g: ThreeRPRGeometry, rho3: number): SliceProblem {
  const shape = threeRPRShape(g);
  const k = (g.rmax - g.rmin) / (2 * Math.PI);
  const length = Math.max(threeRPRDesignSize(g), g.rmax, rho3);
  const problem = closureProblem;
  const setFamily = (u: number, v: number): void => {
    const r1 = g.rmin + (u + Math.PI) * k, r2 = g.rmin + (v + Math.PI) * k;
    problem.s = g.d1;
    problem.t = g.d3;
    problem.cb = shape.at1.x;
    problem.sb = shape.at1.y;
    problem.ux = g.A2x;
    problem.uy = 0;
    problem.vx = g.A3x;
    problem.vy = g.A3y;
    problem.u1x = 0;
    problem.u1y = 0;
    problem.u2x = 0;
    problem.u2y = 0;
    problem.v1x = 0;
    problem.v1y = 0;
    problem.v2x = 0;
    problem.v2y = 0;
    problem.L1 = r1 * r1;
    problem.L2 = r2 * r2;
    problem.L3 = rho3 * rho3;
    problem.L11 = 2 * r1 * k;
    problem.L12 = 0;
    problem.L21 = 0;
    problem.L22 = 2 * r2 * k;
    problem.L31 = 0;
    problem.L32 = 0;
  };
  let key: string | null = null;
  return {
    get key() {
      key ??= `3rpr ${g.A2x} ${g.A3x} ${g.A3y} ${g.d1} ${g.d2} ${g.d3} ${g.rmin} ${g.rmax} ${rho3}`;
      return key;
    },
    periodic: false,
    jet: (u, v, phi, out) => {
      setFamily(u, v);
      legsTriangleClosureJet(phi, out);
    },
    scale: (u, v) => {
      setFamily(u, v);
      return legsTriangleClosureScale();
    },
    degeneracy: (u, v, phi) => {
      setFamily(u, v);
      return legsTriangleClosureDegeneracy(phi, length);
    },
    forwardInto: (u, v, out) => threeRPRForwardInto(g, g.rmin + (u + Math.PI) * k, g.rmin + (v + Math.PI) * k, rho3, out),
  };
}

function assertSlice(g: ThreeRPRGeometry, rho3: number): void {
  assertThreeRPRGeometry(g);
  assertFinite(rho3, 'rho3');
  if (!(rho3 >= 0)) throw new RangeError(`rho3 must be a length ≥ 0 (got ${rho3})`);
}

/** A slice cusp in leg lengths. */
export function threeRPRCuspOf(g: ThreeRPRGeometry): (c: SliceCusp) => ThreeRPRCusp {
  const { toLength } = threeRPRSliceScale(g);
  return (c) => ({ rho1: toLength(c.u), rho2: toLength(c.v), phi: c.phi });
}

/**
 * The number of real forward solutions (0–6) at the centres of an n × n grid over (ρ1, ρ2) ∈ [rmin, rmax]² at this ρ3:
 * entry j·n + i is at ρ1 = rmin + (i + ½)·(rmax − rmin)/n, ρ2 = rmin + (j + ½)·(rmax − rmin)/n. A degenerate cell (a
 * continuum of assemblies) counts 0. RangeError for a bad geometry, a non-finite or negative ρ3, or n not an integer
 * in 2…1024.
 */
export function threeRPRRealCountGrid(g: ThreeRPRGeometry, rho3: number, n: number): Uint8Array {
  assertSlice(g, rho3);
  assertGridSide(n);
  return sliceGrid(threeRPRSliceProblem(g, rho3), n).counts.slice();
}

/** The traced curves of double roots in (u, v, φ) (normalised coordinates, threeRPRSliceScale), for views and tests that need the merged root φ too. */
export function threeRPRJointSingularBranches(g: ThreeRPRGeometry, rho3: number): SliceBranch[] {
  assertSlice(g, rho3);
  return sliceBranchesUnchecked(threeRPRSliceProblem(g, rho3)).map((b) => ({ points: b.points.slice(), curvature: b.curvature.slice(), closed: b.closed }));
}

/**
 * Joint-space singular curves of the 3-RPR at fixed ρ3: polylines in (ρ1, ρ2) ∈ [rmin, rmax]² where two real forward
 * solutions meet (a double root φ of the closure), ending where they leave the stroke's box (an on-curve vertex on its
 * edge). Every vertex has some φ with |f|, |∂f/∂φ| ≤ 1e-11·max over φ of |f| (f the closure); neighbouring vertices
 * are at most 0.75/360 of the stroke apart in each leg. A closed curve is returned with its first vertex repeated at
 * its end. [] when no two real solutions meet within the stroke. RangeError for a bad geometry or a bad ρ3.
 */
export function threeRPRJointSingularCurves(g: ThreeRPRGeometry, rho3: number): [number, number][][] {
  assertSlice(g, rho3);
  const problem = threeRPRSliceProblem(g, rho3);
  const { toLength } = threeRPRSliceScale(g);
  return runSliceToEnd(sliceCurveSteps(problem), problem).map((line) => line.map(([u, v]): [number, number] => [toLength(u), toLength(v)]));
}

/**
 * Cusps of the 3-RPR joint-space slice at fixed ρ3: the (ρ1, ρ2) within the stroke where three real forward solutions
 * meet, with φ the triple root, by Newton on f = ∂f/∂φ = ∂²f/∂φ² = 0 (every cusp on a traced singular curve); points
 * where two assemblies merely share φ are not cusps. [] when the slice has none. RangeError for a bad geometry or ρ3.
 */
export function threeRPRCusps(g: ThreeRPRGeometry, rho3: number): ThreeRPRCusp[] {
  assertSlice(g, rho3);
  return threeRPRCuspsUnchecked(g, rho3);
}

/** Cusps of the slice, unvalidated inputs (shared by the cusp loop). */
export function threeRPRCuspsUnchecked(g: ThreeRPRGeometry, rho3: number): ThreeRPRCusp[] {
  return sliceCuspsUnchecked(threeRPRSliceProblem(g, rho3)).map(threeRPRCuspOf(g));
}

/** What the 3-RPR slice is made of: counts at the centres of the 128² grid (threeRPRRealCountGrid's layout), curves and cusps in leg lengths. */
export type ThreeRPRJointSlice = { n: number; counts: Uint8Array; curves: [number, number][][]; cusps: ThreeRPRCusp[] };

/**
 * The slice of the 3-RPR at ρ3 (geometry copied now) as a task run a few ms at a time between frames where no worker
 * runs; run to its end it gives exactly threeRPRRealCountGrid (128), threeRPRJointSingularCurves and threeRPRCusps.
 */
export function threeRPRJointSliceTask(geometry: ThreeRPRGeometry, rho3: number): SliceTask<ThreeRPRJointSlice> {
  assertSlice(geometry, rho3);
  const g = { ...geometry };
  const { toLength } = threeRPRSliceScale(g);
  const cusp = threeRPRCuspOf(g);
  return sliceTask(threeRPRSliceProblem(g, rho3), (s) => ({
    n: s.n,
    counts: s.counts,
    curves: s.curves.map((line) => line.map(([u, v]): [number, number] => [toLength(u), toLength(v)])),
    cusps: s.cusps.map(cusp),
  }));
}

/** The whole slice at once, as the lab's worker computes it: the 128² counts, the curves and the cusps (one grid solve, shared by all three). */
export function threeRPRJointSlice(g: ThreeRPRGeometry, rho3: number): ThreeRPRJointSlice {
  const task = threeRPRJointSliceTask(g, rho3);
  return task.run(() => false) as ThreeRPRJointSlice;
}
