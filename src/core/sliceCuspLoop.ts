// A closed path around a cusp of a joint-space slice (sliceProblem.ts) that changes the assembly mode without a singularity (Innocenti & Parenti-Castelli 1998; issue 11 §3); one construction for the 3RRR and the 3-RPR.
//
// Near a cusp the closure is locally a cubic in δ = φ − φc: f ≈ ∇f·Δ + (∇f′·Δ)·δ + f‴·δ³/6 (gradients in the slice's
// coordinates u, v at the cusp). Its three roots are real inside the horn, which opens along the direction where the
// constant term vanishes (Δ ⟂ ∇f) and the linear one has the sign opposite to f‴: that is the horn's axis. The loop is
// the circle of radius ρ about the cusp, started on the axis (inside the horn) and run counter-clockwise: it leaves the
// horn across one branch and re-enters across the other, where each time the middle root and one outer root meet; the
// other outer root goes round undisturbed and comes back as the opposite outer root. ρ is the largest of RADII for
// which this holds when the loop is followed (sliceRootFollow.ts): exactly two crossings of singular curves, the outer
// root real all along, its |type2| ≥ 1e-3 all along, and back as the other outer root. In a box the circle must also
// stay inside it (the joints within their ranges).
import { FORWARD_FIELDS, FORWARD_STRIDE } from './legsTriangleForward';
import type { SliceCusp } from './sliceCusps';
import type { SliceProblem } from './sliceProblem';
import { sliceFollowRoot, type SliceType2 } from './sliceRootFollow';
import { wrapAngle } from './vec';

/**
 * A loop round a cusp, in the coordinates of the function that returns it: (u, v) normalised to [−π, π]² here, the
 * robot's own joints (crank angles in radians, leg lengths) in each robot's adapter (threeRRRCuspLoop, threeRPRCuspLoop).
 */
export type SliceCuspLoop<Cusp = SliceCusp> = {
  cusp: Cusp;
  /** Unit vector in the joint plane from the cusp into its horn. */
  axis: [number, number];
  /** Radius of the loop, in the joints' unit. */
  radius: number;
  /** The closed loop, counter-clockwise, first vertex = last = the start inside the horn, ≤ 0.5° of the period (or of the stroke) apart, inside the box. */
  points: [number, number][];
  /** The outer solution to start on (φ at the start) and the one it comes back as after one turn. */
  startPhi: number;
  endPhi: number;
  /** Smallest |type2| of the followed solution along the loop (det A with unit leg directions over the circumradius). */
  minType2: number;
};

const DEG = Math.PI / 180;
/** Loop radii tried, largest first. */
export const CUSP_LOOP_RADII = [8, 6, 4, 3, 2, 1.5, 1, 0.7, 0.5, 0.35, 0.25].map((d) => d * DEG);
/** The followed solution must keep |type2| at least this (issue 11 §3). */
export const CUSP_LOOP_MIN_TYPE2 = 1e-3;

const jet = new Float64Array(12);
const buffer = new Float64Array(6 * FORWARD_STRIDE);

/** The horn's axis at a cusp: ⟂ ∇f (in u, v), on the side where (∇f′ · axis)·f‴ < 0. Null when ∇f vanishes. Not validated. */
export function sliceCuspAxis(problem: SliceProblem, cusp: SliceCusp): [number, number] | null {
  problem.jet(cusp.u, cusp.v, cusp.phi, jet);
  const fx = jet[4] as number, fy = jet[8] as number;
  const len = Math.hypot(fx, fy);
  if (!(len > 0) || !Number.isFinite(len)) return null;
  let ax = -fy / len, ay = fx / len;
  if (((jet[5] as number) * ax + (jet[9] as number) * ay) * (jet[3] as number) > 0) {
    ax = -ax;
    ay = -ay;
  }
  return [ax, ay];
}

/** Real roots (φ) of the forward problem at (u, v). */
function realRoots(problem: SliceProblem, t1: number, t2: number): number[] {
  const out: number[] = [];
  if (problem.forwardInto(t1, t2, buffer) === 0) return out;
  for (let k = 0; k < 6; k++) {
    const o = k * FORWARD_STRIDE;
    if (buffer[o + FORWARD_FIELDS.real] === 1) out.push(buffer[o + FORWARD_FIELDS.phiRe] as number);
  }
  return out;
}

/** The circle of radius ρ about the cusp from the axis, counter-clockwise, closed, vertices ≤ 0.5° apart (wrapped on a torus). */
function circle(cusp: SliceCusp, axis: [number, number], radius: number, periodic: boolean): [number, number][] {
  const n = Math.max(48, Math.ceil((2 * Math.PI * radius) / (0.5 * DEG)));
  const start = Math.atan2(axis[1], axis[0]);
  const points: [number, number][] = [];
  for (let k = 0; k <= n; k++) {
    const a = start + (k === n ? 0 : (2 * Math.PI * k) / n);
    const u = cusp.u + radius * Math.cos(a), v = cusp.v + radius * Math.sin(a);
    points.push(periodic ? [wrapAngle(u), wrapAngle(v)] : [u, v]);
  }
  return points;
}

