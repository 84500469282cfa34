// The `path` key of a link (issue 13 §5): a path written compactly (a freehand one simplified to at most 64 points so the link stays under 2 000 characters) and read back validated, a bad value refused with a notice naming the key.
import type { JointPath, PathShape, TaskPath, Vec2 } from '../core';
import { POSITION_RANGE } from './limits';
import { notice } from './notice';
import type { PathRobotSpec } from './pathRobot';
import { degrees, formatQueryNumber, parseNumber, radians, type Parsed } from './queryValues';

export const PATH_KEY = 'path';
/** A path as the lab keeps it: a task path in inverse mode, a joint segment in forward mode. */
export type PathDefinition = { mode: 'ik'; path: TaskPath } | { mode: 'fk'; path: JointPath };

/** Most vertices a freehand path keeps in a link. */
export const MAX_LINK_POINTS = 64;
/** Longest `path` value the writer makes: the rest of a 3RRR link is under 500 characters, so the link stays under 2 000. */
export const MAX_PATH_VALUE_LENGTH = 1400;
/** Freehand vertices are written to this many decimals (model units: far below a pixel at any zoom the lab allows). */
const POLYLINE_DECIMALS = 4;
const ANGLE_RANGE = { min: -360, max: 360 } as const;
const PHI_RANGE = { min: -3600, max: 3600 } as const;

// Separators that encodeURIComponent leaves alone ('_' between numbers, '~' before the φ ends), so the value is written as is.
const NUMBER_SEPARATOR = '_';
const PHI_SEPARATOR = '~phi_';

const join = (values: readonly string[]): string => values.join(NUMBER_SEPARATOR);
const fixed = (v: number): string => formatQueryNumber(Number(v.toFixed(POLYLINE_DECIMALS)));

