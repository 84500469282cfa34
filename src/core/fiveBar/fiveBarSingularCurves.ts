// Five-bar type-2 singular curves: |B1B2| = L2 ± L3 in the (θ1, θ2) square, and B1, P, B2 collinear in XY per working mode.
import { assertFiveBarGeometry, fiveBarA2, type FiveBarGeometry, type WorkingModes } from './fiveBar';
import {
  bisectBoundary,
  fiveBarSingularLoops,
  isFoldSigma,
  loopTheta1,
  loopTheta2,
  sampleLoop,
  unwrapNear,
  type FiveBarSingularLoop,
  type LoopSamples,
  type SingularKind,
} from './fiveBarSingularLoops';
import { signOf, type Vec2 } from '../vec';

export type JointSingularCurve = {
  kind: 'sum' | 'difference';
  /** polyline in the (θ1, θ2) plane, x = θ1, y = θ2, all inside [−π, π]² */
  points: Vec2[];
};

/** polyline in XY */
export type TaskSingularCurve = { kind: 'sum' | 'difference'; points: Vec2[] };

const KINDS: readonly SingularKind[] = ['sum', 'difference'];
const TWO_PI = 2 * Math.PI;

/** Index k of the copy of the square an unwrapped angle lies in: θ − 2πk ∈ (−π, π]. */
const cellOf = (angle: number): number => Math.ceil((angle - Math.PI) / TWO_PI);
const clampToSquare = (angle: number): number => Math.min(Math.PI, Math.max(-Math.PI, angle));

/**
 * Joint-space singular curves: |B1B2| = L2 + L3 ('sum', the distal bars stretched into one line) and
 * |B1B2| = |L2 − L3| ('difference', folded onto each other). When L2 = L3 the difference set degenerates to the
 * (at most two) postures with B1 = B2, where P is undetermined; it is a set of points, not a curve, and is omitted.
 * Lines are cut where they wrap across θ = ±π, with the exact crossing point on both edges of the square.
 */
export function fiveBarJointSingularCurves(g: FiveBarGeometry): JointSingularCurve[] {
  assertFiveBarGeometry(g);
  const curves: JointSingularCurve[] = [];
  for (const { loop, samples } of sampledLoops(g)) {
    for (const points of squarePolylines(g, loop, samples)) curves.push({ kind: loop.kind, points });
  }
  return curves;
}

/** A loop with its samples and (computed on first use) the task-space posture at each sample. */
type SampledLoop = { loop: FiveBarSingularLoop; samples: LoopSamples; postures: (SingularPosture | null)[] | null };

/**
 * One-entry memo of the sampled loops: after a geometry change the views ask for the joint-space curves and four
 * working modes of the same design in a row, and sampling is most of their cost. Results are rebuilt per call
 * from it, so callers never share arrays or points.
 */
let memo: { g: FiveBarGeometry; loops: SampledLoop[] } | null = null;

function sampledLoops(g: FiveBarGeometry): SampledLoop[] {
  const m = memo;
  if (m && m.g.b === g.b && m.g.L1 === g.L1 && m.g.L2 === g.L2 && m.g.L3 === g.L3 && m.g.L4 === g.L4) return m.loops;
  const loops: SampledLoop[] = [];
  for (const kind of KINDS) {
    for (const loop of fiveBarSingularLoops(g, kind)) loops.push({ loop, samples: sampleLoop(g, loop), postures: null });
  }
  memo = { g: { b: g.b, L1: g.L1, L2: g.L2, L3: g.L3, L4: g.L4 }, loops };
  return loops;
}

/** A crossing of one axis's ±π edge inside one sample step. */
type EdgeCrossing = { sigma: number; axis: 0 | 1; up: boolean };

/**
 * Where the unwrapped angle f(σ) leaves its copy of the square through the edge at `value`, between σ = a (inside)
 * and σ = b (beyond). The copy owns its upper edge, θ − 2πk ∈ (−π, π], matching cellOf even when f(a) = value exactly.
 */
function crossingSigma(f: (sigma: number) => number, value: number, up: boolean, a: number, b: number): number {
  return bisectBoundary((s) => (up ? f(s) <= value : f(s) > value), a, b);
}

