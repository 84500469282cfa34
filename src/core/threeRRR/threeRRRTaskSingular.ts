// 3RRR type-2 singular curves at constant orientation: where det A = 0 (lines DA, EB, FC concurrent or parallel) inside the constant-orientation workspace, for given working modes (DESIGN.md §3).
//
// F(G) is det A with the normalised rows of threeRRRJacobians, (ŵi, cross(ri, ŵi)/r): scale-free, |F| ≤ 2√2, so every
// tolerance here is absolute. F is smooth inside the workspace (each chain's elbow comes from its circle intersection
// in the chosen working mode) and has a square-root edge on the workspace boundary, where a chain is stretched or
// folded and both working modes meet; there its zero set touches the boundary and ends.
//  1. Ends: F sampled along the boundary arcs, moved 1e-9 of their radius inside (on the boundary itself the elbow is
//     defined only to √ε), gives every end of an open curve by its sign changes (and a pair of ends where |F| dips
//     through zero between samples).
//  2. Seeds: F on a grid over the workspace's bounding box; an edge with a sign change is crossed by a curve, and a
//     closed curve too small to cross an edge surrounds an extremum of F, found from the grid's local extrema.
//  3. Tracing: pseudo-arclength predictor–corrector with F's exact gradient (the elbow's motion at fixed φ), steps of
//     at most 0.8 % of the workspace's size, from each end inward and from each seed not on a traced curve both ways,
//     until the curve closes or reaches an end.
import { annulusIntersectionBoundary, type Arc } from '../annulusBoundary';
import { circleIntersectionPoints, intersectionPoints } from '../circleIntersection';
import type { Sign } from '../chains';
import { assertThreeRRRGeometry, platformRadius, threeRRRInternal, type ThreeRRRGeometry } from './threeRRR';
import { threeRRRWorkspaceAnnuli } from './threeRRRWorkspace';
import { assertFinite } from '../validate';
import type { Vec2 } from '../vec';

const DEG = Math.PI / 180;
/** Grid cells per workspace size (the larger side of its bounding box), and the most when a thin annulus asks for more. */
const GRID_CELLS = 40;
const GRID_MAX_CELLS = 200;
/** Largest step along a curve, as a fraction of the workspace size; accepted vertices are at most 1.25 steps (1 %) apart. */
const STEP_MAX = 0.008;
const STEP_MIN = 1e-8;
/** Boundary samples per workspace size. */
const BOUNDARY_SAMPLES = 250;
/** How far inside its circle a boundary arc is sampled, relative to the radius. */
const BOUNDARY_INSET = 1e-9;
const COS_TURN_MAX = Math.cos(15 * DEG);
const COS_TURN_EASY = Math.cos(5 * DEG);
/** Vertices have |F| below this (DESIGN.md §2 asks for 1e-9). */
const VERTEX_TOLERANCE = 1e-11;
const MAX_VERTICES = 20000;
/** A seed within this fraction of the workspace size of a traced segment lies on a curve already traced. */
const SAME_CURVE = 1e-3;

/** The problem of the current call: for chain i, base (ox, oy), crank a, distal b, vertex offset V − G (px, py), mode. */
const chain = new Float64Array(18);
const state = { r: 1, size: 1 };
/** F and ∇F from the last evaluate. */
const value = { f: 0, gx: 0, gy: 0 };

const intersect = circleIntersectionPoints;
const points = intersectionPoints;

/** Elbow-side rows and their derivatives, reused by evaluate. */
const rows = new Float64Array(9);
const drx = new Float64Array(9);
const dry = new Float64Array(9);

/**
 * F at G = (x, y) into value.f, and with `gradient` ∇F into value.gx, gy; false when some chain cannot reach (G
 * outside the workspace) or the gradient is not finite (a chain exactly stretched or folded).
 */
