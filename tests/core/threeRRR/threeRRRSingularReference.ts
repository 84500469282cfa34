// Independent references for the 3RRR singularity tests: det A and the forward closure written out afresh here (no core solver), fine-grid scans refined by bisection and Newton.
//
// Nothing here calls the core's singular-curve, closure or forward code (only its workspace arcs, for the diameter), so a defect there cannot hide in its own
// reference: the elbows come from the law of cosines, det A from its rows, and the closure f(φ) = X² + Y² − b1²Δ² from
// the two loop differences solved by Cramer, its derivatives in φ from its exact Fourier coefficients (f has degree ≤ 4
// in φ, so 16 samples determine it).
import fixtures from '../../fixtures/singular-cases.json';
import { threeRRRWorkspace, type Sign, type ThreeRRRGeometry, type Vec2 } from '../../../src/core';

export type SingularCase = (typeof fixtures)[number];
export const singularCases: SingularCase[] = fixtures;

const TWO_PI = 2 * Math.PI;
export const DEG = Math.PI / 180;
export const wrap = (a: number): number => a - TWO_PI * Math.round(a / TWO_PI);

/** Vertex offsets V − G of A, B, C at orientation φ (DESIGN.md §1). */
export function vertexOffsets(g: ThreeRRRGeometry, phi: number): Vec2[] {
  const r = g.h / Math.sqrt(3);
  return [phi + (7 * Math.PI) / 6, phi - Math.PI / 6, phi + Math.PI / 2].map((a) => ({ x: r * Math.cos(a), y: r * Math.sin(a) }));
}

export const bases = (g: ThreeRRRGeometry): Vec2[] => [
  { x: 0, y: 0 },
  { x: g.Qx, y: 0 },
  { x: g.Rx, y: g.Ry },
];
const cranks = (g: ThreeRRRGeometry): number[] => [g.a1, g.a2, g.a3];
const distals = (g: ThreeRRRGeometry): number[] => [g.b1, g.b2, g.b3];

/**
 * det A with normalised rows (ŵi, cross(ri, ŵi)/r) at G for the working modes, the elbows by the law of cosines
 * (mode +1: D to the right of O→V, DESIGN.md §1); NaN when a chain cannot reach.
 */
export function referenceDet(g: ThreeRRRGeometry, phi: number, wm: readonly Sign[], x: number, y: number): number {
  const offsets = vertexOffsets(g, phi);
  const r = g.h / Math.sqrt(3);
  const rows: number[][] = [];
  for (let i = 0; i < 3; i++) {
    const o = bases(g)[i] as Vec2, off = offsets[i] as Vec2;
    const a = cranks(g)[i] as number, b = distals(g)[i] as number;
    const vx = x + off.x, vy = y + off.y;
    const d = Math.hypot(vx - o.x, vy - o.y);
    const cosine = (a * a + d * d - b * b) / (2 * a * d);
    if (!(Math.abs(cosine) <= 1)) return NaN;
    // cross(D − O, V − D) > 0 for mode +1 puts D clockwise of the ray O→V.
    const angle = Math.atan2(vy - o.y, vx - o.x) - (wm[i] as number) * Math.acos(cosine);
    const dx = o.x + a * Math.cos(angle), dy = o.y + a * Math.sin(angle);
    const wx = vx - dx, wy = vy - dy, len = Math.hypot(wx, wy);
    rows.push([wx / len, wy / len, (off.x * wy - off.y * wx) / (len * r)]);
  }
  const [p, q, s] = rows as [number[], number[], number[]];
  const [p0, p1, p2] = p as [number, number, number], [q0, q1, q2] = q as [number, number, number], [s0, s1, s2] = s as [number, number, number];
  return p0 * (q1 * s2 - q2 * s1) - p1 * (q0 * s2 - q2 * s0) + p2 * (q0 * s1 - q1 * s0);
}

