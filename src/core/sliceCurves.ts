// Joint-space singular curves of a slice (sliceProblem.ts): where two real forward solutions meet, traced as curves of double roots in (u, v, φ) (DESIGN.md §3); one tracer for the 3RRR's torus of crank angles and the 3-RPR's box of leg lengths.
//
// A double root of the closure f(φ; u, v) (legsTriangleClosure.ts) satisfies f = 0 and ∂f/∂φ = 0: two equations in
// three unknowns, a curve in (u, v, φ) whose projection onto (u, v) is the singular curve. On the 3-torus it is smooth
// and closed (its projection has cusps where the 3-D tangent is vertical, at the triple roots; sliceCusps.ts); in a
// box it may also end on the box's edges (a joint at the end of its range), where the tracer puts an on-curve vertex.
//  1. Seeds: on the grid of real-solution counts (sliceCountGrid.ts) every edge whose count changes is crossed by a
//     curve; the pair of roots that turned complex there gives φ, and Newton (minimum-norm, on both equations) lands on
//     the curve. Small closed curves that fall between grid nodes are caught where the nearest pair of roots is
//     closest to merging (a local minimum over the grid of its distance from a double root).
//  2. Tracing: pseudo-arclength predictor–corrector (Allgower & Georg, "Numerical Continuation Methods", ch. 2) with the
//     exact Jacobian, steps of at most 0.5° in (u, v, φ), until the curve closes on itself or leaves the box.
//  3. Every grid edge a traced curve crosses is marked, so the seeds along it are not traced again.
//  4. f also has double roots where two distinct assemblies share φ (the loop differences dependent, SliceProblem.degeneracy):
//     curves of their own along which nothing is singular and the real count does not change; seeds on them are dropped.
// Vertices are Newton-converged points of the curve (|f|, |∂f/∂φ| ≤ 1e-11 of max over φ of |f|), never interpolated.
// The tracing is written as generators that pause between steps of microseconds (a grid row, a Newton-corrected vertex,
// a seed): run to the end they are the one-shot functions; the slice tasks run them a few ms at a time between frames
// where no worker can (issue 11 §6). Nothing in the module scratch outlives a pause.
import { GRID_STEP_NODES, realCountGridAngle, sliceGridDone, sliceGridMemo, sliceGridNodes, type RealCountGrid } from './sliceCountGrid';
import type { SliceProblem } from './sliceProblem';
import { wrapAngle } from './vec';

/** One traced curve of double roots: vertices (u, v, φ) interleaved (unwrapped on a torus), and ∂²f/∂φ² over max |f| at each. */
export type SliceBranch = {
  points: Float64Array;
  /** ∂²f/∂φ² / max over φ of |f| at each vertex: it changes sign at a cusp. */
  curvature: Float64Array;
  /** True when the last vertex is the first again (up to multiples of 2π): the curve closed on itself. */
  closed: boolean;
};

const TWO_PI = 2 * Math.PI;
const DEG = Math.PI / 180;
/** Side of the seed grid: 2.8° cells (1/128 of the box), the resolution the slice view shades its regions at (shared through the memo). */
export const JOINT_SEED_SIDE = 128;
/** Largest step along the curve (radians in (u, v, φ)): accepted vertices are at most 1.5 steps, 0.75°, apart. */
const STEP_MAX = 0.5 * DEG;
const STEP_MIN = 1e-7;
/** A step is refused when the tangent turns by more than 15° (the chord then strays from the curve), widened below 5°. */
const COS_TURN_MAX = Math.cos(15 * DEG);
const COS_TURN_EASY = Math.cos(5 * DEG);
const MAX_VERTICES = 40000;
/** Accepted vertices have |f| and |∂f/∂φ| below this fraction of max over φ of |f| (DESIGN.md §2 asks for 1e-9). */
const VERTEX_TOLERANCE = 1e-11;
/** Newton has converged when its step is below this (radians). */
const NEWTON_DONE = 1e-12;
/** Below this a double root is two assemblies crossing in φ, not meeting (SliceProblem.degeneracy). */
const CROSSING = 1e-8;
/** A seed within this distance (radians, in (u, v, φ)) of a traced segment lies on a curve already traced. */
const SAME_CURVE = 0.1 * DEG;

// Module-local handle on the wrap used per evaluation: one namespace lookup at load instead of one per call where
// imports are compiled to namespace property reads (test runners, dev servers); a bundler makes it a plain reference.
const wrap = wrapAngle;
/** The difference of two u or v coordinates: the short way round on a torus, as it is in a box. */
const wrapUV = (d: number): number => (slice.periodic ? wrap(d) : d);

const jet = new Float64Array(12);
/** The slice being traced: set by whoever resumes a generator of this module (runSliceSteps), before every step. */
const slice = { problem: null as SliceProblem | null, periodic: true };

/** A paused computation of this module: `yield` marks the pauses, the return value is the result. */
export type SliceSteps<T> = Generator<void, T, void>;