function evaluate(x: number, y: number, gradient: boolean): boolean {
  const r = state.r;
  for (let i = 0; i < 3; i++) {
    const c = 6 * i;
    const ox = chain[c] as number, oy = chain[c + 1] as number;
    const px = chain[c + 4] as number, py = chain[c + 5] as number;
    const vx = x + px, vy = y + py;
    if (!intersect(ox, oy, chain[c + 2] as number, vx, vy, chain[c + 3] as number)) return false;
    // Working mode +1 is the side −1 intersection (threeRRR.ts, chainAngles).
    const o = i === 0 ? modes.m0 : i === 1 ? modes.m1 : modes.m2;
    const dx = points[o] as number, dy = points[o + 1] as number;
    const wx = vx - dx, wy = vy - dy;
    const len = Math.sqrt(wx * wx + wy * wy);
    if (!(len > 0)) return false;
    const ux = wx / len, uy = wy / len;
    rows[3 * i] = ux;
    rows[3 * i + 1] = uy;
    rows[3 * i + 2] = (px * uy - py * ux) / r;
    if (gradient) {
      // The elbow turns about O so that |V − D| stays b: dD = (w·dG / cross(D − O, w))·perp(D − O).
      const ex = dx - ox, ey = dy - oy;
      const cr = ex * wy - ey * wx;
      const kx = wx / cr, ky = wy / cr;
      for (let axis = 0; axis < 2; axis++) {
        const k = axis === 0 ? kx : ky;
        // dw = dG − dD with perp(D − O) = (−ey, ex); then dŵ = (dw − ŵ(ŵ·dw))/|w|.
        let qx = (axis === 0 ? 1 : 0) + k * ey, qy = (axis === 0 ? 0 : 1) - k * ex;
        const along = qx * ux + qy * uy;
        qx = (qx - along * ux) / len;
        qy = (qy - along * uy) / len;
        const out = axis === 0 ? drx : dry;
        out[3 * i] = qx;
        out[3 * i + 1] = qy;
        out[3 * i + 2] = (px * qy - py * qx) / r;
      }
    }
  }
  const a0 = rows[0] as number, a1 = rows[1] as number, a2 = rows[2] as number;
  const b0 = rows[3] as number, b1 = rows[4] as number, b2 = rows[5] as number;
  const c0 = rows[6] as number, c1 = rows[7] as number, c2 = rows[8] as number;
  // Cofactor rows: b × c, c × a, a × b.
  const bc0 = b1 * c2 - b2 * c1, bc1 = b2 * c0 - b0 * c2, bc2 = b0 * c1 - b1 * c0;
  value.f = a0 * bc0 + a1 * bc1 + a2 * bc2;
  if (!gradient) return true;
  const ca0 = c1 * a2 - c2 * a1, ca1 = c2 * a0 - c0 * a2, ca2 = c0 * a1 - c1 * a0;
  const ab0 = a1 * b2 - a2 * b1, ab1 = a2 * b0 - a0 * b2, ab2 = a0 * b1 - a1 * b0;
  const dot = (d: Float64Array): number =>
    (d[0] as number) * bc0 + (d[1] as number) * bc1 + (d[2] as number) * bc2 +
    (d[3] as number) * ca0 + (d[4] as number) * ca1 + (d[5] as number) * ca2 +
    (d[6] as number) * ab0 + (d[7] as number) * ab1 + (d[8] as number) * ab2;
  value.gx = dot(drx);
  value.gy = dot(dry);
  return Number.isFinite(value.gx) && Number.isFinite(value.gy);
}

/** Offsets into intersectionPoints of each chain's elbow for its working mode. */
const modes = { m0: 2, m1: 2, m2: 2 };

/** F at (x, y), NaN outside the workspace. */
function valueAt(x: number, y: number): number {
  return evaluate(x, y, false) ? value.f : NaN;
}

/** Corrector output. */
const found = { x: 0, y: 0, tx: 0, ty: 0 };

/**
 * Newton from (x, y) onto F = 0: along ∇F, and with (tx, ty) ≠ 0 on the line through (x, y) across that direction
 * (pseudo-arclength). Leaves the point and the unit tangent (−∂F/∂y, ∂F/∂x)/|∇F| in `found`; returns the iterations,
 * or −1 when Newton leaves the workspace or does not converge.
 */
function correct(x: number, y: number, tx: number, ty: number): number {
  const x0 = x, y0 = y;
  for (let it = 1; it <= 10; it++) {
    if (!evaluate(x, y, true)) return -1;
    const f = value.f, gx = value.gx, gy = value.gy;
    let dx: number, dy: number;
    if (tx !== 0 || ty !== 0) {
      // [gx gy; tx ty]·d = [−f; −t·(p − p0)].
      const e2 = -(tx * (x - x0) + ty * (y - y0));
      const det = gx * ty - gy * tx;
      if (!(Math.abs(det) > 0)) return -1;
      dx = (-f * ty - gy * e2) / det;
      dy = (gx * e2 + f * tx) / det;
    } else {
      const g2 = gx * gx + gy * gy;
      if (!(g2 > 0)) return -1;
      dx = (-f * gx) / g2;
      dy = (-f * gy) / g2;
    }
    const step = Math.sqrt(dx * dx + dy * dy);
    if (!(step < 0.1 * state.size)) return -1;
    x += dx;
    y += dy;
    if (step <= 1e-13 * state.size || (Math.abs(f) <= 1e-15 && step <= 1e-10 * state.size)) {
      if (!evaluate(x, y, true) || !(Math.abs(value.f) <= VERTEX_TOLERANCE)) return -1;
      const g = Math.hypot(value.gx, value.gy);
      found.x = x;
      found.y = y;
      found.tx = -value.gy / g;
      found.ty = value.gx / g;
      return it;
    }
  }
  return -1;
}

