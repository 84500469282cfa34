// 3-RPR type-2 singular curves at constant orientation: where the three leg lines meet in a point or are parallel, a conic in B1 (Sefrioui & Gosselin 1995) in closed form, clipped to the constant-orientation workspace.
//
// With unnormalised rows wi = Bi − Ai, moments mi = cross(ai, wi) (ai = Bi − B1, fixed at fixed φ) and X = B1 − A1:
// subtracting row 1 from rows 2 and 3 (wi = X + pi with pi = ai − Ai),
//   det = m3·cross(X, p2) − m2·cross(X, p3),   mi = cross(ai, X) − cross(ai, Ai),
// a quadratic in X with no constant term: the conic passes through A1 (where leg 1 has no direction). On the line
// X = τ·e(α) through A1 it is τ²·q2(α) + τ·q1(α), so every point of the conic but A1 is X(α) = −q1(α)/q2(α)·e(α),
// one point per direction α ∈ [0, π) (X(α + π) = X(α)): a rational parametrisation of the whole conic, every
// branch included, each vertex exactly on it up to rounding. Directions where q2 = 0 go to infinity (a hyperbola's
// or parabola's asymptotes); where q1 = q2 = 0 the conic splits and contains that whole line through A1.
// Vertices: α sampled and refined until neighbours inside the workspace are at most 0.8 % of its size apart; where
// the curve crosses the workspace boundary (a leg at rmin or rmax) the crossing is bisected in α. A line of a split
// conic through A1 is walked the same way, by its distance τ from A1.
import { annulusIntersectionBoundary } from '../annulusBoundary';
import { arcsBounds } from '../arcBounds';
import { assertFinite } from '../validate';
import type { Vec2 } from '../vec';
import { assertThreeRPRGeometry, threeRPRInternal, threeRPRShape, type ThreeRPRGeometry } from './threeRPR';
import { threeRPRWorkspaceAnnuli } from './threeRPRWorkspace';

/** Directions sampled on [0, π) before refinement. */
const BASE_SAMPLES = 720;
/** Largest distance between neighbouring vertices, as a fraction of the workspace size (DESIGN.md §2 asks for 1 %). */
const SPACING = 0.008;
/** Largest gap between a chord and the curve's point at its middle parameter, as a fraction of the workspace size. */
const SAGITTA = 2e-4;
/** Refinement depth at most (a halving of the parameter step each): down to the resolution of doubles near 1, for nearly split conics whose point runs fast. */
const MAX_DEPTH = 44;

/**
 * The problem of the current call: arms ai = Bi − B1 and pi = ai − Ai, ki = cross(ai, Ai) for legs 2 and 3; the stroke
 * and its rounding tolerance; the workspace's centre; and the direction of the line walked by linePoint.
 */
const conic = { a2x: 0, a2y: 0, a3x: 0, a3y: 0, p2x: 0, p2y: 0, p3x: 0, p3y: 0, k2: 0, k3: 0, rmin: 0, rmax: 0, tol: 0, cx: 0, cy: 0, lx: 1, ly: 0 };

/** q2(α) and q1(α): the conic on the line X = τ·e(α) is τ²·q2 + τ·q1. */
const q = { q2: 0, q1: 0 };
function coefficients(alpha: number): void {
  const ex = Math.cos(alpha), ey = Math.sin(alpha);
  const { a2x, a2y, a3x, a3y, p2x, p2y, p3x, p3y, k2, k3 } = conic;
  const c2 = ex * p2y - ey * p2x, c3 = ex * p3y - ey * p3x;
  q.q2 = (a3x * ey - a3y * ex) * c2 - (a2x * ey - a2y * ex) * c3;
  q.q1 = k2 * c3 - k3 * c2;
}

/**
 * How far inside the workspace B1 − A1 = (x, y) is: the least of ρi − rmin and rmax − ρi over the legs, plus the
 * rounding tolerance (≥ 0 inside, so a leg at its stroke end counts as inside); −Infinity for a non-finite point.
 */
function marginAt(x: number, y: number): number {
  const { rmin, rmax, tol } = conic;
  const r1 = Math.hypot(x, y);
  const r2 = Math.hypot(x + conic.p2x, y + conic.p2y);
  const r3 = Math.hypot(x + conic.p3x, y + conic.p3y);
  const m = Math.min(r1 - rmin, rmax - r1, r2 - rmin, rmax - r2, r3 - rmin, rmax - r3) + tol;
  return m === m ? m : -Infinity;
}