/**
 * The horn's three roots at distance ρ along the axis, lowest first: predicted by the local cubic close to the cusp
 * (δ = 0, ±√(−6s·∇f′·axis / f‴) at s = ρ/50) and followed out along the axis. Null when they cannot be followed apart.
 */
function hornRoots(problem: SliceProblem, type2: SliceType2, scale: number, cusp: SliceCusp, axis: [number, number], radius: number): [number, number, number] | null {
  problem.jet(cusp.u, cusp.v, cusp.phi, jet);
  const s = radius / 50;
  const spread = Math.sqrt((-6 * s * ((jet[5] as number) * axis[0] + (jet[9] as number) * axis[1])) / (jet[3] as number));
  if (!Number.isFinite(spread) || !(spread > 0)) return null;
  const path: [number, number][] = [
    [cusp.u + s * axis[0], cusp.v + s * axis[1]],
    [cusp.u + radius * axis[0], cusp.v + radius * axis[1]],
  ];
  const roots: number[] = [];
  for (const delta of [-spread, 0, spread]) {
    const followed = sliceFollowRoot(problem, type2, scale, path, cusp.phi + delta);
    if (!followed.tracked || !followed.real) return null;
    roots.push(followed.phi[1] as number);
  }
  const [low, mid, high] = roots as [number, number, number];
  // Still three distinct roots in the same order about φc.
  if (!(wrapAngle(low - cusp.phi) < wrapAngle(mid - cusp.phi) && wrapAngle(mid - cusp.phi) < wrapAngle(high - cusp.phi))) return null;
  return [low, mid, high];
}

/** The loop of one radius, or null when it does not do what the loop is for. */
function loopOfRadius(problem: SliceProblem, type2: SliceType2, scale: number, cusp: SliceCusp, axis: [number, number], radius: number): SliceCuspLoop | null {
  // In a box the loop must keep the joints within their ranges.
  if (!problem.periodic && (Math.abs(cusp.u) + radius > Math.PI || Math.abs(cusp.v) + radius > Math.PI)) return null;
  const horn = hornRoots(problem, type2, scale, cusp, axis, radius);
  if (!horn) return null;
  const points = circle(cusp, axis, radius, problem.periodic);
  // Exactly two changes of the real count along the loop: the horn's two branches and nothing else.
  let changes = 0;
  let previous = -1;
  for (const [t1, t2] of points) {
    const count = realRoots(problem, t1, t2).length;
    if (previous >= 0 && count !== previous) changes++;
    previous = count;
  }
  if (changes !== 2) return null;
  // One outer root goes round undisturbed (which one depends on the sense of the loop); the other meets the middle one.
  for (const [from, to] of [
    [horn[2], horn[0]],
    [horn[0], horn[2]],
  ] as const) {
    const followed = sliceFollowRoot(problem, type2, scale, points, from);
    const end = followed.phi[followed.phi.length - 1] as number;
    if (followed.tracked && followed.real && followed.minType2 >= CUSP_LOOP_MIN_TYPE2 && Math.abs(wrapAngle(end - to)) <= 1e-6) {
      return { cusp: { ...cusp }, axis, radius, points, startPhi: from, endPhi: to, minType2: followed.minType2 };
    }
  }
  return null;
}

/**
 * The loop around a cusp of the slice that turns one outer solution of its horn into the other without a singularity:
 * the circle about the cusp of the largest radius in CUSP_LOOP_RADII (8° down to 0.25° in u, v) that crosses singular
 * curves exactly twice and along which the outer solution, followed by continuation, stays real with |type2| ≥ 1e-3
 * and comes back as the other outer solution; it starts on the horn's axis. Null when no radius does. Not validated.
 */
export function sliceCuspLoop(problem: SliceProblem, type2: SliceType2, scale: number, cusp: SliceCusp): SliceCuspLoop | null {
  const axis = sliceCuspAxis(problem, cusp);
  if (!axis) return null;
  for (const radius of CUSP_LOOP_RADII) {
    const loop = loopOfRadius(problem, type2, scale, cusp, axis, radius);
    if (loop) return loop;
  }
  return null;
}

/** The cusp of the list nearest (u, v) (angles modulo 2π on a torus), or null when there is none. */
export function nearestSliceCusp(cusps: readonly SliceCusp[], periodic: boolean, u: number, v: number): SliceCusp | null {
  let best: SliceCusp | null = null;
  let bestDistance = Infinity;
  for (const c of cusps) {
    const d = periodic ? Math.hypot(wrapAngle(c.u - u), wrapAngle(c.v - v)) : Math.hypot(c.u - u, c.v - v);
    if (d < bestDistance) {
      bestDistance = d;
      best = c;
    }
  }
  return best ? { ...best } : null;
}