/**
 * Resumes `steps` on the slice until it returns, or until `stop()` says so (asked after each step): the module's
 * slice is set before every step, so another slice computed during a pause cannot disturb this one. The result when
 * it returned, else undefined.
 */
export function runSliceSteps<T>(steps: SliceSteps<T>, problem: SliceProblem, stop: () => boolean = () => false): { done: true; value: T } | { done: false } {
  for (;;) {
    slice.problem = problem;
    slice.periodic = problem.periodic;
    const r = steps.next();
    slice.problem = null;
    if (r.done) return { done: true, value: r.value };
    if (stop()) return { done: false };
  }
}

/** Runs `steps` to the end (the one-shot functions). */
export const runSliceToEnd = <T>(steps: SliceSteps<T>, problem: SliceProblem): T => (runSliceSteps(steps, problem) as { done: true; value: T }).value;

/** The slice of the step being run. */
const problemOf = (): SliceProblem => slice.problem as SliceProblem;
/** Corrector output: the point and the unit tangent there. */
const point = new Float64Array(3);
const tangent = new Float64Array(3);

function evaluate(t1: number, t2: number, phi: number): void {
  problemOf().jet(t1, t2, phi, jet);
}

/** True when the last evaluated point is on the curve to VERTEX_TOLERANCE of max |f| (evaluated there). */
function onCurve(t1: number, t2: number): boolean {
  const scale = problemOf().scale(t1, t2);
  const tol = VERTEX_TOLERANCE * scale;
  return scale > 0 && Math.abs(jet[0] as number) <= tol && Math.abs(jet[1] as number) <= tol;
}

/** Unit tangent of the curve at the last evaluated point (∇f × ∇f_φ), oriented along (ox, oy, oz); false where it vanishes. */
/**
 * Whether setTangent turned ∇f × ∇f_φ round to follow its heading (−1) or not (1). That raw vector is continuous
 * along the curve (through cusps too, where it points along φ), so a change of this sign between two vertices means
 * the step landed on another strand of the curve — across the thin horn next to a cusp — not further along its own.
 */
let tangentFlip: 1 | -1 = 1;

function setTangent(ox: number, oy: number, oz: number): boolean {
  const ax = jet[4] as number, ay = jet[8] as number, az = jet[1] as number;
  const bx = jet[5] as number, by = jet[9] as number, bz = jet[2] as number;
  let tx = ay * bz - az * by, ty = az * bx - ax * bz, tz = ax * by - ay * bx;
  const len = Math.sqrt(tx * tx + ty * ty + tz * tz);
  if (!(len > 0) || !Number.isFinite(len)) return false;
  const sign = tx * ox + ty * oy + tz * oz < 0 ? -1 : 1;
  tangentFlip = sign;
  tx *= sign / len;
  ty *= sign / len;
  tz *= sign / len;
  tangent[0] = tx;
  tangent[1] = ty;
  tangent[2] = tz;
  return true;
}

/**
 * Newton from (x, y, z) on f = 0, ∂f/∂φ = 0 and, when (tx, ty, tz) is not zero, the pseudo-arclength condition
 * t·(p − p0) = 0 (else the minimum-norm step). Leaves the point in `point` (jet evaluated there); returns the number
 * of iterations, or −1 when Newton failed or the point is not on the curve.
 */
function correct(x: number, y: number, z: number, tx: number, ty: number, tz: number): number {
  const x0 = x, y0 = y, z0 = z;
  const arclength = tx !== 0 || ty !== 0 || tz !== 0;
  for (let it = 1; it <= 12; it++) {
    evaluate(x, y, z);
    const f = jet[0] as number, fp = jet[1] as number;
    let ax = jet[4] as number, ay = jet[8] as number, az = jet[1] as number;
    let bx = jet[5] as number, by = jet[9] as number, bz = jet[2] as number;
    const na = Math.sqrt(ax * ax + ay * ay + az * az), nb = Math.sqrt(bx * bx + by * by + bz * bz);
    if (!(na > 0 && nb > 0 && Number.isFinite(na + nb))) return -1;
    ax /= na;
    ay /= na;
    az /= na;
    bx /= nb;
    by /= nb;
    bz /= nb;
    const e1 = -f / na, e2 = -fp / nb;
    let dx: number, dy: number, dz: number;
    if (arclength) {
      const e3 = -(tx * (x - x0) + ty * (y - y0) + tz * (z - z0));
      // Cramer on the rows a, b, t.
      const cx = by * tz - bz * ty, cy = bz * tx - bx * tz, cz = bx * ty - by * tx;
      const d = ax * cx + ay * cy + az * cz;
      if (!(Math.abs(d) > 1e-12)) return -1;
      // Solution = (e1·(b × t) + e2·(t × a) + e3·(a × b)) / det.
      const px = ty * az - tz * ay, py = tz * ax - tx * az, pz = tx * ay - ty * ax;
      const qx = ay * bz - az * by, qy = az * bx - ax * bz, qz = ax * by - ay * bx;
      dx = (e1 * cx + e2 * px + e3 * qx) / d;
      dy = (e1 * cy + e2 * py + e3 * qy) / d;
      dz = (e1 * cz + e2 * pz + e3 * qz) / d;
    } else {
      // Minimum-norm step: Jᵀ(JJᵀ)⁻¹e with unit rows a, b.
      const ab = ax * bx + ay * by + az * bz;
      const d = 1 - ab * ab;
      if (!(d > 1e-12)) return -1;
      const y1 = (e1 - ab * e2) / d, y2 = (e2 - ab * e1) / d;
      dx = y1 * ax + y2 * bx;
      dy = y1 * ay + y2 * by;
      dz = y1 * az + y2 * bz;
    }
    const step = Math.sqrt(dx * dx + dy * dy + dz * dz);
    if (!(step < 0.3)) return -1;
    x += dx;
    y += dy;
    z += dz;
    if (step <= NEWTON_DONE) {
      evaluate(x, y, z);
      if (!onCurve(x, y)) return -1;
      point[0] = x;
      point[1] = y;
      point[2] = z;
      return it;
    }
  }
  return -1;
}