/** Every leg within [rmin, rmax] (to the rounding tolerance). */
const inside = (x: number, y: number): boolean => marginAt(x, y) >= 0;

/** A point of a parametrised curve, and its workspace margin (marginAt). */
const at = { x: 0, y: 0, margin: -Infinity };
type Curve = (s: number) => void;

/** The conic's point X(α) = −q1/q2·e(α): non-finite where q2 = 0, and undefined (NaN) where q1 and q2 both vanish. */
const conicPoint: Curve = (alpha) => {
  coefficients(alpha);
  const ref = walkLimits.ref;
  // 0/0 in that direction: the conic holds the whole line there (walked on its own), X(α) is rounding noise.
  const tau = Math.abs(q.q2) * ref + Math.abs(q.q1) <= 1e-12 * ref * ref * ref ? NaN : -q.q1 / q.q2;
  at.x = tau * Math.cos(alpha);
  at.y = tau * Math.sin(alpha);
  at.margin = marginAt(at.x, at.y);
};

/** The point τ·(lx, ly) of the line through A1 in the direction conic.lx, ly. */
const linePoint: Curve = (tau) => {
  at.x = tau * conic.lx;
  at.y = tau * conic.ly;
  at.margin = marginAt(at.x, at.y);
};

/** The parameter between lo (inside: `insideLo`) and hi where the curve crosses the workspace boundary, by bisection. */
function crossing(curve: Curve, lo: number, hi: number, insideLo: boolean): number {
  let a = lo, b = hi;
  for (let it = 0; it < 60; it++) {
    const mid = 0.5 * (a + b);
    curve(mid);
    if (at.margin >= 0 === insideLo) a = mid;
    else b = mid;
  }
  // The inside end, so the vertex is in the workspace.
  return insideLo ? a : b;
}

/** The conic's value det(X) = m3·cross(X, p2) − m2·cross(X, p3) and its gradient, into `grad` (value in grad.f). */
const grad = { f: 0, fx: 0, fy: 0 };
function conicValue(x: number, y: number): void {
  const { a2x, a2y, a3x, a3y, p2x, p2y, p3x, p3y, k2, k3 } = conic;
  const m2 = a2x * y - a2y * x - k2, m3 = a3x * y - a3y * x - k3;
  const c2 = x * p2y - y * p2x, c3 = x * p3y - y * p3x;
  grad.f = m3 * c2 - m2 * c3;
  // ∇cross(a, X) = (−a.y, a.x), ∇cross(X, p) = (p.y, −p.x).
  grad.fx = -a3y * c2 + m3 * p2y + a2y * c3 - m2 * p3y;
  grad.fy = a3x * c2 - m3 * p2x - a2x * c3 + m2 * p3x;
}

/**
 * An end of a piece, bisected in the curve's parameter, put onto the workspace boundary exactly: Newton in the plane on
 * det = 0 and |X + pi| = bound for the leg nearest a stroke end. Bisection alone places it only to the parameter's
 * resolution times the curve's speed, which is large where the conic is nearly split. Into `at`; unchanged when
 * Newton does not settle next to it.
 */
function polishEnd(): void {
  const x0 = at.x, y0 = at.y;
  const offsets = [0, 0, conic.p2x, conic.p2y, conic.p3x, conic.p3y];
  let leg = 0, bound = conic.rmin, miss = Infinity;
  for (let i = 0; i < 3; i++) {
    const r = Math.hypot(x0 + (offsets[2 * i] as number), y0 + (offsets[2 * i + 1] as number));
    for (const b of [conic.rmin, conic.rmax]) {
      if (Math.abs(r - b) < miss) {
        miss = Math.abs(r - b);
        leg = i;
        bound = b;
      }
    }
  }
  if (!(bound > 0)) return;
  const ox = offsets[2 * leg] as number, oy = offsets[2 * leg + 1] as number;
  let x = x0, y = y0;
  for (let it = 0; it < 6; it++) {
    conicValue(x, y);
    const wx = x + ox, wy = y + oy, r = Math.hypot(wx, wy);
    const e1 = -grad.f, e2 = bound - r;
    const gx = wx / r, gy = wy / r;
    const det = grad.fx * gy - grad.fy * gx;
    if (!(Math.abs(det) > 0)) return;
    x += (e1 * gy - grad.fy * e2) / det;
    y += (grad.fx * e2 - gx * e1) / det;
  }
  // A short move only (the bisected end is close): the last chord keeps within the spacing limit.
  if (!(Math.hypot(x - x0, y - y0) <= 0.05 * walkLimits.spacing) || !inside(x, y)) return;
  at.x = x;
  at.y = y;
}

