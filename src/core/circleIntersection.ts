// Circle–circle intersection: every five-bar FK/IK and every 3RRR chain IK is one of these (DESIGN.md §3).
import type { Vec2 } from './vec';

/**
 * The intersection of the circle (c1, r1) with the circle (c2, r2) on one side of the line c1→c2:
 * side = +1 gives the point p with cross(c2 − c1, p − c1) ≥ 0 (left of the ray), −1 the other.
 * Returns null when the circles do not meet. A tangency within rounding (h² ≳ −1e-12·r1²) counts as meeting,
 * so configurations exactly on a singular curve still have their (double) solution.
 */
export function circleIntersection(c1: Vec2, r1: number, c2: Vec2, r2: number, side: 1 | -1): Vec2 | null {
  const dx = c2.x - c1.x;
  const dy = c2.y - c1.y;
  const d2 = dx * dx + dy * dy;
  if (d2 === 0) return null;
  const d = Math.sqrt(d2);
  // a: distance from c1 along c1→c2 to the chord; h: half-chord.
  const a = (d2 + r1 * r1 - r2 * r2) / (2 * d);
  let h2 = r1 * r1 - a * a;
  if (h2 < 0) {
    if (h2 < -1e-12 * Math.max(r1 * r1, 1e-300)) return null;
    h2 = 0;
  }
  const h = Math.sqrt(h2);
  const ux = dx / d;
  const uy = dy / d;
  return { x: c1.x + a * ux - side * h * uy, y: c1.y + a * uy + side * h * ux };
}