/** A sign change of F along a parameter: both sides and their values (lo is NaN when none was found). */
const bracket = { lo: NaN, hi: NaN, flo: NaN, fhi: NaN };

/**
 * Along a parameter t ↦ F (NaN outside the workspace), between `inside` (F = fInside) and `outside` (NaN): the edge of
 * the workspace by bisection, then F at distances from it halving from |inside − edge| down to ~1e-15 of it, for the
 * sign change nearest the edge. A curve that runs closer to the boundary than any fixed sample shows there, because F
 * changes like √(distance to the boundary). Into `edge` (lo NaN when F keeps its sign).
 */
const edge = { lo: NaN, hi: NaN, flo: NaN, fhi: NaN };
function signChangeAtEdge(at: (t: number) => number, inside: number, fInside: number, outside: number): void {
  edge.lo = NaN;
  let i = inside, o = outside;
  for (let it = 0; it < 60 && i !== o; it++) {
    const mid = 0.5 * (i + o);
    if (Number.isFinite(at(mid))) i = mid;
    else o = mid;
  }
  let lastT = inside, lastF = fInside;
  for (let j = 1; j <= 50; j++) {
    const t = i + (inside - i) / 2 ** j;
    const f = at(t);
    if (!Number.isFinite(f)) continue;
    if ((f < 0) !== (lastF < 0)) {
      edge.lo = lastT;
      edge.hi = t;
      edge.flo = lastF;
      edge.fhi = f;
      return;
    }
    lastT = t;
    lastF = f;
  }
}


/** Records the sign change (t0, f0)–(t1, f1) when it is nearer the line's origin than the one held. */
function offerBracket(t0: number, f0: number, t1: number, f1: number): void {
  if (Number.isFinite(bracket.lo) && Math.max(Math.abs(bracket.lo), Math.abs(bracket.hi)) <= Math.max(Math.abs(t0), Math.abs(t1))) return;
  bracket.lo = t0;
  bracket.hi = t1;
  bracket.flo = f0;
  bracket.fhi = f1;
}

/**
 * The corrector for where Newton fails, next to the boundary: there F ≈ α + β·√(distance to it), Newton steps out
 * of the workspace, and the curve may run along the boundary closer than any fixed sample. F is sampled along the
 * line through (x, y) across (tx, ty) out to ±h; where the line enters the workspace, the boundary point is bisected
 * and F sampled at distances from it halving down to ~1e-15 of the step. The nearest sign change is solved by
 * Illinois regula falsi. Same output as correct.
 */
function correctBracketed(x: number, y: number, tx: number, ty: number, h: number): number {
  const nx = -ty, ny = tx;
  const at = (t: number): number => valueAt(x + t * nx, y + t * ny);
  bracket.lo = NaN;
  for (const side of [1, -1]) {
    let prevT = 0, prevF = at(0), outside = Number.isFinite(prevF) ? NaN : 0;
    for (let k = 20; k >= 0; k--) {
      const t = (side * h) / 2 ** k;
      const f = at(t);
      if (!Number.isFinite(f)) {
        if (Number.isFinite(prevF)) break;
        outside = t;
        continue;
      }
      if (!Number.isFinite(prevF)) {
        // Entering the workspace between `outside` and t: look just inside the boundary.
        signChangeAtEdge(at, t, f, outside);
        if (Number.isFinite(edge.lo)) offerBracket(edge.lo, edge.flo, edge.hi, edge.fhi);
      } else if ((f < 0) !== (prevF < 0)) {
        offerBracket(prevT, prevF, t, f);
        break;
      }
      prevT = t;
      prevF = f;
    }
  }
  if (!Number.isFinite(bracket.lo)) return -1;
  let a = bracket.lo, b = bracket.hi, fa = bracket.flo, fb = bracket.fhi, side = 0;
  let t = a;
  for (let it = 0; it < 200; it++) {
    const m = (a * fb - b * fa) / (fb - fa);
    t = m > Math.min(a, b) && m < Math.max(a, b) ? m : 0.5 * (a + b);
    const ft = at(t);
    if (!Number.isFinite(ft)) return -1;
    if (Math.abs(ft) <= 1e-15 || Math.abs(b - a) <= 1e-16 * state.size) break;
    if ((ft < 0) === (fa < 0)) {
      a = t;
      fa = ft;
      if (side === -1) fb *= 0.5;
      side = -1;
    } else {
      b = t;
      fb = ft;
      if (side === 1) fa *= 0.5;
      side = 1;
    }
  }
  const px = x + t * nx, py = y + t * ny;
  if (!evaluate(px, py, true) || !(Math.abs(value.f) <= VERTEX_TOLERANCE)) return -1;
  const g = Math.hypot(value.gx, value.gy);
  if (!(g > 0)) return -1;
  found.x = px;
  found.y = py;
  found.tx = -value.gy / g;
  found.ty = value.gx / g;
  return 10;
}

