// Circle–circle intersection: every five-bar FK/IK and every 3RRR chain IK is one of these (DESIGN.md §3).
import type { Vec2 } from './vec';

/** Where circleIntersectionPoints writes: x, y of the side +1 point, then x, y of the side −1 point. */
export const intersectionPoints = new Float64Array(4);

/**
 * Both intersections of circle ((x1, y1), r1) with circle ((x2, y2), r2), allocation-free, into intersectionPoints:
 * first the point p with cross(c2 − c1, p − c1) ≥ 0 (left of the ray c1→c2, side +1), then the other (side −1).
 * Returns false when the circles do not meet. A tangency within rounding (h² ≳ −1e-12·r1²) counts as meeting,
 * so configurations exactly on a singular curve still have their (double) solution. The one place this rule lives.
 */
export function circleIntersectionPoints(x1: number, y1: number, r1: number, x2: number, y2: number, r2: number): boolean {
  const dx = x2 - x1;
  const dy = y2 - y1;
  const d2 = dx * dx + dy * dy;
  if (d2 === 0) return false;
  // Along c1→c2 the chord's midpoint is k·(dx, dy) from c1 and the half-chord is m·(dx, dy) turned a quarter:
  // one division and one square root (this runs 6 times per 3RRR IK call and twice per five-bar FK or IK).
  const k = (d2 + r1 * r1 - r2 * r2) / (2 * d2);
  let h2 = r1 * r1 - k * k * d2;
  if (h2 < 0) {
    if (h2 < -1e-12 * Math.max(r1 * r1, 1e-300)) return false;
    h2 = 0;
  }
  const m = Math.sqrt(h2 / d2);
  const mx = x1 + k * dx;
  const my = y1 + k * dy;
  intersectionPoints[0] = mx - m * dy;
  intersectionPoints[1] = my + m * dx;
  intersectionPoints[2] = mx + m * dy;
  intersectionPoints[3] = my - m * dx;
  return true;
}

/**
 * The intersection of the circle (c1, r1) with the circle (c2, r2) on one side of the line c1→c2:
 * side = +1 gives the point p with cross(c2 − c1, p − c1) ≥ 0 (left of the ray), −1 the other.
 * Returns null when the circles do not meet (tangency rule: circleIntersectionPoints).
 */
export function circleIntersection(c1: Vec2, r1: number, c2: Vec2, r2: number, side: 1 | -1): Vec2 | null {
  if (!circleIntersectionPoints(c1.x, c1.y, r1, c2.x, c2.y, r2)) return null;
  const o = side === 1 ? 0 : 2;
  return { x: intersectionPoints[o] as number, y: intersectionPoints[o + 1] as number };
}