/** Distance from p to the segment a–b. */
function segmentDistance(p: Vec2, a: Vec2, b: Vec2): number {
  const dx = b.x - a.x, dy = b.y - a.y;
  const l2 = dx * dx + dy * dy;
  const t = l2 > 0 ? Math.max(0, Math.min(1, ((p.x - a.x) * dx + (p.y - a.y) * dy) / l2)) : 0;
  return Math.hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

/** Douglas–Peucker (1973): the vertices that keep the polyline within `tolerance` of the original; the ends always stay. */
export function simplifyPolyline(points: readonly Vec2[], tolerance: number): Vec2[] {
  if (points.length <= 2) return [...points];
  const keep = new Uint8Array(points.length);
  keep[0] = 1;
  keep[points.length - 1] = 1;
  // An explicit stack: a freehand trace may have thousands of vertices.
  const stack: [number, number][] = [[0, points.length - 1]];
  while (stack.length > 0) {
    const [first, last] = stack.pop() as [number, number];
    let worst = -1, index = -1;
    for (let i = first + 1; i < last; i++) {
      const d = segmentDistance(points[i] as Vec2, points[first] as Vec2, points[last] as Vec2);
      if (d > worst) {
        worst = d;
        index = i;
      }
    }
    if (index >= 0 && worst > tolerance) {
      keep[index] = 1;
      stack.push([first, index], [index, last]);
    }
  }
  return points.filter((_, i) => keep[i] === 1);
}

function shapeValue(shape: PathShape): string {
  const n = formatQueryNumber;
  if (shape.kind === 'segment') return join(['seg', n(shape.from.x), n(shape.from.y), n(shape.to.x), n(shape.to.y)]);
  if (shape.kind === 'circle') return join(['circ', n(shape.centre.x), n(shape.centre.y), n(shape.start.x), n(shape.start.y), String(shape.direction)]);
  return join(['poly', ...shape.points.flatMap((p) => [fixed(p.x), fixed(p.y)])]);
}

function taskValue(path: TaskPath): string {
  const phi = path.phi ? `${PHI_SEPARATOR}${join(path.phi.map((p) => formatQueryNumber(degrees(p))))}` : '';
  return `${shapeValue(path.shape)}${phi}`;
}

/**
 * A freehand path fitted to a link: at most MAX_LINK_POINTS vertices and a value of at most `maxLength` characters,
 * with the smallest Douglas–Peucker tolerance that does it (bisected on a scale of the path's size).
 */
export function linkPolyline(points: readonly Vec2[], fits: (points: readonly Vec2[]) => boolean): Vec2[] {
  if (fits(points)) return [...points];
  let size = 0;
  for (const p of points) size = Math.max(size, Math.hypot(p.x - (points[0] as Vec2).x, p.y - (points[0] as Vec2).y));
  let lo = 0, hi = Math.max(size, 1e-9);
  let best = simplifyPolyline(points, hi);
  // 40 halvings take the tolerance to size·1e-12: far finer than the 4 decimals the vertices are written with.
  for (let k = 0; k < 40; k++) {
    const mid = 0.5 * (lo + hi);
    const simplified = simplifyPolyline(points, mid);
    if (fits(simplified)) {
      best = simplified;
      hi = mid;
    } else lo = mid;
  }
  return best;
}

/**
 * The `path` value of a definition; a freehand path is simplified to fit (see linkPolyline). A joint path's values are
 * written in degrees, but those `lengths` marks as lengths (a prismatic input; by default none).
 */
export function pathQueryValue(def: PathDefinition, maxLength = MAX_PATH_VALUE_LENGTH, lengths: readonly boolean[] = []): string {
  if (def.mode === 'fk') {
    const n = def.path.from.length;
    return join(['joint', ...[...def.path.from, ...def.path.to].map((t, i) => formatQueryNumber(lengths[i % n] === true ? t : degrees(t)))]);
  }
  const { shape } = def.path;
  if (shape.kind !== 'polyline') return taskValue(def.path);
  const value = (points: readonly Vec2[]): string => taskValue({ ...def.path, shape: { kind: 'polyline', points } });
  const points = linkPolyline(shape.points, (p) => p.length <= MAX_LINK_POINTS && value(p).length <= maxLength);
  return value(points);
}

/** Reads a `path` value for `robot`: every number checked, counts and kinds named in the notice. */
export function parsePathQuery(raw: string, robot: PathRobotSpec): Parsed<PathDefinition> {
  const refused = (): Parsed<PathDefinition> => ({ ok: false, notice: notice('noticePath', { key: PATH_KEY, raw, example: robot.example }) });
  const [shapePart = '', phiPart, ...rest] = raw.trim().split('~');
  if (rest.length > 0) return refused();
  const [kind = '', ...texts] = shapePart.split(NUMBER_SEPARATOR);
  const angles = robot.joints.length;
  // A joint value is an angle in degrees, or a length (a prismatic input) within the positions' range.
  const jointIsAngle = (i: number): boolean => robot.joints[i % angles]?.unit !== 'length';
  const numbers: number[] = [];
  for (const [i, text] of texts.entries()) {
    const angle = kind === 'joint' && jointIsAngle(i);
    const parsed = parseNumber(PATH_KEY, text, angle ? ANGLE_RANGE : POSITION_RANGE, angle ? '°' : '');
    if (!parsed.ok) return parsed;
    numbers.push(parsed.value);
  }
  let phi: [number, number] | undefined;
  if (phiPart !== undefined) {
    const [label, ...ends] = phiPart.split(NUMBER_SEPARATOR);
    if (!robot.orientation || kind === 'joint' || label !== 'phi' || ends.length !== 2) return refused();
    const parsedEnds = ends.map((e) => parseNumber(PATH_KEY, e, PHI_RANGE, '°'));
    for (const p of parsedEnds) if (!p.ok) return p;
    phi = parsedEnds.map((p) => (p.ok ? radians(p.value) : 0)) as [number, number];
  }
  const at = (i: number): number => numbers[i] as number;
  const withPhi = (shape: PathShape): Parsed<PathDefinition> => ({ ok: true, value: { mode: 'ik', path: phi ? { shape, phi } : { shape } } });
  if (kind === 'joint') {
    if (numbers.length !== 2 * angles) return refused();
    const r = numbers.map((v, i) => (jointIsAngle(i) ? radians(v) : v));
    return { ok: true, value: { mode: 'fk', path: { from: r.slice(0, angles), to: r.slice(angles) } } };
  }
  if (kind === 'seg' && numbers.length === 4) return withPhi({ kind: 'segment', from: { x: at(0), y: at(1) }, to: { x: at(2), y: at(3) } });
  if (kind === 'circ' && numbers.length === 5 && (at(4) === 1 || at(4) === -1) && (at(0) !== at(2) || at(1) !== at(3))) {
    return withPhi({ kind: 'circle', centre: { x: at(0), y: at(1) }, start: { x: at(2), y: at(3) }, direction: at(4) === 1 ? 1 : -1 });
  }
  if (kind === 'poly' && numbers.length % 2 === 0 && numbers.length >= 4 && numbers.length <= 2 * MAX_LINK_POINTS) {
    const points = Array.from({ length: numbers.length / 2 }, (_, i) => ({ x: at(2 * i), y: at(2 * i + 1) }));
    return withPhi({ kind: 'polyline', points });
  }
  return refused();
}