/** The square's edge index of an unwrapped coordinate's copy on a torus: u − 2πk ∈ (−π, π] (the copy owns its upper edge). */
const copyOf = (angle: number): number => Math.ceil((angle - Math.PI) / TWO_PI);

/**
 * Where the step from (x, y, z) to (nx, ny, nz) leaves the box [−π, π]²: the curve's own point on the first edge the
 * step crosses, into `point` (jet evaluated there). False when Newton does not find it there.
 */
function exitPoint(x: number, y: number, z: number, nx: number, ny: number, nz: number): boolean {
  let tau = Infinity, axis: 0 | 1 = 0, edge = 0;
  if (Math.abs(nx) > Math.PI) {
    edge = nx > 0 ? Math.PI : -Math.PI;
    tau = (edge - x) / (nx - x);
  }
  if (Math.abs(ny) > Math.PI) {
    const e = ny > 0 ? Math.PI : -Math.PI;
    const t = (e - y) / (ny - y);
    if (t < tau) {
      tau = t;
      axis = 1;
      edge = e;
    }
  }
  const t = Math.min(1, Math.max(0, tau));
  if (!solveOnEdge(axis, edge, axis === 0 ? y + t * (ny - y) : x + t * (nx - x), z + t * (nz - z))) return false;
  return Math.abs(axis === 0 ? (point[1] as number) : (point[0] as number)) <= Math.PI;
}

/**
 * Follows the curve from (x, y, z) along direction `sign` of its tangent until it closes on the start, leaves the box
 * (in a slice that is not a torus: its last vertex is then on the box's edge) or can go no further. Appends the
 * vertices after the start to `pts` and their curvatures to `curv`; true when it closed (the last vertex appended is
 * then the start, shifted by whole turns).
 */
function* follow(x: number, y: number, z: number, sign: 1 | -1, pts: number[], curv: number[], scaleAt: (t1: number, t2: number) => number): SliceSteps<boolean> {
  evaluate(x, y, z);
  // Direction `sign` of the raw ∇f × ∇f_φ.
  const ax = jet[4] as number, ay = jet[8] as number, az = jet[1] as number;
  const bx = jet[5] as number, by = jet[9] as number, bz = jet[2] as number;
  if (!setTangent(sign * (ay * bz - az * by), sign * (az * bx - ax * bz), sign * (ax * by - ay * bx))) return false;
  const flip = tangentFlip;
  const sx = x, sy = y, sz = z;
  let tx = tangent[0] as number, ty = tangent[1] as number, tz = tangent[2] as number;
  const startTx = tx, startTy = ty, startTz = tz;
  let h = 0.5 * STEP_MAX;
  let travelled = 0;
  for (let n = 0; n < MAX_VERTICES; ) {
    // A pause between vertices: the state is in the locals above.
    yield;
    // Closing: the start is ahead within a step, on the same heading.
    if (travelled > 4 * STEP_MAX) {
      const dx = wrapUV(sx - x), dy = wrapUV(sy - y), dz = wrap(sz - z);
      const d = Math.sqrt(dx * dx + dy * dy + dz * dz);
      if (d <= 1.5 * STEP_MAX && dx * tx + dy * ty + dz * tz > 0.5 * d && startTx * tx + startTy * ty + startTz * tz > 0.5) {
        pts.push(x + dx, y + dy, z + dz);
        evaluate(x + dx, y + dy, z + dz);
        curv.push((jet[2] as number) / scaleAt(x + dx, y + dy));
        return true;
      }
    }
    const its = correct(x + h * tx, y + h * ty, z + h * tz, tx, ty, tz);
    let accepted = false;
    if (its > 0) {
      const nx = point[0] as number, ny = point[1] as number, nz = point[2] as number;
      const dx = nx - x, dy = ny - y, dz = nz - z;
      const d = Math.sqrt(dx * dx + dy * dy + dz * dz);
      // A step onto another strand (the raw tangent turned round) is refused like a too sharp turn.
      if (d <= 1.5 * h && setTangent(tx, ty, tz) && tangentFlip === flip) {
        const turn = (tangent[0] as number) * tx + (tangent[1] as number) * ty + (tangent[2] as number) * tz;
        if (turn >= COS_TURN_MAX && !slice.periodic && (Math.abs(nx) > Math.PI || Math.abs(ny) > Math.PI)) {
          // Leaving the box: end on its edge, at the curve's own point there (or try a shorter step).
          if (exitPoint(x, y, z, nx, ny, nz)) {
            const ex = point[0] as number, ey = point[1] as number, ez = point[2] as number;
            pts.push(ex, ey, ez);
            curv.push((jet[2] as number) / scaleAt(ex, ey));
            return false;
          }
        } else if (turn >= COS_TURN_MAX) {
          accepted = true;
          pts.push(nx, ny, nz);
          curv.push((jet[2] as number) / scaleAt(nx, ny));
          n++;
          travelled += d;
          x = nx;
          y = ny;
          z = nz;
          tx = tangent[0] as number;
          ty = tangent[1] as number;
          tz = tangent[2] as number;
          if (its <= 3 && turn >= COS_TURN_EASY) h = Math.min(STEP_MAX, 1.5 * h);
        }
      }
    }
    if (!accepted) {
      h *= 0.5;
      if (h < STEP_MIN) return false;
    }
  }
  return false;
}