/** A box holding the constant-orientation workspace: the intersection of the three annuli's outer squares. */
export function workspaceBox(g: ThreeRRRGeometry, phi: number): [number, number, number, number] {
  const offsets = vertexOffsets(g, phi);
  let box: [number, number, number, number] = [-Infinity, -Infinity, Infinity, Infinity];
  for (let i = 0; i < 3; i++) {
    const c = { x: (bases(g)[i] as Vec2).x - (offsets[i] as Vec2).x, y: (bases(g)[i] as Vec2).y - (offsets[i] as Vec2).y };
    const R = (cranks(g)[i] as number) + (distals(g)[i] as number);
    box = [Math.max(box[0], c.x - R), Math.max(box[1], c.y - R), Math.min(box[2], c.x + R), Math.min(box[3], c.y + R)];
  }
  return box;
}

/** The workspace's diameter: the largest extent over 360 directions of its boundary arcs (threeRRRWorkspace), sampled every 0.25°. */
export function workspaceDiameter(g: ThreeRRRGeometry, phi: number): number {
  const points: Vec2[] = [];
  for (const arc of threeRRRWorkspace(g, phi)) {
    const n = Math.max(2, Math.ceil((arc.end - arc.start) / (0.25 * DEG)));
    for (let k = 0; k <= n; k++) {
      const a = arc.start + ((arc.end - arc.start) * k) / n;
      points.push({ x: arc.center.x + arc.radius * Math.cos(a), y: arc.center.y + arc.radius * Math.sin(a) });
    }
  }
  let best = 0;
  for (let k = 0; k < 360; k++) {
    const ux = Math.cos(k * 0.5 * DEG), uy = Math.sin(k * 0.5 * DEG);
    let lo = Infinity, hi = -Infinity;
    for (const p of points) {
      const t = p.x * ux + p.y * uy;
      lo = Math.min(lo, t);
      hi = Math.max(hi, t);
    }
    best = Math.max(best, hi - lo);
  }
  return best;
}

/** Points of det A = 0 where it changes sign along the edges of an n × n grid over the workspace box, bisected to 1e-13. */
export function taskReferencePoints(g: ThreeRRRGeometry, phi: number, wm: readonly Sign[], n: number): Vec2[] {
  const box = workspaceBox(g, phi);
  if (!(box[2] > box[0] && box[3] > box[1])) return [];
  const at = (i: number, j: number): Vec2 => ({ x: box[0] + ((box[2] - box[0]) * i) / n, y: box[1] + ((box[3] - box[1]) * j) / n });
  const values: number[] = [];
  for (let j = 0; j <= n; j++) for (let i = 0; i <= n; i++) values.push(referenceDet(g, phi, wm, at(i, j).x, at(i, j).y));
  const points: Vec2[] = [];
  const bisect = (p: Vec2, fp: number, q: Vec2): void => {
    let a = 0, b = 1, fa = fp;
    for (let it = 0; it < 60 && b - a > 1e-15; it++) {
      const m = (a + b) / 2;
      const fm = referenceDet(g, phi, wm, p.x + m * (q.x - p.x), p.y + m * (q.y - p.y));
      if (Number.isNaN(fm)) return;
      if (fm < 0 === fa < 0) {
        a = m;
        fa = fm;
      } else b = m;
    }
    points.push({ x: p.x + a * (q.x - p.x), y: p.y + a * (q.y - p.y) });
  };
  for (let j = 0; j <= n; j++) {
    for (let i = 0; i <= n; i++) {
      const f = values[j * (n + 1) + i] as number;
      if (Number.isNaN(f)) continue;
      const right = i < n ? (values[j * (n + 1) + i + 1] as number) : NaN;
      const up = j < n ? (values[(j + 1) * (n + 1) + i] as number) : NaN;
      if (!Number.isNaN(right) && right < 0 !== f < 0) bisect(at(i, j), f, at(i + 1, j));
      if (!Number.isNaN(up) && up < 0 !== f < 0) bisect(at(i, j), f, at(i, j + 1));
    }
  }
  return points;
}