/**
 * Where a curve that grazes the boundary goes on: F on the circle of radius ρ about (x, y), its sign changes within
 * 60° of the heading (tx, ty), the one nearest the heading solved along the circle. Into `found`; false when none.
 */
function probeAhead(x: number, y: number, tx: number, ty: number, radius: number): boolean {
  const heading = Math.atan2(ty, tx);
  const at = (a: number): number => valueAt(x + radius * Math.cos(heading + a), y + radius * Math.sin(heading + a));
  const samples = 48;
  let best = NaN;
  let prevA = -Math.PI / 3, prevF = at(prevA);
  for (let k = 1; k <= samples; k++) {
    const a = -Math.PI / 3 + ((2 * Math.PI) / 3) * (k / samples);
    const f = at(a);
    let lo = NaN, hi = NaN, flo = NaN;
    if (Number.isFinite(f) && Number.isFinite(prevF) && (f < 0) !== (prevF < 0)) {
      lo = prevA;
      hi = a;
      flo = prevF;
    } else if (Number.isFinite(f) !== Number.isFinite(prevF)) {
      // Along the boundary: the curve may go on closer to it than a sample.
      if (Number.isFinite(f)) signChangeAtEdge(at, a, f, prevA);
      else signChangeAtEdge(at, prevA, prevF, a);
      lo = edge.lo;
      hi = edge.hi;
      flo = edge.flo;
    }
    if (Number.isFinite(lo)) {
      for (let it = 0; it < 60; it++) {
        const mid = 0.5 * (lo + hi);
        const fm = at(mid);
        if (!Number.isFinite(fm)) break;
        if ((fm < 0) === (flo < 0)) {
          lo = mid;
          flo = fm;
        } else hi = mid;
      }
      const root = 0.5 * (lo + hi);
      if (!(Math.abs(best) <= Math.abs(root))) best = root;
    }
    prevA = a;
    prevF = f;
  }
  if (!Number.isFinite(best)) return false;
  const px = x + radius * Math.cos(heading + best), py = y + radius * Math.sin(heading + best);
  if (!evaluate(px, py, true) || !(Math.abs(value.f) <= VERTEX_TOLERANCE)) return false;
  const g = Math.hypot(value.gx, value.gy);
  if (!(g > 0)) return false;
  found.x = px;
  found.y = py;
  found.tx = -value.gy / g;
  found.ty = value.gx / g;
  return true;
}

/** Ends of open curves on the boundary: positions, inward normals and whether a traced curve has reached them. */
type End = { x: number; y: number; nx: number; ny: number; used: boolean };

/** Root of F on the arc (center, radius) between angles lo and hi, where F has opposite signs (Illinois regula falsi). */
function arcRoot(cx: number, cy: number, radius: number, lo: number, hi: number, flo: number, fhi: number): number {
  let a = lo, b = hi, fa = flo, fb = fhi, side = 0;
  for (let it = 0; it < 60; it++) {
    const m = (a * fb - b * fa) / (fb - fa);
    const t = m > Math.min(a, b) && m < Math.max(a, b) ? m : 0.5 * (a + b);
    const ft = valueAt(cx + radius * Math.cos(t), cy + radius * Math.sin(t));
    if (!Number.isFinite(ft)) return 0.5 * (a + b);
    if (ft === 0 || Math.abs(b - a) < 1e-15) return t;
    if ((ft < 0) === (fa < 0)) {
      a = t;
      fa = ft;
      if (side === -1) fb *= 0.5;
      side = -1;
    } else {
      b = t;
      fb = ft;
      if (side === 1) fa *= 0.5;
      side = 1;
    }
    if (Math.abs(ft) <= 1e-15) return t;
  }
  return Math.abs(fa) < Math.abs(fb) ? a : b;
}