/** All traced curves of the slice, with the bookkeeping that keeps seeds from being traced twice. */
class JointTracer {
  readonly branches: SliceBranch[] = [];
  private readonly n: number;
  private readonly w: number;
  /** Crossings of traced curves per grid edge: 2·node for the edge to the right neighbour, 2·node + 1 for the one above. */
  readonly marks: Uint16Array;
  /** Vertex buckets by grid cell, for the same-curve test: head[cell] → vertex, nextInCell[vertex] → vertex. */
  private readonly head: Int32Array;
  private nextInCell: Int32Array = new Int32Array(1024);
  /** All traced vertices (θ1, θ2, φ) interleaved, and whether vertex k is joined to vertex k + 1. */
  private all: Float64Array = new Float64Array(3 * 1024);
  private joined: Uint8Array = new Uint8Array(1024);
  private vertexCount = 0;

  constructor(n: number) {
    this.n = n;
    this.w = TWO_PI / n;
    this.marks = new Uint16Array(2 * n * n);
    this.head = new Int32Array(n * n).fill(-1);
  }

  /** Grid cell (nearest node) of a coordinate pair: wrapped on a torus, clamped to the box. */
  private cellOf(t1: number, t2: number): number {
    const n = this.n;
    if (!slice.periodic) {
      const i = Math.min(n - 1, Math.max(0, Math.round((t1 + Math.PI) / this.w - 0.5)));
      const j = Math.min(n - 1, Math.max(0, Math.round((t2 + Math.PI) / this.w - 0.5)));
      return j * n + i;
    }
    const i = ((Math.round((wrap(t1) + Math.PI) / this.w - 0.5) % n) + n) % n;
    const j = ((Math.round((wrap(t2) + Math.PI) / this.w - 0.5) % n) + n) % n;
    return j * n + i;
  }

  private addVertex(x: number, y: number, z: number, joinedToNext: boolean): void {
    const k = this.vertexCount++;
    if (k >= this.joined.length) {
      const all = new Float64Array(2 * this.all.length);
      all.set(this.all);
      this.all = all;
      const joined = new Uint8Array(2 * this.joined.length);
      joined.set(this.joined);
      this.joined = joined;
      const next = new Int32Array(2 * this.nextInCell.length);
      next.set(this.nextInCell);
      this.nextInCell = next;
    }
    this.all[3 * k] = x;
    this.all[3 * k + 1] = y;
    this.all[3 * k + 2] = z;
    this.joined[k] = joinedToNext ? 1 : 0;
    const cell = this.cellOf(x, y);
    this.nextInCell[k] = this.head[cell] as number;
    this.head[cell] = k;
  }

  /** True when (x, y, z) lies within SAME_CURVE of a traced segment (φ modulo 2π, and u, v on a torus). */
  isTraced(x: number, y: number, z: number): boolean {
    const n = this.n;
    const centre = this.cellOf(x, y);
    const ci = centre % n, cj = (centre - ci) / n;
    for (let dj = -1; dj <= 1; dj++) {
      for (let di = -1; di <= 1; di++) {
        const cell = ((cj + dj + n) % n) * n + ((ci + di + n) % n);
        for (let k = this.head[cell] as number; k >= 0; k = this.nextInCell[k] as number) {
          if (this.nearSegment(x, y, z, k)) return true;
          // The segment ending at k lies partly in this cell too.
          if (k > 0 && this.joined[k - 1] === 1 && this.nearSegment(x, y, z, k - 1)) return true;
        }
      }
    }
    return false;
  }

