// Path definitions of issue 13 and their sampling over s ∈ [0, 1]: task-space shapes of P or G (inverse mode) and straight joint-space segments (forward mode).
import type { Sign } from './chains';
import { assertFinite } from './validate';
import type { Vec2 } from './vec';

/** A straight segment from → to, a full circle about `centre` starting at `start` (direction +1 counter-clockwise), or a freehand polyline. */
export type PathShape =
  | { kind: 'segment'; from: Vec2; to: Vec2 }
  | { kind: 'circle'; centre: Vec2; start: Vec2; direction: Sign }
  | { kind: 'polyline'; points: readonly Vec2[] };

/**
 * An inverse-mode path: P (five-bar) or G (3RRR) along `shape`; for the 3RRR φ goes linearly from phi[0] to phi[1]
 * (equal ends hold it; radians, not wrapped, so a turn of more than π is possible). The five-bar ignores `phi`.
 */
export type TaskPath = { shape: PathShape; phi?: readonly [number, number] };

/** A forward-mode path: the crank angles along the straight segment from → to in joint space (radians, taken literally). */
export type JointPath = { from: readonly number[]; to: readonly number[] };

/** A path as a function of s into plain input values: (x, y, φ) for a task path, (θ1, θ2[, θ3]) for a joint path. */
export type PathFunction = (s: number) => readonly number[];

/** Largest number of samples a tracked path or an imported file may have. */
export const MAX_PATH_SAMPLES = 100_000;

function assertPoint(p: Vec2, field: string): void {
  assertFinite(p.x, `${field}.x`);
  assertFinite(p.y, `${field}.y`);
}

/** RangeError naming the field for a non-finite coordinate, a circle of radius 0 or a polyline of fewer than 2 points. */
export function assertTaskPath(path: TaskPath): void {
  const shape = path.shape;
  if (shape.kind === 'segment') {
    assertPoint(shape.from, 'path.from');
    assertPoint(shape.to, 'path.to');
  } else if (shape.kind === 'circle') {
    assertPoint(shape.centre, 'path.centre');
    assertPoint(shape.start, 'path.start');
    if (!(Math.hypot(shape.start.x - shape.centre.x, shape.start.y - shape.centre.y) > 0)) {
      throw new RangeError('path.start must differ from path.centre (a circle of radius > 0)');
    }
  } else {
    if (shape.points.length < 2) throw new RangeError(`path.points must hold at least 2 points (got ${shape.points.length})`);
    shape.points.forEach((p, i) => {
      assertPoint(p, `path.points[${i}]`);
    });
  }
  if (path.phi) {
    assertFinite(path.phi[0], 'path.phi[0]');
    assertFinite(path.phi[1], 'path.phi[1]');
  }
}

/** RangeError for ends of different or wrong lengths (2 or 3 angles) or a non-finite angle. */
export function assertJointPath(path: JointPath, angles: 2 | 3): void {
  for (const end of ['from', 'to'] as const) {
    if (path[end].length !== angles) throw new RangeError(`path.${end} must hold ${angles} angles (got ${path[end].length})`);
    path[end].forEach((t, i) => {
      assertFinite(t, `path.${end}[${i}]`);
    });
  }
}

/** Cumulative arc length of a polyline, from 0 at its first point. */
function cumulativeLengths(points: readonly Vec2[]): Float64Array {
  const lengths = new Float64Array(points.length);
  for (let i = 1; i < points.length; i++) {
    const a = points[i - 1] as Vec2, b = points[i] as Vec2;
    lengths[i] = (lengths[i - 1] as number) + Math.hypot(b.x - a.x, b.y - a.y);
  }
  return lengths;
}

/** The point at arc-length fraction s of a polyline (its first point when it has length 0). */
function polylinePoint(points: readonly Vec2[], lengths: Float64Array, s: number): Vec2 {
  const total = lengths[lengths.length - 1] as number;
  const first = points[0] as Vec2;
  if (!(total > 0)) return first;
  const at = s * total;
  // Binary search for the segment [i − 1, i] holding arc length `at`: the freehand path has many vertices.
  let lo = 1, hi = points.length - 1;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if ((lengths[mid] as number) < at) lo = mid + 1;
    else hi = mid;
  }
  const a = points[lo - 1] as Vec2, b = points[lo] as Vec2;
  const piece = (lengths[lo] as number) - (lengths[lo - 1] as number);
  const f = piece > 0 ? (at - (lengths[lo - 1] as number)) / piece : 0;
  return { x: a.x + f * (b.x - a.x), y: a.y + f * (b.y - a.y) };
}