/** Appends the ends of open curves on one boundary arc, sampled just inside it. */
function arcEnds(arc: Arc, ends: End[]): void {
  const inward = arc.kind === 'outer' ? -1 : 1;
  const radius = arc.radius * (1 + inward * BOUNDARY_INSET);
  const cx = arc.center.x, cy = arc.center.y;
  const span = arc.end - arc.start;
  const m = Math.max(8, Math.ceil((radius * span * BOUNDARY_SAMPLES) / state.size));
  const addEnd = (alpha: number): void => {
    const c = Math.cos(alpha), s = Math.sin(alpha);
    const x = cx + radius * c, y = cy + radius * s;
    if (Math.abs(valueAt(x, y)) <= VERTEX_TOLERANCE) ends.push({ x, y, nx: inward * c, ny: inward * s, used: false });
  };
  const at = (alpha: number): number => valueAt(cx + radius * Math.cos(alpha), cy + radius * Math.sin(alpha));
  // Where the inset arc leaves the workspace (near a corner, into another annulus's boundary), a curve may end closer
  // to the corner than a sample.
  const edgeEnds = (inside: number, fInside: number, outside: number): void => {
    signChangeAtEdge(at, inside, fInside, outside);
    if (Number.isFinite(edge.lo)) addEnd(arcRoot(cx, cy, radius, edge.lo, edge.hi, edge.flo, edge.fhi));
  };
  let a0 = NaN, f0 = NaN, a1 = NaN, f1 = NaN;
  for (let k = 0; k <= m; k++) {
    const alpha = arc.start + (span * k) / m;
    const f = at(alpha);
    if (k > 0 && Number.isFinite(f) !== Number.isFinite(f1)) {
      if (Number.isFinite(f)) edgeEnds(alpha, f, a1);
      else edgeEnds(a1, f1, alpha);
    }
    if (Number.isFinite(f) && Number.isFinite(f1)) {
      if ((f < 0) !== (f1 < 0)) addEnd(arcRoot(cx, cy, radius, a1, alpha, f1, f));
      else if (Number.isFinite(f0) && Math.abs(f1) < Math.abs(f0) && Math.abs(f1) < Math.abs(f) && (f0 < 0) === (f1 < 0)) {
        // |F| dips between samples: a short curve may touch the boundary twice in between. Golden-section on s·F.
        const s = f1 < 0 ? -1 : 1;
        let lo = a0, hi = alpha;
        const phi = (Math.sqrt(5) - 1) / 2;
        let x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
        let v1 = s * valueAt(cx + radius * Math.cos(x1), cy + radius * Math.sin(x1));
        let v2 = s * valueAt(cx + radius * Math.cos(x2), cy + radius * Math.sin(x2));
        for (let it = 0; it < 40 && v1 > 0 && v2 > 0; it++) {
          if (v1 < v2) {
            hi = x2;
            x2 = x1;
            v2 = v1;
            x1 = hi - phi * (hi - lo);
            v1 = s * valueAt(cx + radius * Math.cos(x1), cy + radius * Math.sin(x1));
          } else {
            lo = x1;
            x1 = x2;
            v1 = v2;
            x2 = lo + phi * (hi - lo);
            v2 = s * valueAt(cx + radius * Math.cos(x2), cy + radius * Math.sin(x2));
          }
        }
        const xm = v1 <= v2 ? x1 : x2, vm = Math.min(v1, v2);
        if (vm < 0) {
          addEnd(arcRoot(cx, cy, radius, a0, xm, f0, -s * Math.abs(vm)));
          addEnd(arcRoot(cx, cy, radius, xm, alpha, -s * Math.abs(vm), f));
        }
      }
    }
    a0 = a1;
    f0 = f1;
    a1 = alpha;
    f1 = f;
  }
}

/** Traced polylines (x, y interleaved) and the seeds' same-curve test. */
class TaskTracer {
  readonly curves: number[][] = [];
  constructor(private readonly ends: End[]) {}

  /** True when (x, y) lies within SAME_CURVE of a traced segment. */
  isTraced(x: number, y: number): boolean {
    const tol2 = (SAME_CURVE * state.size) ** 2;
    for (const c of this.curves) {
      for (let k = 0; k + 1 < c.length; k += 2) {
        const ax = c[k] as number, ay = c[k + 1] as number;
        let tau = 0, sx = 0, sy = 0;
        if (k + 3 < c.length) {
          sx = (c[k + 2] as number) - ax;
          sy = (c[k + 3] as number) - ay;
          const s2 = sx * sx + sy * sy;
          if (s2 > 0) tau = Math.min(1, Math.max(0, ((x - ax) * sx + (y - ay) * sy) / s2));
        }
        const dx = x - ax - tau * sx, dy = y - ay - tau * sy;
        if (dx * dx + dy * dy <= tol2) return true;
      }
    }
    return false;
  }

  /** The unused end ahead of (x, y) along (tx, ty) within `reach`, or −1. */
  private endAhead(x: number, y: number, tx: number, ty: number, reach: number, cosMin: number): number {
    let best = -1, bestD = Infinity;
    this.ends.forEach((e, i) => {
      if (e.used) return;
      const dx = e.x - x, dy = e.y - y;
      const d = Math.sqrt(dx * dx + dy * dy);
      if (d <= reach && dx * tx + dy * ty >= cosMin * d && d < bestD) {
        best = i;
        bestD = d;
      }
    });
    return best;
  }