/** Cuts one sampled loop into polylines inside [−π, π]², following the loop across the torus's seams. */
function squarePolylines(g: FiveBarGeometry, loop: FiveBarSingularLoop, samples: LoopSamples): Vec2[][] {
  const { sigma, theta1, theta2 } = samples;
  const n = sigma.length - 1;
  const lines: Vec2[][] = [];
  let current: Vec2[] = [];
  const cells = [0, 0];
  let firstStartsAtZero = false;
  let allValid = true;
  const flush = (): void => {
    if (current.length >= 2) lines.push(current);
    current = [];
  };
  const point = (t1: number, t2: number): Vec2 => ({
    x: clampToSquare(t1 - TWO_PI * (cells[0] as number)),
    y: clampToSquare(t2 - TWO_PI * (cells[1] as number)),
  });
  for (let k = 0; k <= n; k++) {
    const t1 = theta1[k] as number;
    const t2 = theta2[k] as number;
    if (Number.isNaN(t2)) {
      allValid = false;
      flush();
      continue;
    }
    if (current.length === 0) {
      // A start exactly on an edge (θ1 = −π on a full turn) belongs to the copy the curve moves into.
      const n1 = k < n ? (theta1[k + 1] as number) : t1;
      const n2 = k < n ? (theta2[k + 1] as number) : t2;
      cells[0] = cellOf(t1 + 1e-12 * Math.sign(n1 - t1));
      cells[1] = cellOf(t2 + (Number.isNaN(n2) ? 0 : 1e-12 * Math.sign(n2 - t2)));
      if (k === 0) firstStartsAtZero = true;
      current.push(point(t1, t2));
      continue;
    }
    const target1 = cellOf(t1);
    const target2 = cellOf(t2);
    if (target1 === cells[0] && target2 === cells[1]) {
      // Nearly every step stays in its copy of the square: no closures or arrays for it.
      current.push(point(t1, t2));
      continue;
    }
    const a = sigma[k - 1] as number;
    const b = sigma[k] as number;
    const t2a = theta2[k - 1] as number;
    const theta2Near = (s: number): number => unwrapNear(loopTheta2(g, loop, s), t2a);
    const theta1At = (s: number): number => loopTheta1(loop, s);
    const crossings: EdgeCrossing[] = [];
    const target = [target1, target2];
    for (const axis of [0, 1] as const) {
      const from = cells[axis] as number;
      const to = target[axis] as number;
      if (to === from) continue;
      const edge = Math.PI + TWO_PI * Math.min(from, to);
      const up = to > from;
      crossings.push({ sigma: crossingSigma(axis === 0 ? theta1At : theta2Near, edge, up, a, b), axis, up });
    }
    crossings.sort((p, q) => p.sigma - q.sigma);
    for (const crossing of crossings) {
      const at = point(theta1At(crossing.sigma), theta2Near(crossing.sigma));
      const edge = crossing.up ? Math.PI : -Math.PI;
      current.push(crossing.axis === 0 ? { x: edge, y: at.y } : { x: at.x, y: edge });
      flush();
      cells[crossing.axis] = (cells[crossing.axis] as number) + (crossing.up ? 1 : -1);
      current.push(crossing.axis === 0 ? { x: -edge, y: at.y } : { x: at.x, y: -edge });
    }
    current.push(point(t1, t2));
  }
  flush();
  // A folded loop cut by an edge starts and ends mid-line at σ = 0: join the two ends into one line.
  const first = lines[0];
  const last = lines[lines.length - 1];
  if (loop.shape === 'folded' && allValid && firstStartsAtZero && first && last && lines.length > 1) {
    const end = last[last.length - 1] as Vec2;
    const start = first[0] as Vec2;
    if (Math.abs(end.x - start.x) < 1e-9 && Math.abs(end.y - start.y) < 1e-9) {
      lines[0] = last.concat(first.slice(1));
      lines.pop();
    }
  }
  return lines;
}

/** A point of the task-space singular set and the working modes there. */
type SingularPosture = { p: Vec2; w1: 1 | -1; w2: 1 | -1 };

/**
 * P for a joint-space singular posture: on the line B1B2 at |B1P| = L2, between B1 and B2 for 'sum', beyond B2
 * for 'difference' when L2 > L3 and beyond B1 (on the far side from B2) when L2 < L3. Null where undefined.
 */
function singularPosture(g: FiveBarGeometry, kind: SingularKind, theta1: number, theta2: number): SingularPosture | null {
  if (Number.isNaN(theta2)) return null;
  const b1x = g.L1 * Math.cos(theta1);
  const b1y = g.L1 * Math.sin(theta1);
  const b2x = g.b + g.L4 * Math.cos(theta2);
  const b2y = g.L4 * Math.sin(theta2);
  const dx = b2x - b1x;
  const dy = b2y - b1y;
  const d = Math.hypot(dx, dy);
  if (d === 0) return null;
  const along = (kind === 'difference' && g.L2 < g.L3 ? -g.L2 : g.L2) / d;
  const p = { x: b1x + along * dx, y: b1y + along * dy };
  const a2 = fiveBarA2(g);
  // Working mode i: sign of cross(Bi − Ai, P − Bi).
  const w1 = signOf(b1x * (p.y - b1y) - b1y * (p.x - b1x));
  const w2 = signOf((b2x - a2.x) * (p.y - b2y) - (b2y - a2.y) * (p.x - b2x));
  return { p, w1, w2 };
}

