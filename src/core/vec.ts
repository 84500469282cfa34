// Plain 2-D vector math on {x, y} records: the one place the core does vector arithmetic.

export type Vec2 = { x: number; y: number };

export const vec = (x: number, y: number): Vec2 => ({ x, y });
export const add = (a: Vec2, b: Vec2): Vec2 => ({ x: a.x + b.x, y: a.y + b.y });
export const sub = (a: Vec2, b: Vec2): Vec2 => ({ x: a.x - b.x, y: a.y - b.y });
export const scale = (a: Vec2, k: number): Vec2 => ({ x: a.x * k, y: a.y * k });
export const dot = (a: Vec2, b: Vec2): number => a.x * b.x + a.y * b.y;
/** z-component of the 3-D cross product: > 0 when b is counter-clockwise from a. */
export const cross = (a: Vec2, b: Vec2): number => a.x * b.y - a.y * b.x;
export const length = (a: Vec2): number => Math.hypot(a.x, a.y);
export const distance = (a: Vec2, b: Vec2): number => Math.hypot(a.x - b.x, a.y - b.y);
/** Unit vector at angle alpha: e(α) = (cos α, sin α). */
export const unit = (alpha: number): Vec2 => ({ x: Math.cos(alpha), y: Math.sin(alpha) });
/** p + r·e(α). */
export const polar = (p: Vec2, r: number, alpha: number): Vec2 => ({
  x: p.x + r * Math.cos(alpha),
  y: p.y + r * Math.sin(alpha),
});
/** Direction of the vector from a to b, in (−π, π]. */
export const angleOf = (from: Vec2, to: Vec2): number => angleFrom(from.x, from.y, to.x, to.y);
/** angleOf on plain numbers, for the allocation-free solvers: the direction of (tx, ty) − (fx, fy), in (−π, π]. */
export const angleFrom = (fx: number, fy: number, tx: number, ty: number): number => wrapAngle(Math.atan2(ty - fy, tx - fx));

/** Wraps any finite angle into (−π, π], the range every returned angle of the core lies in. */
export function wrapAngle(alpha: number): number {
  if (alpha > -Math.PI && alpha <= Math.PI) return alpha;
  const twoPi = 2 * Math.PI;
  const wrapped = alpha - twoPi * Math.floor((alpha + Math.PI) / twoPi);
  return wrapped <= -Math.PI ? wrapped + twoPi : wrapped;
}

/** Signed difference a − b folded into (−π, π]: the short way round. */
export const angleDiff = (a: number, b: number): number => wrapAngle(a - b);

/** +1 / −1: the sign of a branch's defining cross product (0 counts as +1); every robot's branch labels. */
export type Sign = 1 | -1;

/** Sign as ±1 with 0 counted as +1, for branch labels. */
export const signOf = (v: number): Sign => (v < 0 ? -1 : 1);