  private nearSegment(x: number, y: number, z: number, k: number): boolean {
    const a = this.all;
    const ax = a[3 * k] as number, ay = a[3 * k + 1] as number, az = a[3 * k + 2] as number;
    const px = wrapUV(x - ax), py = wrapUV(y - ay), pz = wrap(z - az);
    let tau = 0, sx = 0, sy = 0, sz = 0;
    if (this.joined[k] === 1) {
      sx = (a[3 * k + 3] as number) - ax;
      sy = (a[3 * k + 4] as number) - ay;
      sz = (a[3 * k + 5] as number) - az;
      const s2 = sx * sx + sy * sy + sz * sz;
      if (s2 > 0) tau = Math.min(1, Math.max(0, (px * sx + py * sy + pz * sz) / s2));
    }
    const dx = px - tau * sx, dy = py - tau * sy, dz = pz - tau * sz;
    return dx * dx + dy * dy + dz * dz <= SAME_CURVE * SAME_CURVE;
  }

  /** Traces the curve through the on-curve point `point` both ways (unless it closes) and records it. */
  *trace(x: number, y: number, z: number): SliceSteps<void> {
    const problem = problemOf();
    const scaleAt = (t1: number, t2: number): number => problem.scale(t1, t2) || 1;
    const forward: number[] = [];
    const forwardCurv: number[] = [];
    const closed = yield* follow(x, y, z, 1, forward, forwardCurv, scaleAt);
    evaluate(x, y, z);
    const startCurv = (jet[2] as number) / scaleAt(x, y);
    let pts: number[];
    let curv: number[];
    if (closed) {
      pts = forward;
      pts.unshift(x, y, z);
      curv = forwardCurv;
      curv.unshift(startCurv);
    } else {
      const backward: number[] = [];
      const backwardCurv: number[] = [];
      yield* follow(x, y, z, -1, backward, backwardCurv, scaleAt);
      pts = [];
      curv = [];
      for (let k = backward.length / 3 - 1; k >= 0; k--) {
        pts.push(backward[3 * k] as number, backward[3 * k + 1] as number, backward[3 * k + 2] as number);
        curv.push(backwardCurv[k] as number);
      }
      pts.push(x, y, z);
      for (const v of forward) pts.push(v);
      curv.push(startCurv);
      for (const v of forwardCurv) curv.push(v);
    }
    const count = pts.length / 3;
    if (count < 2) return;
    for (let k = 0; k < count; k++) this.addVertex(pts[3 * k] as number, pts[3 * k + 1] as number, pts[3 * k + 2] as number, k + 1 < count);
    for (let k = 0; k + 1 < count; k++) this.markCrossings(pts[3 * k] as number, pts[3 * k + 1] as number, pts[3 * k + 3] as number, pts[3 * k + 4] as number);
    this.branches.push({ points: Float64Array.from(pts), curvature: Float64Array.from(curv), closed });
  }

  /** Marks the grid edges the projected segment (x0, y0)–(x1, y1) crosses. */
  private markCrossings(x0: number, y0: number, x1: number, y1: number): void {
    const n = this.n, w = this.w;
    const origin = -Math.PI + 0.5 * w;
    const mod = (k: number): number => ((k % n) + n) % n;
    // Crossing the vertical grid line x = origin + L·w: the edge from node (L, j) up to (L, j + 1).
    const lx0 = Math.floor((x0 - origin) / w), lx1 = Math.floor((x1 - origin) / w);
    for (let L = Math.min(lx0, lx1) + 1; L <= Math.max(lx0, lx1); L++) {
      const xl = origin + L * w;
      const yc = y0 + ((xl - x0) / (x1 - x0)) * (y1 - y0);
      const j = Math.floor((yc - origin) / w);
      const e = 2 * (mod(j) * n + mod(L)) + 1;
      this.marks[e] = (this.marks[e] as number) + 1;
    }
    // Crossing the horizontal line y = origin + L·w: the edge from node (i, L) right to (i + 1, L).
    const ly0 = Math.floor((y0 - origin) / w), ly1 = Math.floor((y1 - origin) / w);
    for (let L = Math.min(ly0, ly1) + 1; L <= Math.max(ly0, ly1); L++) {
      const yl = origin + L * w;
      const xc = x0 + ((yl - y0) / (y1 - y0)) * (x1 - x0);
      const i = Math.floor((xc - origin) / w);
      const e = 2 * (mod(L) * n + mod(i));
      this.marks[e] = (this.marks[e] as number) + 1;
    }
  }