/** The point of a shape at s ∈ [0, 1] (a polyline by arc length, a circle by angle). */
export function shapeSampler(shape: PathShape): (s: number) => Vec2 {
  if (shape.kind === 'segment') {
    const { from, to } = shape;
    return (s) => ({ x: from.x + s * (to.x - from.x), y: from.y + s * (to.y - from.y) });
  }
  if (shape.kind === 'circle') {
    const { centre, start, direction } = shape;
    const radius = Math.hypot(start.x - centre.x, start.y - centre.y);
    const angle0 = Math.atan2(start.y - centre.y, start.x - centre.x);
    // s = 0 and s = 1 are both exactly `start`, so a closed path starts and ends at the robot's posture.
    return (s) => (s <= 0 || s >= 1 ? { x: start.x, y: start.y } : {
      x: centre.x + radius * Math.cos(angle0 + direction * 2 * Math.PI * s),
      y: centre.y + radius * Math.sin(angle0 + direction * 2 * Math.PI * s),
    });
  }
  const points = shape.points;
  const lengths = cumulativeLengths(points);
  return (s) => polylinePoint(points, lengths, s);
}

/** The task path as (x, y, φ) at s; φ is 0 when the path holds none. Validates the path first. */
export function taskPathFunction(path: TaskPath): PathFunction {
  assertTaskPath(path);
  const point = shapeSampler(path.shape);
  const [phi0, phi1] = path.phi ?? [0, 0];
  return (s) => {
    const p = point(s);
    return [p.x, p.y, phi0 + s * (phi1 - phi0)];
  };
}

/** The joint path as crank angles at s (linear from `from` to `to`). Validates the path first. */
export function jointPathFunction(path: JointPath, angles: 2 | 3): PathFunction {
  assertJointPath(path, angles);
  const { from, to } = path;
  return (s) => from.map((a, i) => a + s * ((to[i] as number) - a));
}

/**
 * Piecewise-linear path through rows of values at non-decreasing parameters `s` (an imported file; two rows at one s
 * are a jump, the later row from there on): s before the first row or after the last holds the end row. RangeError
 * when s decreases, or a row differs in length or holds a non-finite value.
 */
export function tablePathFunction(s: readonly number[], rows: readonly (readonly number[])[]): PathFunction {
  if (s.length === 0 || s.length !== rows.length) throw new RangeError(`path rows (${rows.length}) and s values (${s.length}) must match and not be empty`);
  s.forEach((v, i) => {
    assertFinite(v, `s[${i}]`);
    if (i > 0 && !(v >= (s[i - 1] as number))) throw new RangeError(`s[${i}] must not be less than s[${i - 1}]`);
  });
  const width = (rows[0] as readonly number[]).length;
  rows.forEach((r, i) => {
    if (r.length !== width) throw new RangeError(`rows[${i}] must hold ${width} values`);
    r.forEach((v, j) => {
      assertFinite(v, `rows[${i}][${j}]`);
    });
  });
  return (t) => {
    if (t <= (s[0] as number)) return rows[0] as readonly number[];
    if (t >= (s[s.length - 1] as number)) return rows[rows.length - 1] as readonly number[];
    let lo = 1, hi = s.length - 1;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if ((s[mid] as number) < t) lo = mid + 1;
      else hi = mid;
    }
    const a = rows[lo - 1] as readonly number[], b = rows[lo] as readonly number[];
    const piece = (s[lo] as number) - (s[lo - 1] as number);
    if (!(piece > 0)) return b;
    const f = (t - (s[lo - 1] as number)) / piece;
    return a.map((v, j) => v + f * ((b[j] as number) - v));
  };
}

/** `count` evenly spaced parameters 0, 1/(count − 1), …, 1; RangeError unless count is an integer in 2…MAX_PATH_SAMPLES. */
export function pathParameters(count: number): number[] {
  if (!Number.isInteger(count) || count < 2 || count > MAX_PATH_SAMPLES) {
    throw new RangeError(`count must be an integer in 2…${MAX_PATH_SAMPLES} (got ${String(count)})`);
  }
  return Array.from({ length: count }, (_, k) => (k === count - 1 ? 1 : k / (count - 1)));
}