/** The closure N(φ) = X² + Y² − b1²Δ² at crank angles θ, from the loop differences solved by Cramer. */
export function referenceClosure(g: ThreeRRRGeometry, t1: number, t2: number, t3: number, phi: number): number {
  const D = { x: g.a1 * Math.cos(t1), y: g.a1 * Math.sin(t1) };
  const E = { x: g.Qx + g.a2 * Math.cos(t2), y: g.a2 * Math.sin(t2) };
  const F = { x: g.Rx + g.a3 * Math.cos(t3), y: g.Ry + g.a3 * Math.sin(t3) };
  // Unknown a = A − D. Loop 2: |a + h·e(φ) − (E − D)|² = b2², loop 3: |a + h·e(φ + π/3) − (F − D)|² = b3², loop 1: |a| = b1.
  const row = (angle: number, P: Vec2, b: number): [number, number, number] => {
    const mx = g.h * Math.cos(angle) - (P.x - D.x), my = g.h * Math.sin(angle) - (P.y - D.y);
    // 2a·m + |m|² = b² − b1².
    return [mx, my, (b * b - g.b1 * g.b1 - mx * mx - my * my) / 2];
  };
  const [p, q, s] = row(phi, E, g.b2);
  const [u, v, w] = row(phi + Math.PI / 3, F, g.b3);
  const det = p * v - q * u;
  const X = s * v - q * w, Y = p * w - s * u;
  return X * X + Y * Y - g.b1 * g.b1 * det * det;
}

/**
 * How far the two loop-difference equations (2a·m + |m|² = b² − b1²) are from dependent at (θ, φ): the 2 × 2 minors of
 * their augmented rows over the longest length's powers. 0 where two distinct assemblies share φ (e.g. a parallelogram
 * DABE with b1 = b2): there f has a double root although no two solutions meet.
 */
export function loopDependence(g: ThreeRRRGeometry, t1: number, t2: number, t3: number, phi: number): number {
  const D = { x: g.a1 * Math.cos(t1), y: g.a1 * Math.sin(t1) };
  const E = { x: g.Qx + g.a2 * Math.cos(t2), y: g.a2 * Math.sin(t2) };
  const F = { x: g.Rx + g.a3 * Math.cos(t3), y: g.Ry + g.a3 * Math.sin(t3) };
  const row = (angle: number, P: Vec2, b: number): number[] => {
    const mx = g.h * Math.cos(angle) - (P.x - D.x), my = g.h * Math.sin(angle) - (P.y - D.y);
    return [2 * mx, 2 * my, b * b - g.b1 * g.b1 - mx * mx - my * my];
  };
  const [p, q, s] = row(phi, E, g.b2) as [number, number, number];
  const [u, v, w] = row(phi + Math.PI / 3, F, g.b3) as [number, number, number];
  const L = Math.max(g.h, g.a1, g.b1, g.a2, g.b2, g.a3, g.b3);
  return Math.hypot(p * v - q * u, (p * w - s * u) / L, (q * w - s * v) / L) / (L * L);
}

/** Fourier coefficients [c0, a1, b1, …, a4, b4] of φ ↦ N(φ) (degree ≤ 4), exact from 16 samples. */
export function closureCoefficients(g: ThreeRRRGeometry, t1: number, t2: number, t3: number): number[] {
  const m = 16;
  const samples = Array.from({ length: m }, (_, k) => referenceClosure(g, t1, t2, t3, (TWO_PI * k) / m));
  const coefficients = [samples.reduce((a, b) => a + b, 0) / m];
  for (let k = 1; k <= 4; k++) {
    let a = 0, b = 0;
    samples.forEach((f, j) => {
      a += f * Math.cos((TWO_PI * k * j) / m);
      b += f * Math.sin((TWO_PI * k * j) / m);
    });
    coefficients.push((2 * a) / m, (2 * b) / m);
  }
  return coefficients;
}

/** The p-th φ-derivative of the trigonometric polynomial with these coefficients at φ. */
export function trigDerivative(c: readonly number[], phi: number, p: number): number {
  let sum = p === 0 ? (c[0] as number) : 0;
  for (let k = 1; 2 * k < c.length; k++) {
    const a = c[2 * k - 1] as number, b = c[2 * k] as number;
    // d^p/dφ^p cos kφ = k^p cos(kφ + pπ/2), likewise sin.
    const shift = phi * k + (p * Math.PI) / 2;
    sum += k ** p * (a * Math.cos(shift) + b * Math.sin(shift));
  }
  return sum;
}