  /**
   * Tries to land on a curve from (t1, t2) with root estimate φ; traces it when the landing point is within `reach`
   * (in u and v) of the start, inside the box (when the slice is one) and on no traced curve. True when a new curve was traced.
   */
  *seed(t1: number, t2: number, phi: number, reach: number): SliceSteps<boolean> {
    if (!Number.isFinite(phi)) return false;
    if (correct(t1, t2, phi, 0, 0, 0) < 0) return false;
    const x = point[0] as number, y = point[1] as number, z = point[2] as number;
    if (Math.abs(wrapUV(x - t1)) > reach || Math.abs(wrapUV(y - t2)) > reach) return false;
    if (!slice.periodic && (Math.abs(x) > Math.PI || Math.abs(y) > Math.PI)) return false;
    if (this.isTraced(x, y, z)) return false;
    // Two distinct assemblies sharing φ (the Cramer system singular) also make a double root: not a singularity.
    if (problemOf().degeneracy(x, y, z) < CROSSING) return false;
    yield* this.trace(x, y, z);
    return true;
  }
}

/** φ estimates for a curve crossing the edge between nodes lo (fewer real roots) and hi: nearest-to-real pairs first. */
function candidatePhis(roots: Float64Array, lo: number, hi: number, out: number[]): void {
  out.length = 0;
  const pairs: { phi: number; key: number }[] = [];
  for (let k = 0; k < 6; k++) {
    const im = roots[12 * lo + 2 * k + 1] as number;
    if (im > 0) pairs.push({ phi: roots[12 * lo + 2 * k] as number, key: im });
  }
  const reals: number[] = [];
  for (let k = 0; k < 6; k++) if (roots[12 * hi + 2 * k + 1] === 0) reals.push(roots[12 * hi + 2 * k] as number);
  reals.sort((a, b) => a - b);
  for (let k = 0; k < reals.length; k++) {
    const a = reals[k] as number;
    const b = k + 1 < reals.length ? (reals[k + 1] as number) : (reals[0] as number) + TWO_PI;
    if (reals.length > 1) pairs.push({ phi: wrap(0.5 * (a + b)), key: 0.5 * (b - a) });
  }
  pairs.sort((p, q) => p.key - q.key);
  for (const p of pairs) out.push(p.phi);
}

/** How close node's nearest pair of roots is to merging (radians) and at which φ, into closest. */
const closest = { gap: Infinity, phi: NaN };
const realScratch = new Float64Array(6);
function closestPair(roots: Float64Array, node: number): void {
  closest.gap = Infinity;
  closest.phi = NaN;
  let n = 0;
  for (let k = 0; k < 6; k++) {
    const re = roots[12 * node + 2 * k] as number, im = roots[12 * node + 2 * k + 1] as number;
    if (im === 0) {
      // Insertion into the sorted real roots.
      let j = n++;
      while (j > 0 && (realScratch[j - 1] as number) > re) {
        realScratch[j] = realScratch[j - 1] as number;
        j--;
      }
      realScratch[j] = re;
    } else if (im > 0 && im < closest.gap) {
      closest.gap = im;
      closest.phi = re;
    }
  }
  for (let k = 0; n > 1 && k < n; k++) {
    const a = realScratch[k] as number;
    const b = k + 1 < n ? (realScratch[k + 1] as number) : (realScratch[0] as number) + TWO_PI;
    if (0.5 * (b - a) < closest.gap) {
      closest.gap = 0.5 * (b - a);
      closest.phi = wrap(0.5 * (a + b));
    }
  }
}

/** One-entry memo of the traced slice: the curves, the cusps and the cusp loops of one slice all start from it. */
let memo: { key: string; branches: SliceBranch[] } | null = null;

/** The traced branches of this slice if they are the last ones traced (shared, do not modify), else null. */
export function sliceBranchesMemo(problem: SliceProblem): SliceBranch[] | null {
  const m = memo;
  return m && m.key === problem.key ? m.branches : null;
}

/** The slice's n² real-count grid (memoised), solved a few nodes a step when it is not known yet. */
export function* sliceGridSteps(problem: SliceProblem, n: number): SliceSteps<RealCountGrid> {
  const known = sliceGridMemo(problem, n);
  if (known) return known;
  const solving: RealCountGrid = { n, counts: new Uint8Array(n * n), roots: new Float64Array(12 * n * n) };
  // A few nodes a step: near a singularity a forward solve can take a while (and the first ones run before the JIT).
  for (let k = 0; k < n * n; k += GRID_STEP_NODES) {
    sliceGridNodes(problem, solving, k, Math.min(n * n, k + GRID_STEP_NODES));
    yield;
  }
  sliceGridDone(problem, solving);
  return solving;
}

/**
 * The steps of tracing the slice's curves of double roots (see sliceBranchesUnchecked): the seed grid a few nodes at
 * a time (unless it is already solved), then every seed and every traced vertex a step. Run with runSliceSteps.
 */