/** Polylines of a curve, built while its parameter is walked in order. */
class Pieces {
  readonly lines: number[][] = [];
  private current: number[] | null = null;

  add(x: number, y: number): void {
    if (!this.current) {
      this.current = [];
      this.lines.push(this.current);
    }
    const c = this.current;
    // A refined step can land on the vertex it started from (where the curve passes slowly).
    if (c.length >= 2 && c[c.length - 2] === x && c[c.length - 1] === y) return;
    c.push(x, y);
  }

  end(): void {
    this.current = null;
  }

  get open(): boolean {
    return this.current !== null;
  }
}

/** Walk settings of the current call: the largest vertex spacing, the largest chord-to-curve gap, the length scale of q1, q2. */
const walkLimits = { spacing: 0, sagitta: 0, ref: 1 };

/**
 * Walks the parameter over (lo, hi] from the point at lo (already handled), and cuts the pieces at every crossing of
 * the workspace boundary. It refines where the chord is too long or strays from the curve (its midpoint off the
 * curve's by more than the sagitta limit) while some of it is in the workspace, or could be: the workspace margin is
 * 1-Lipschitz in B1, so a part of the curve whose ends lie further outside together than the part is long (chord plus
 * its bulge) cannot reach inside, and is left coarse (the curve far outside, out to its asymptotes, costs nothing).
 */
function walk(curve: Curve, lo: number, hi: number, xLo: number, yLo: number, mLo: number, pieces: Pieces, depth: number): void {
  curve(hi);
  const xHi = at.x, yHi = at.y, mHi = at.margin;
  const mid = 0.5 * (lo + hi);
  curve(mid);
  const xm = at.x, ym = at.y, mMid = at.margin;
  const insideLo = mLo >= 0, insideHi = mHi >= 0, insideMid = mMid >= 0;
  const chord = Math.hypot(xHi - xLo, yHi - yLo);
  const bulge = Math.hypot(xm - 0.5 * (xLo + xHi), ym - 0.5 * (yLo + yHi));
  const coarse = !(chord <= walkLimits.spacing && bulge <= walkLimits.sagitta);
  // Both ends undefined or at infinity (q2 = 0, or q1 = q2 = 0 on a split conic's line): nothing to draw there.
  const endsFinite = Number.isFinite(xLo + yLo) || Number.isFinite(xHi + yHi);
  const mayEnter = insideLo || insideHi || insideMid || (endsFinite && !(-mLo - mHi > 2 * chord + 4 * bulge));
  if (depth < MAX_DEPTH && coarse && mayEnter) {
    walk(curve, lo, mid, xLo, yLo, mLo, pieces, depth + 1);
    walk(curve, mid, hi, xm, ym, mMid, pieces, depth + 1);
    return;
  }
  if (insideLo && insideHi) pieces.add(xHi, yHi);
  else if (insideLo !== insideHi) {
    curve(crossing(curve, lo, hi, insideLo));
    polishEnd();
    pieces.add(at.x, at.y);
    if (insideLo) pieces.end();
    else pieces.add(xHi, yHi);
  }
}

/** Walks the curve over [from, to] in `samples` steps (refined as walk does); its pieces. */
function walkCurve(curve: Curve, from: number, to: number, samples: number, pieces: Pieces): void {
  curve(from);
  let x = at.x, y = at.y, margin = at.margin;
  if (margin >= 0) pieces.add(x, y);
  for (let k = 1; k <= samples; k++) {
    const lo = from + ((k - 1) * (to - from)) / samples, hi = k === samples ? to : from + (k * (to - from)) / samples;
    walk(curve, lo, hi, x, y, margin, pieces, 0);
    curve(hi);
    x = at.x;
    y = at.y;
    margin = at.margin;
  }
}

const toVec2 = (l: readonly number[]): Vec2[] => {
  const out: Vec2[] = [];
  for (let k = 0; k + 1 < l.length; k += 2) out.push({ x: l[k] as number, y: l[k + 1] as number });
  return out;
};

/**
 * Type-2 singular curves of the 3-RPR at orientation φ: polylines of B1 where the three leg lines meet in a point or
 * are parallel (det A = 0), inside the constant-orientation workspace (every leg within [rmin, rmax]). Every vertex is
 * a point of the conic (|det A| ≤ 1e-9 with unit leg directions and moments over L, up to rounding); neighbouring
 * vertices are at most 0.8 % of the workspace's size (the larger side of its bounding box) apart; a curve ends on the
 * workspace boundary (a leg at a stroke end) or is closed (first vertex repeated). [] when the workspace is empty or
 * the curve misses it; also [] when every posture is singular (the three leg lines through one point for every B1,
 * e.g. A1 = A2 = A3). RangeError for a bad geometry or a non-finite φ.
 */