  /**
   * Follows the curve from the on-curve point (x, y) along (tx, ty) until it closes on (sx, sy) (when `closable`),
   * reaches an unused end, or cannot go on (at the boundary). Appends the vertices after (x, y) to `pts`; true when closed.
   */
  follow(x: number, y: number, tx: number, ty: number, pts: number[], closable: boolean): boolean {
    const size = state.size;
    const sx = x, sy = y;
    let h = 0.5 * STEP_MAX * size;
    let travelled = 0;
    for (let n = 0; n < MAX_VERTICES; ) {
      if (closable && travelled > 3 * STEP_MAX * size) {
        const dx = sx - x, dy = sy - y;
        const d = Math.sqrt(dx * dx + dy * dy);
        if (d <= 1.25 * STEP_MAX * size && dx * tx + dy * ty > 0.5 * d) {
          pts.push(sx, sy);
          return true;
        }
      }
      // An end is joined only as a step would be: within this step and along the heading (the curve bends hard near its end).
      const e = this.endAhead(x, y, tx, ty, 1.25 * h, Math.cos(10 * DEG));
      if (e >= 0 && n > 0) {
        const end = this.ends[e] as End;
        end.used = true;
        pts.push(end.x, end.y);
        return false;
      }
      let its = correct(x + h * tx, y + h * ty, tx, ty);
      if (its < 0) its = correctBracketed(x + h * tx, y + h * ty, tx, ty, h);
      let accepted = false;
      if (its > 0) {
        const dx = found.x - x, dy = found.y - y;
        const d = Math.sqrt(dx * dx + dy * dy);
        const sign = found.tx * tx + found.ty * ty < 0 ? -1 : 1;
        const turn = sign * (found.tx * tx + found.ty * ty);
        if (d <= 1.25 * h && d > 0 && turn >= COS_TURN_MAX) {
          accepted = true;
          x = found.x;
          y = found.y;
          tx = sign * found.tx;
          ty = sign * found.ty;
          pts.push(x, y);
          travelled += d;
          n++;
          if (its <= 3 && turn >= COS_TURN_EASY) h = Math.min(STEP_MAX * size, 1.5 * h);
        }
      }
      if (!accepted) {
        h *= 0.5;
        if (h < STEP_MIN * size) {
          // At the boundary: finish on the end this curve was heading for, if it is near.
          const near = this.endAhead(x, y, tx, ty, STEP_MAX * size, 0);
          if (near >= 0) {
            const end = this.ends[near] as End;
            end.used = true;
            pts.push(end.x, end.y);
            return false;
          }
          // Or the curve grazes the boundary here without ending: step over the graze to where it goes on.
          if (!probeAhead(x, y, tx, ty, 0.5 * STEP_MAX * size)) return false;
          const dx = found.x - x, dy = found.y - y;
          const d = Math.sqrt(dx * dx + dy * dy);
          x = found.x;
          y = found.y;
          const sign = found.tx * dx + found.ty * dy < 0 ? -1 : 1;
          tx = sign * found.tx;
          ty = sign * found.ty;
          pts.push(x, y);
          travelled += d;
          n++;
          h = 0.25 * STEP_MAX * size;
        }
      }
    }
    return false;
  }

  /** Traces from an end of an open curve inward. */
  traceFromEnd(end: End): void {
    end.used = true;
    // The end is on the curve already (bisected along the boundary); only its tangent is wanted.
    if (!evaluate(end.x, end.y, true)) return;
    const g = Math.hypot(value.gx, value.gy);
    if (!(g > 0)) return;
    // At the end the curve runs along the boundary; its way in is the tangent direction that leaves the boundary.
    let tx = -value.gy / g, ty = value.gx / g;
    if (tx * end.nx + ty * end.ny < 0) {
      tx = -tx;
      ty = -ty;
    }
    for (const sign of [1, -1]) {
      const pts: number[] = [end.x, end.y];
      this.follow(end.x, end.y, sign * tx, sign * ty, pts, false);
      if (pts.length >= 6 || sign === -1) {
        if (pts.length >= 4) this.curves.push(pts);
        return;
      }
    }
  }

  /** Traces the curve through an interior on-curve point both ways (once, if it closes). */
  traceFromSeed(x: number, y: number, tx: number, ty: number): void {
    const forward: number[] = [];
    if (this.follow(x, y, tx, ty, forward, true)) {
      this.curves.push([x, y, ...forward]);
      return;
    }
    const backward: number[] = [];
    this.follow(x, y, -tx, -ty, backward, false);
    const pts: number[] = [];
    for (let k = backward.length - 2; k >= 0; k -= 2) pts.push(backward[k] as number, backward[k + 1] as number);
    pts.push(x, y, ...forward);
    if (pts.length >= 4) this.curves.push(pts);
  }