/**
 * Task-space type-2 singular curves for one working mode: P with B1, P, B2 collinear, traced along the
 * joint-space loops and kept where the postures have the requested working modes. Where a chain's working mode
 * changes (that chain stretched or folded, so P is on the workspace boundary) the end point is found by bisection.
 */
export function fiveBarTaskSingularCurves(g: FiveBarGeometry, workingModes: WorkingModes): TaskSingularCurve[] {
  assertFiveBarGeometry(g);
  const curves: TaskSingularCurve[] = [];
  for (const sampled of sampledLoops(g)) {
    for (const points of taskPolylines(g, sampled, workingModes)) curves.push({ kind: sampled.loop.kind, points });
  }
  return curves;
}

/** Postures at samples 0 … n − 1 (sample n is sample 0 again). */
function posturesOf(g: FiveBarGeometry, sampled: SampledLoop): (SingularPosture | null)[] {
  if (sampled.postures) return sampled.postures;
  const { theta1, theta2 } = sampled.samples;
  const postures: (SingularPosture | null)[] = [];
  for (let k = 0; k < theta1.length - 1; k++) {
    postures.push(singularPosture(g, sampled.loop.kind, theta1[k] as number, theta2[k] as number));
  }
  sampled.postures = postures;
  return postures;
}

/**
 * The pieces of one sampled loop in the requested working modes. Chain 2 changes mode only at a fold of the loop
 * (B1, B2 and A2 in line, so P is on the line A2B2 too), and folds are samples: a fold sample belongs to both
 * sides of chain 2 and ends the piece there exactly, since θ2 is only √ε-accurate just off the fold. A change of
 * chain 1 between samples is found by bisection.
 */
function taskPolylines(g: FiveBarGeometry, sampled: SampledLoop, modes: WorkingModes): Vec2[][] {
  const { loop } = sampled;
  const { sigma } = sampled.samples;
  const postures = posturesOf(g, sampled);
  const n = postures.length; // sample n is sample 0 again
  const isFold = (k: number): boolean => isFoldSigma(loop, sigma[k] as number);
  const inMode = postures.map(
    (posture, k) => posture !== null && posture.w1 === modes[0] && (posture.w2 === modes[1] || isFold(k)),
  );
  if (inMode.every(Boolean)) {
    const closed = postures.map((posture) => ({ ...(posture as SingularPosture).p }));
    closed.push({ ...(closed[0] as Vec2) });
    return [closed];
  }
  const postureAt = (s: number): SingularPosture | null => singularPosture(g, loop.kind, loopTheta1(loop, s), loopTheta2(g, loop, s));
  const insideAt = (s: number): boolean => {
    const posture = postureAt(s);
    return posture !== null && posture.w1 === modes[0] && posture.w2 === modes[1];
  };
  /** Where the piece leaves between the inside sample k and the outside sample j (σ of j given unwrapped). */
  const edgePoint = (k: number, j: number, outsideSigma: number): Vec2 | null => {
    const outside = postures[j];
    if (!outside) return null;
    if (isFold(k) && outside.w1 === modes[0]) return null; // chain 2 turns at the fold sample itself
    const inside = sigma[k] as number;
    const boundary = bisectBoundary(insideAt, inside, outsideSigma);
    return boundary === inside ? null : (postureAt(boundary)?.p ?? null);
  };
  // Start just after a change so no piece is cut at the loop's own seam.
  const start = inMode.findIndex((inside, k) => inside && !inMode[(k + n - 1) % n]);
  if (start < 0) return [];
  const lines: Vec2[][] = [];
  let current: Vec2[] = [];
  for (let step = 0; step < n; step++) {
    const k = (start + step) % n;
    if (!inMode[k]) continue;
    const previous = (k + n - 1) % n;
    if (!inMode[previous] || current.length === 0) {
      current = [];
      const entry = edgePoint(k, previous, k === 0 ? (sigma[n - 1] as number) - TWO_PI : (sigma[previous] as number));
      if (entry) current.push(entry);
    }
    current.push({ ...(postures[k] as SingularPosture).p });
    const next = (k + 1) % n;
    if (!inMode[next]) {
      const exit = edgePoint(k, next, sigma[k + 1] as number);
      if (exit) current.push(exit);
      if (current.length >= 2) lines.push(current);
      current = [];
    }
  }
  return lines;
}