export function threeRPRTaskSingularCurves(g: ThreeRPRGeometry, phi: number): Vec2[][] {
  assertThreeRPRGeometry(g);
  assertFinite(phi, 'phi');
  const bounds = arcsBounds(annulusIntersectionBoundary(threeRPRWorkspaceAnnuli(g, phi)));
  if (!bounds) return [];
  const size = Math.max(bounds.xMax - bounds.xMin, bounds.yMax - bounds.yMin);
  if (!(size > 0)) return [];
  const { B2, B3 } = threeRPRInternal.vertices(g, threeRPRShape(g), 0, 0, phi);
  conic.a2x = B2.x;
  conic.a2y = B2.y;
  conic.a3x = B3.x;
  conic.a3y = B3.y;
  conic.p2x = B2.x - g.A2x;
  conic.p2y = B2.y;
  conic.p3x = B3.x - g.A3x;
  conic.p3y = B3.y - g.A3y;
  conic.k2 = -B2.y * g.A2x;
  conic.k3 = B3.x * g.A3y - B3.y * g.A3x;
  conic.rmin = g.rmin;
  conic.rmax = g.rmax;
  conic.tol = 1e-12 * Math.max(1, g.rmax);
  conic.cx = 0.5 * (bounds.xMin + bounds.xMax);
  conic.cy = 0.5 * (bounds.yMin + bounds.yMax);
  walkLimits.spacing = SPACING * size;
  walkLimits.sagitta = SAGITTA * size;
  // q2 is quadratic and q1 cubic in lengths: compared against the design's length scale.
  const ref = Math.max(size, Math.hypot(B2.x, B2.y), Math.hypot(B3.x, B3.y), Math.abs(g.A2x), Math.hypot(g.A3x, g.A3y));
  walkLimits.ref = ref;
  const small = (alpha: number): boolean => {
    coefficients(alpha);
    return Math.abs(q.q2) * ref + Math.abs(q.q1) <= 1e-12 * ref * ref * ref;
  };
  // Every posture singular: q2 and q1 vanish in every direction (three generic ones tried).
  if (small(0.3) && small(1.4) && small(2.6)) return [];
  const pieces = new Pieces();
  const step = Math.PI / BASE_SAMPLES;
  walkCurve(conicPoint, 0, Math.PI, BASE_SAMPLES, pieces);
  const lines = pieces.lines;
  // α = π is α = 0 again: a piece running through it continues into the first piece, or closes on itself.
  conicPoint(0);
  if (at.margin >= 0 && pieces.open && lines.length >= 1) {
    const last = lines[lines.length - 1] as number[];
    const first = lines[0] as number[];
    if (last === first) {
      // One piece all round: closed (its last vertex is X(π) = X(0) up to rounding; make it exactly the first).
      last[last.length - 2] = first[0] as number;
      last[last.length - 1] = first[1] as number;
    } else {
      lines.pop();
      lines[0] = [...last, ...first.slice(2)];
    }
  }
  // A split conic: where q2 and q1 vanish together the whole line through A1 in that direction is singular.
  const lineRange = Math.hypot(conic.cx, conic.cy) + 1.5 * size;
  coefficients(0);
  let previous = q.q2;
  for (let k = 1; k <= BASE_SAMPLES; k++) {
    const hi = k === BASE_SAMPLES ? Math.PI : k * step;
    coefficients(hi);
    const current = q.q2;
    if ((current < 0) !== (previous < 0) || current === 0) {
      let a = hi - step, b = hi, fa = previous;
      for (let it = 0; it < 60; it++) {
        const mid = 0.5 * (a + b);
        coefficients(mid);
        if ((q.q2 < 0) === (fa < 0)) {
          a = mid;
          fa = q.q2;
        } else b = mid;
      }
      const root = 0.5 * (a + b);
      if (small(root)) {
        conic.lx = Math.cos(root);
        conic.ly = Math.sin(root);
        const line = new Pieces();
        walkCurve(linePoint, -lineRange, lineRange, 64, line);
        lines.push(...line.lines);
      }
    }
    previous = current;
  }
  return lines.filter((l) => l.length >= 4).map(toVec2);
}