export function* sliceBranchSteps(problem: SliceProblem): SliceSteps<SliceBranch[]> {
  const known = sliceBranchesMemo(problem);
  if (known) return known;
  const n = JOINT_SEED_SIDE;
  const periodic = problem.periodic;
  const grid = yield* sliceGridSteps(problem, n);
  const tracer = new JointTracer(n);
  const w = TWO_PI / n;
  const phis: number[] = [];
  const { counts, roots } = grid;
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      const node = j * n + i;
      for (let e = 0; e < 2; e++) {
        // In a box the last column and row have no neighbour across the edge.
        if (!periodic && (e === 0 ? i === n - 1 : j === n - 1)) continue;
        const other = e === 0 ? j * n + ((i + 1) % n) : ((j + 1) % n) * n + i;
        const change = Math.abs((counts[node] as number) - (counts[other] as number));
        if (change === 0) continue;
        const edge = 2 * node + e;
        if ((tracer.marks[edge] as number) * 2 >= change) continue;
        const lo = (counts[node] as number) < (counts[other] as number) ? node : other;
        candidatePhis(roots, lo, lo === node ? other : node, phis);
        const t1 = realCountGridAngle(n, i) + (e === 0 ? 0.5 * w : 0);
        const t2 = realCountGridAngle(n, j) + (e === 1 ? 0.5 * w : 0);
        for (const phi of phis) {
          yield* tracer.seed(t1, t2, phi, 1.5 * w);
          if ((tracer.marks[edge] as number) * 2 >= change) break;
        }
      }
    }
    yield;
  }
  // Curves too small to change the count between nodes: where a pair of roots comes closest to merging.
  const gaps = new Float64Array(n * n);
  const gapPhi = new Float64Array(n * n);
  for (let node = 0; node < n * n; node++) {
    closestPair(roots, node);
    gaps[node] = closest.gap;
    gapPhi[node] = closest.phi;
  }
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      const node = j * n + i;
      const gap = gaps[node] as number;
      if (!Number.isFinite(gap) || gap > 0.5) continue;
      let isMinimum = true;
      for (let dj = -1; dj <= 1 && isMinimum; dj++) {
        for (let di = -1; di <= 1; di++) {
          if (di === 0 && dj === 0) continue;
          // In a box a node on the edge has fewer neighbours.
          if (!periodic && (i + di < 0 || i + di >= n || j + dj < 0 || j + dj >= n)) continue;
          if (!((gaps[((j + dj + n) % n) * n + ((i + di + n) % n)] as number) > gap)) {
            isMinimum = false;
            break;
          }
        }
      }
      if (isMinimum) yield* tracer.seed(realCountGridAngle(n, i), realCountGridAngle(n, j), gapPhi[node] as number, 1.5 * w);
    }
    yield;
  }
  memo = { key: problem.key, branches: tracer.branches };
  return tracer.branches;
}

/**
 * The traced curves of double roots of the slice (shared, do not modify): every curve that crosses an edge of the
 * 128² seed grid or comes near enough to a node for its roots to show it. Inputs are not validated here.
 */
export function sliceBranchesUnchecked(problem: SliceProblem): SliceBranch[] {
  return sliceBranchesMemo(problem) ?? runSliceToEnd(sliceBranchSteps(problem), problem);
}

/**
 * Newton on f = 0, ∂f/∂φ = 0 with one coordinate held at `value` (axis 0: u, 1: v), from the other two coordinates
 * (other, phi); the solved point into `point` (axis coordinate exactly `value`). False when it does not converge.
 */
function solveOnEdge(axis: 0 | 1, value: number, other: number, phi: number): boolean {
  let o = other, p = phi;
  for (let it = 0; it < 12; it++) {
    const t1 = axis === 0 ? value : o, t2 = axis === 0 ? o : value;
    evaluate(t1, t2, p);
    const f = jet[0] as number, fp = jet[1] as number;
    // Columns: the free joint angle, then φ.
    const a = (axis === 0 ? jet[8] : jet[4]) as number, b = jet[1] as number;
    const c = (axis === 0 ? jet[9] : jet[5]) as number, d = jet[2] as number;
    const det = a * d - b * c;
    if (!(Math.abs(det) > 0) || !Number.isFinite(det)) return false;
    const dO = -(d * f - b * fp) / det, dP = -(a * fp - c * f) / det;
    if (!(Math.abs(dO) + Math.abs(dP) < 0.1)) return false;
    o += dO;
    p += dP;
    if (Math.abs(dO) + Math.abs(dP) <= NEWTON_DONE) {
      const t1e = axis === 0 ? value : o, t2e = axis === 0 ? o : value;
      evaluate(t1e, t2e, p);
      if (!onCurve(t1e, t2e)) return false;
      point[0] = t1e;
      point[1] = t2e;
      point[2] = p;
      return true;
    }
  }
  return false;
}