  /** A seed from a grid edge or an extremum: lands on the curve and traces it unless it is traced already. */
  seed(x: number, y: number): void {
    if (this.isTraced(x, y)) return;
    if (correct(x, y, 0, 0) < 0) return;
    const px = found.x, py = found.y;
    if (this.isTraced(px, py)) return;
    this.traceFromSeed(px, py, found.tx, found.ty);
  }
}

/** Root of F on the segment (x0, y0)–(x1, y1) where F changes sign (f0 at the start): bisection to ~1e-6 of the segment. */
function segmentRoot(x0: number, y0: number, f0: number, x1: number, y1: number): Vec2 {
  let a = 0, b = 1, fa = f0;
  for (let it = 0; it < 20; it++) {
    const m = 0.5 * (a + b);
    const fm = valueAt(x0 + m * (x1 - x0), y0 + m * (y1 - y0));
    if (!Number.isFinite(fm)) break;
    if ((fm < 0) === (fa < 0)) {
      a = m;
      fa = fm;
    } else b = m;
  }
  const t = 0.5 * (a + b);
  return { x: x0 + t * (x1 - x0), y: y0 + t * (y1 - y0) };
}

/** Bounding box of the workspace boundary arcs: [minX, minY, maxX, maxY]. */
function arcsBox(arcs: readonly Arc[]): [number, number, number, number] {
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  const take = (x: number, y: number): void => {
    minX = Math.min(minX, x);
    minY = Math.min(minY, y);
    maxX = Math.max(maxX, x);
    maxY = Math.max(maxY, y);
  };
  for (const a of arcs) {
    take(a.center.x + a.radius * Math.cos(a.start), a.center.y + a.radius * Math.sin(a.start));
    take(a.center.x + a.radius * Math.cos(a.end), a.center.y + a.radius * Math.sin(a.end));
    // The axis extremes the arc passes: angles kπ/2 within [start, end].
    for (let k = Math.ceil(a.start / (Math.PI / 2)); k * (Math.PI / 2) <= a.end; k++) {
      const t = k * (Math.PI / 2);
      take(a.center.x + a.radius * Math.cos(t), a.center.y + a.radius * Math.sin(t));
    }
  }
  return [minX, minY, maxX, maxY];
}

/** Seeds from the grid: sign changes along edges, and local extrema of F that may hide a closed curve. */
function gridSeeds(tracer: TaskTracer, box: [number, number, number, number], thinnest: number): void {
  const size = state.size;
  // A thin annulus (a short crank or distal bar) makes a thin workspace: at least four cells across it, at most GRID_MAX_CELLS.
  const cell = Math.max(size / GRID_MAX_CELLS, Math.min(size / GRID_CELLS, thinnest / 4));
  const nx = Math.max(2, Math.ceil((box[2] - box[0]) / cell) + 1);
  const ny = Math.max(2, Math.ceil((box[3] - box[1]) / cell) + 1);
  // Centre the grid on the box.
  const x0 = 0.5 * (box[0] + box[2]) - 0.5 * (nx - 1) * cell;
  const y0 = 0.5 * (box[1] + box[3]) - 0.5 * (ny - 1) * cell;
  const f = new Float64Array(nx * ny);
  for (let j = 0; j < ny; j++) for (let i = 0; i < nx; i++) f[j * nx + i] = valueAt(x0 + i * cell, y0 + j * cell);
  for (let j = 0; j < ny; j++) {
    for (let i = 0; i < nx; i++) {
      const a = f[j * nx + i] as number;
      if (!Number.isFinite(a)) continue;
      if (i + 1 < nx) {
        const b = f[j * nx + i + 1] as number;
        if (Number.isFinite(b) && (a < 0) !== (b < 0)) {
          const p = segmentRoot(x0 + i * cell, y0 + j * cell, a, x0 + (i + 1) * cell, y0 + j * cell);
          tracer.seed(p.x, p.y);
        }
      }
      if (j + 1 < ny) {
        const b = f[(j + 1) * nx + i] as number;
        if (Number.isFinite(b) && (a < 0) !== (b < 0)) {
          const p = segmentRoot(x0 + i * cell, y0 + j * cell, a, x0 + i * cell, y0 + (j + 1) * cell);
          tracer.seed(p.x, p.y);
        }
      }
    }
  }
  // A closed curve that crosses no edge encloses an extremum of F of the other sign: look near every node whose |F| is
  // below all eight neighbours' with the same sign, by Newton on ∇F = 0.
  for (let j = 1; j + 1 < ny; j++) {
    for (let i = 1; i + 1 < nx; i++) {
      const v = f[j * nx + i] as number;
      if (!Number.isFinite(v)) continue;
      let minimum = true;
      for (let dj = -1; dj <= 1 && minimum; dj++) {
        for (let di = -1; di <= 1; di++) {
          const u = f[(j + dj) * nx + i + di] as number;
          if ((di !== 0 || dj !== 0) && !(Number.isFinite(u) && (u < 0) === (v < 0) && Math.abs(u) > Math.abs(v))) {
            minimum = false;
            break;
          }
        }
      }
      if (minimum) extremumSeed(tracer, x0 + i * cell, y0 + j * cell, v, cell);
    }
  }
}