/** cos kφ_j and sin kφ_j (k = 1…4) on m equally spaced φ_j, so grid evaluations of a closure are multiply-adds. */
const tables = new Map<number, Float64Array>();
function trigTable(m: number): Float64Array {
  let t = tables.get(m);
  if (!t) {
    t = new Float64Array(8 * m);
    for (let j = 0; j < m; j++) {
      for (let k = 1; k <= 4; k++) {
        t[8 * j + 2 * k - 2] = Math.cos((k * TWO_PI * j) / m);
        t[8 * j + 2 * k - 1] = Math.sin((k * TWO_PI * j) / m);
      }
    }
    tables.set(m, t);
  }
  return t;
}

/** The closure with these coefficients at φ_j = 2πj/m, for j = 0…m − 1. */
function onGrid(c: readonly number[], m: number): Float64Array {
  const t = trigTable(m);
  const out = new Float64Array(m);
  const c0 = c[0] as number;
  for (let j = 0; j < m; j++) {
    let sum = c0;
    for (let q = 0; q < 8; q++) sum += (c[q + 1] as number) * (t[8 * j + q] as number);
    out[j] = sum;
  }
  return out;
}

/** max over φ of |N|, sampled every 0.1° (the invariants' scale; a sample maximum is at most the true one). */
export function closureMax(c: readonly number[]): number {
  let best = 0;
  for (const v of onGrid(c, 3600)) best = Math.max(best, Math.abs(v));
  return best;
}

/**
 * The double root φ of the closure at θ: the critical point of f found by Newton on f′ from every local minimum of |f|
 * on a 0.1° grid, the one with the smallest |f| and |f′| (relative to max |f|).
 */
export function doubleRootResidual(g: ThreeRRRGeometry, t1: number, t2: number, t3: number): { phi: number; f: number; fp: number; fpp: number } {
  const c = closureCoefficients(g, t1, t2, t3);
  const n = 3600;
  const values = onGrid(c, n).map(Math.abs);
  const M = values.reduce((a, b) => Math.max(a, b), 0);
  let best = { phi: NaN, f: Infinity, fp: Infinity, fpp: Infinity };
  for (let k = 0; k < n; k++) {
    const v = values[k] as number;
    if (!(v <= (values[(k + n - 1) % n] as number) && v <= (values[(k + 1) % n] as number))) continue;
    let phi = (k * TWO_PI) / n;
    for (let it = 0; it < 30; it++) {
      const step = trigDerivative(c, phi, 1) / trigDerivative(c, phi, 2);
      if (!Number.isFinite(step) || Math.abs(step) > 0.05) break;
      phi -= step;
      if (Math.abs(step) < 1e-15) break;
    }
    const r = { phi: wrap(phi), f: Math.abs(trigDerivative(c, phi, 0)) / M, fp: Math.abs(trigDerivative(c, phi, 1)) / M, fpp: Math.abs(trigDerivative(c, phi, 2)) / M };
    if (Math.max(r.f, r.fp) < Math.max(best.f, best.fp)) best = r;
  }
  return best;
}

/** Real roots of the closure counted by sign changes of f on m equally spaced φ (exact except within ~2π/m of a double root). */
export function referenceRealCount(g: ThreeRRRGeometry, t1: number, t2: number, t3: number, m = 720): number {
  const values = onGrid(closureCoefficients(g, t1, t2, t3), m);
  let count = 0;
  for (let j = 0; j < m; j++) if ((values[j] as number) < 0 !== (values[(j + 1) % m] as number) < 0) count++;
  return count;
}

/**
 * Points (θ1, θ2) of the joint-space singular curves where the real count changes along the edges of an n × n grid
 * over the square, bisected on the count to ~1e-7 rad and then refined by Newton on f = ∂f/∂φ = 0 along the edge.
 */
