// Exact boundary of an intersection of annuli, as circular arcs: the five-bar workspace (2 annuli) and the 3RRR constant-orientation workspace (3).
import type { Vec2 } from './vec';

export type Annulus = { center: Vec2; inner: number; outer: number };

/** A counter-clockwise arc from `start` to `end` (end > start, end − start ≤ 2π) on circle (center, radius). */
export type Arc = {
  center: Vec2;
  radius: number;
  start: number;
  end: number;
  /** Which annulus the arc belongs to, and whether it is that annulus's outer or inner circle. */
  annulus: number;
  kind: 'outer' | 'inner';
};

const TWO_PI = 2 * Math.PI;
/**
 * How far outside another annulus a piece's midpoint may be and still count as on it: rounding level (a midpoint
 * lies strictly inside its piece, so only coincident circles come this close). A looser 1e-9 kept a concentric inner
 * circle 3e-9 inside the other annulus's hole (b = 0, L2 − L1 and L3 − L4 3e-9 apart), a boundary that is not one.
 */
const PIECE_TOLERANCE = 1e-12;

/**
 * Circles whose centres and radii agree to rounding are one circle: their "crossings" are noise (centres 5e-324
 * apart with equal radii cut each other at ±90°), and keeping both drew every arc twice (found by the property test).
 */
function coincident(c: Vec2, r: number, c2: Vec2, r2: number): boolean {
  const scale = PIECE_TOLERANCE * Math.max(1, r, r2);
  return Math.hypot(c2.x - c.x, c2.y - c.y) <= scale && Math.abs(r - r2) <= scale;
}

/** Angles (in [0, 2π)) on circle (c, r) where it meets circle (c2, r2); none when they are disjoint, nested or coincident. */
function crossingAngles(c: Vec2, r: number, c2: Vec2, r2: number, out: number[]): void {
  const dx = c2.x - c.x;
  const dy = c2.y - c.y;
  const d = Math.hypot(dx, dy);
  // Concentric to rounding: nested or coincident, no crossing (an angle from a centre offset of 1e-300 is noise).
  if (d <= PIECE_TOLERANCE * Math.max(1, r, r2) || d > r + r2 || d < Math.abs(r - r2)) return;
  const base = Math.atan2(dy, dx);
  const cosHalf = Math.min(1, Math.max(-1, (d * d + r * r - r2 * r2) / (2 * d * r)));
  const half = Math.acos(cosHalf);
  for (const a of [base - half, base + half]) out.push(((a % TWO_PI) + TWO_PI) % TWO_PI);
}

/** True when p lies in the closed annulus (with a relative tolerance so boundary points count as inside). */
export function inAnnulus(p: Vec2, a: Annulus, tolerance = 1e-9): boolean {
  const d = Math.hypot(p.x - a.center.x, p.y - a.center.y);
  const tol = tolerance * Math.max(1, a.outer);
  return d <= a.outer + tol && d >= a.inner - tol;
}

/**
 * Arcs bounding ∩ annuli. Every circle is cut at its crossings with every other circle, and a piece is kept
 * when its midpoint lies in all the other annuli: a point of one annulus's boundary circle is on the boundary
 * of the intersection exactly when the others admit it. Inner circles of radius 0 are points, not arcs.
 */
export function annulusIntersectionBoundary(annuli: readonly Annulus[]): Arc[] {
  const circles: { center: Vec2; radius: number; annulus: number; kind: 'outer' | 'inner' }[] = [];
  annuli.forEach((a, i) => {
    circles.push({ center: a.center, radius: a.outer, annulus: i, kind: 'outer' });
    if (a.inner > 1e-12 * a.outer) circles.push({ center: a.center, radius: a.inner, annulus: i, kind: 'inner' });
  });
  const arcs: Arc[] = [];
  const cuts: number[] = [];
  circles.forEach((circle, i) => {
    // A circle identical to an earlier one would draw the same arcs twice.
    const duplicate = circles.some((o, j) => j < i && coincident(o.center, o.radius, circle.center, circle.radius));
    if (duplicate) return;
    cuts.length = 0;
    circles.forEach((other, j) => {
      if (j !== i) crossingAngles(circle.center, circle.radius, other.center, other.radius, cuts);
    });
    cuts.sort((p, q) => p - q);
    const pieces: [number, number][] = [];
    if (cuts.length === 0) pieces.push([0, TWO_PI]);
    else {
      for (let k = 0; k < cuts.length; k++) {
        const start = cuts[k] as number;
        const end = k + 1 < cuts.length ? (cuts[k + 1] as number) : (cuts[0] as number) + TWO_PI;
        if (end - start > 1e-12) pieces.push([start, end]);
      }
    }
    for (const [start, end] of pieces) {
      const mid = (start + end) / 2;
      const p = { x: circle.center.x + circle.radius * Math.cos(mid), y: circle.center.y + circle.radius * Math.sin(mid) };
      if (annuli.every((a, k) => k === circle.annulus || inAnnulus(p, a, PIECE_TOLERANCE))) {
        arcs.push({ center: circle.center, radius: circle.radius, start, end, annulus: circle.annulus, kind: circle.kind });
      }
    }
  });
  return mergeAdjacentArcs(arcs);
}

/** Joins consecutive kept pieces of the same circle so each visible arc is drawn as one path. */
function mergeAdjacentArcs(arcs: Arc[]): Arc[] {
  const merged: Arc[] = [];
  for (const arc of arcs) {
    const last = merged[merged.length - 1];
    if (last && last.annulus === arc.annulus && last.kind === arc.kind && Math.abs(last.end - arc.start) < 1e-12) last.end = arc.end;
    else merged.push({ ...arc });
  }
  // The last piece of a circle may continue into its first (across angle 0).
  for (let i = 0; i < merged.length; i++) {
    const first = merged[i] as Arc;
    let j = i;
    while (j + 1 < merged.length && (merged[j + 1] as Arc).annulus === first.annulus && (merged[j + 1] as Arc).kind === first.kind) j++;
    const last = merged[j] as Arc;
    if (j > i && Math.abs(last.end - (first.start + TWO_PI)) < 1e-12) {
      first.start = last.start - TWO_PI;
      merged.splice(j, 1);
    }
  }
  return merged;
}