/** Newton on ∇F = 0 from a node; when F at the extremum has the other sign, a closed curve surrounds it: seed on it. */
function extremumSeed(tracer: TaskTracer, x: number, y: number, v: number, cell: number): void {
  const sx = x, sy = y;
  const e = 1e-6 * cell;
  for (let it = 0; it < 8; it++) {
    if (!evaluate(x, y, true)) return;
    const gx = value.gx, gy = value.gy;
    if (!evaluate(x + e, y, true)) return;
    const hxx = (value.gx - gx) / e, hxy = (value.gy - gy) / e;
    if (!evaluate(x, y + e, true)) return;
    const hyy = (value.gy - gy) / e;
    const det = hxx * hyy - hxy * hxy;
    if (!(Math.abs(det) > 0)) return;
    const dx = -(hyy * gx - hxy * gy) / det, dy = -(hxx * gy - hxy * gx) / det;
    x += dx;
    y += dy;
    if (Math.hypot(x - sx, y - sy) > 1.5 * cell) return;
    if (Math.hypot(dx, dy) < 1e-9 * cell) break;
  }
  const fc = valueAt(x, y);
  if (!Number.isFinite(fc) || (fc < 0) === (v < 0)) return;
  const p = segmentRoot(x, y, fc, sx, sy);
  tracer.seed(p.x, p.y);
}

function assertWorkingModes(workingModes: readonly number[]): void {
  if (workingModes.length !== 3 || !workingModes.every((m) => m === 1 || m === -1)) {
    throw new RangeError(`workingModes must be three signs, each 1 or -1 (got ${String(workingModes)})`);
  }
}

/**
 * Type-2 singular curves of the 3RRR at orientation φ for the given working modes: polylines of G where det A = 0
 * (the lines DA, EB, FC meet in one point or are parallel) inside the constant-orientation workspace. Every vertex has
 * |det A| ≤ 1e-11 with A's rows normalised as threeRRRJacobians does; neighbouring vertices are at most 1 % of the
 * workspace's size (the larger side of its bounding box) apart. A closed curve repeats its first vertex at its end;
 * an open one ends on the workspace boundary (1e-9 of the circle's radius inside it). [] when the workspace is empty
 * or has no singular point. RangeError for a bad geometry, a non-finite φ or working modes that are not three ±1.
 */
export function threeRRRTaskSingularCurves(g: ThreeRRRGeometry, phi: number, workingModes: readonly [Sign, Sign, Sign]): Vec2[][] {
  assertThreeRRRGeometry(g);
  assertFinite(phi, 'phi');
  assertWorkingModes(workingModes);
  const annuli = threeRRRWorkspaceAnnuli(g, phi);
  const arcs = annulusIntersectionBoundary(annuli);
  if (arcs.length === 0) return [];
  const r = platformRadius(g);
  const { A, B, C } = threeRRRInternal.vertices(0, 0, Math.cos(phi), Math.sin(phi), r);
  const set = (i: number, ox: number, oy: number, a: number, b: number, v: Vec2): void => {
    chain.set([ox, oy, a, b, v.x, v.y], 6 * i);
  };
  set(0, 0, 0, g.a1, g.b1, A);
  set(1, g.Qx, 0, g.a2, g.b2, B);
  set(2, g.Rx, g.Ry, g.a3, g.b3, C);
  modes.m0 = workingModes[0] === 1 ? 2 : 0;
  modes.m1 = workingModes[1] === 1 ? 2 : 0;
  modes.m2 = workingModes[2] === 1 ? 2 : 0;
  state.r = r;
  const box = arcsBox(arcs);
  state.size = Math.max(box[2] - box[0], box[3] - box[1]);
  if (!(state.size > 0)) return [];
  const ends: End[] = [];
  for (const arc of arcs) arcEnds(arc, ends);
  const tracer = new TaskTracer(ends);
  for (const end of ends) if (!end.used) tracer.traceFromEnd(end);
  gridSeeds(tracer, box, Math.min(...annuli.map((a) => a.outer - a.inner)));
  return tracer.curves.map((c) => {
    const out: Vec2[] = [];
    for (let k = 0; k + 1 < c.length; k += 2) out.push({ x: c[k] as number, y: c[k + 1] as number });
    return out;
  });
}