/** Cuts one traced curve of a torus into polylines inside [−π, π]², with an on-curve vertex where it crosses an edge of the square, onto both edges. */
function squarePolylines(b: SliceBranch, out: [number, number][][]): void {
  const p = b.points;
  const count = p.length / 3;
  const pieces: [number, number][][] = [];
  let kx = copyOf(p[0] as number), ky = copyOf(p[1] as number);
  let current: [number, number][] = [[(p[0] as number) - TWO_PI * kx, (p[1] as number) - TWO_PI * ky]];
  for (let k = 0; k + 1 < count; k++) {
    let ax = p[3 * k] as number, ay = p[3 * k + 1] as number, az = p[3 * k + 2] as number;
    const bx = p[3 * k + 3] as number, by = p[3 * k + 4] as number, bz = p[3 * k + 5] as number;
    const bkx = copyOf(bx), bky = copyOf(by);
    while (kx !== bkx || ky !== bky) {
      // The first edge of the current copy the segment leaves through.
      let tauX = Infinity, tauY = Infinity, edgeX = 0, edgeY = 0;
      if (kx !== bkx) {
        edgeX = bkx > kx ? Math.PI + TWO_PI * kx : -Math.PI + TWO_PI * kx;
        tauX = (edgeX - ax) / (bx - ax);
      }
      if (ky !== bky) {
        edgeY = bky > ky ? Math.PI + TWO_PI * ky : -Math.PI + TWO_PI * ky;
        tauY = (edgeY - ay) / (by - ay);
      }
      // The edge crossed first; near a corner the solved crossing may lie beyond the other edge, then that one is first.
      const solveAxis = (axis: 0 | 1): boolean => {
        const tau = Math.min(1, Math.max(0, axis === 0 ? tauX : tauY));
        if (!solveOnEdge(axis, axis === 0 ? edgeX : edgeY, axis === 0 ? ay + tau * (by - ay) : ax + tau * (bx - ax), az + tau * (bz - az))) return false;
        const other = axis === 0 ? (point[1] as number) - TWO_PI * ky : (point[0] as number) - TWO_PI * kx;
        return Math.abs(other) <= Math.PI + 1e-12;
      };
      let axis: 0 | 1 = tauX <= tauY ? 0 : 1;
      let solved = solveAxis(axis);
      if (!solved && kx !== bkx && ky !== bky && solveAxis(axis === 0 ? 1 : 0)) {
        axis = axis === 0 ? 1 : 0;
        solved = true;
      }
      const up = axis === 0 ? bkx > kx : bky > ky;
      const cx = point[0] as number, cy = point[1] as number;
      if (solved) current.push(axis === 0 ? [up ? Math.PI : -Math.PI, cy - TWO_PI * ky] : [cx - TWO_PI * kx, up ? Math.PI : -Math.PI]);
      pieces.push(current);
      if (axis === 0) kx += up ? 1 : -1;
      else ky += up ? 1 : -1;
      current = solved ? [axis === 0 ? [up ? -Math.PI : Math.PI, cy - TWO_PI * ky] : [cx - TWO_PI * kx, up ? -Math.PI : Math.PI]] : [];
      if (solved) {
        ax = cx;
        ay = cy;
        az = point[2] as number;
      }
    }
    current.push([bx - TWO_PI * kx, by - TWO_PI * ky]);
  }
  pieces.push(current);
  // A closed curve cut at edges: its last piece continues into its first.
  if (b.closed && pieces.length > 1) {
    const first = pieces[0] as [number, number][];
    const last = pieces.pop() as [number, number][];
    pieces[0] = [...last, ...first.slice(1)];
  }
  for (const piece of pieces) {
    const clamped = piece.map(([x, y]): [number, number] => [Math.min(Math.PI, Math.max(-Math.PI, x)), Math.min(Math.PI, Math.max(-Math.PI, y))]);
    if (clamped.length >= 2) out.push(clamped);
  }
}

/** One traced curve of a box as one polyline in (u, v) (its vertices are inside the box, its ends on the edges where it leaves). */
function boxPolyline(b: SliceBranch, out: [number, number][][]): void {
  const p = b.points;
  const line: [number, number][] = [];
  for (let k = 0; k + 2 < p.length; k += 3) line.push([Math.min(Math.PI, Math.max(-Math.PI, p[k] as number)), Math.min(Math.PI, Math.max(-Math.PI, p[k + 1] as number))]);
  if (line.length >= 2) out.push(line);
}

/**
 * The steps of the slice's singular curves as polylines in (u, v) ∈ [−π, π]² (inputs not validated): the branches,
 * then their polylines a branch a step. On a torus a curve is cut where it crosses the square's edges (an on-curve
 * vertex on both edges); in a box it ends where it leaves. A closed curve is returned with its first vertex repeated
 * at its end.
 */
export function* sliceCurveSteps(problem: SliceProblem): SliceSteps<[number, number][][]> {
  const branches = yield* sliceBranchSteps(problem);
  const out: [number, number][][] = [];
  for (const b of branches) {
    if (problem.periodic) squarePolylines(b, out);
    else boxPolyline(b, out);
    yield;
  }
  return out;
}