export function jointReferencePoints(g: ThreeRRRGeometry, t3: number, n: number): { theta1: number; theta2: number; phi: number }[] {
  const at = (i: number): number => -Math.PI + (TWO_PI * (i + 0.5)) / n;
  const counts: number[] = [];
  for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) counts.push(referenceRealCount(g, at(i), at(j), t3));
  const points: { theta1: number; theta2: number; phi: number }[] = [];
  const refine = (x0: number, y0: number, dx: number, dy: number, c0: number): void => {
    let a = 0, b = 1;
    for (let it = 0; it < 24; it++) {
      const m = (a + b) / 2;
      if (referenceRealCount(g, x0 + m * dx, y0 + m * dy, t3) === c0) a = m;
      else b = m;
    }
    // Newton on (f, f′) in (s, φ) along the edge, from the bisected point and the nearest double root there.
    let s = (a + b) / 2;
    let phi = doubleRootResidual(g, x0 + s * dx, y0 + s * dy, t3).phi;
    for (let it = 0; it < 20; it++) {
      const c = closureCoefficients(g, x0 + s * dx, y0 + s * dy, t3);
      const e = 1e-7;
      const cs = closureCoefficients(g, x0 + (s + e) * dx, y0 + (s + e) * dy, t3);
      const f = trigDerivative(c, phi, 0), fp = trigDerivative(c, phi, 1), fpp = trigDerivative(c, phi, 2);
      const fs = (trigDerivative(cs, phi, 0) - f) / e, fps = (trigDerivative(cs, phi, 1) - fp) / e;
      const det = fs * fpp - fp * fps;
      const ds = -(fpp * f - fp * fp) / det, dphi = -(fs * fp - fps * f) / det;
      if (!Number.isFinite(ds + dphi) || Math.abs(ds) > 0.5) return;
      s += ds;
      phi += dphi;
      if (Math.abs(ds) + Math.abs(dphi) < 1e-13) break;
    }
    const r = doubleRootResidual(g, x0 + s * dx, y0 + s * dy, t3);
    // Where the two loop-difference equations are (nearly) dependent, two distinct assemblies share φ: f vanishes to
    // second order there in every direction, so |f|, |f′| ≤ 1e-9 holds in a whole neighbourhood, the sign-change count
    // flickers, and Newton stops anywhere near. No two solutions meet there (the forward solver's real count does not
    // change); such points are no reference for the singular curves.
    if (r.f <= 1e-9 && r.fp <= 1e-9 && Math.abs(s - (a + b) / 2) < 0.5 && loopDependence(g, x0 + s * dx, y0 + s * dy, t3, r.phi) > 1e-3) {
      points.push({ theta1: wrap(x0 + s * dx), theta2: wrap(y0 + s * dy), phi: r.phi });
    }
  };
  const w = TWO_PI / n;
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      const c = counts[j * n + i] as number;
      if (counts[j * n + ((i + 1) % n)] !== c) refine(at(i), at(j), w, 0, c);
      if (counts[((j + 1) % n) * n + i] !== c) refine(at(i), at(j), 0, w, c);
    }
  }
  return points;
}

/** Distance from p to the polyline (segments), and to its nearest vertex. */
export function polylineDistance(p: Vec2, lines: readonly (readonly Vec2[])[], metric: (dx: number, dy: number) => [number, number] = (dx, dy) => [dx, dy]): { segment: number; vertex: number } {
  let segment = Infinity, vertex = Infinity;
  for (const line of lines) {
    for (let k = 0; k < line.length; k++) {
      const a = line[k] as Vec2;
      const [px, py] = metric(p.x - a.x, p.y - a.y);
      vertex = Math.min(vertex, Math.hypot(px, py));
      const b = line[k + 1];
      if (!b) continue;
      const sx = b.x - a.x, sy = b.y - a.y;
      const s2 = sx * sx + sy * sy;
      const tau = s2 > 0 ? Math.min(1, Math.max(0, (px * sx + py * sy) / s2)) : 0;
      segment = Math.min(segment, Math.hypot(px - tau * sx, py - tau * sy));
    }
  }
  return { segment, vertex };
}

/** Joint polylines as Vec2 lines (x = θ1, y = θ2), and a metric that folds differences into (−π, π]. */
export const jointLines = (curves: readonly (readonly [number, number])[][]): Vec2[][] => curves.map((c) => c.map(([x, y]) => ({ x, y })));
export const wrappedMetric = (dx: number, dy: number): [number, number] => [wrap(dx), wrap(dy)];
