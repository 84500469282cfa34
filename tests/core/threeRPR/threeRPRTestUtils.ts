// Shared helpers for the 3-RPR tests: the reference cases, fast-check arbitraries for designs and poses, and an independent forward solver (a φ scan of circle intersections) written without the core.
import fc from 'fast-check';
import cases from '../../fixtures/3rpr-cases.json';
import { expect } from 'vitest';
import { threeRPRForward, threeRPRJacobians, type ForwardRoot, type Pose, type ThreeRPRGeometry } from '../../../src/core';

export const reference = cases;
export type ForwardCase = (typeof cases.forward)[number];
export type SliceCase = (typeof cases.slices)[number];

/**
 * A double spread evenly over [min, max]. fast-check's doubles are spread over the representable values, so a range
 * holding 0 draws mostly tiny numbers (B1 on A1, legs along the x axis, φ = 0 together: singular postures nine times
 * in ten); the singular cases have tests of their own.
 */
export const between = (min: number, max: number): fc.Arbitrary<number> => fc.integer({ min: 0, max: 2 ** 30 }).map((k) => min + ((max - min) * k) / 2 ** 30);

/** |a − b| modulo 2π. */
export function angleDistance(a: number, b: number): number {
  const d = Math.abs(a - b) % (2 * Math.PI);
  return Math.min(d, 2 * Math.PI - d);
}

/** A design of the lab's scale (bars about 1), sides drawn so they form a triangle that is not needle-thin. */
export const geometryArb: fc.Arbitrary<ThreeRPRGeometry> = fc
  .record({
    A2x: between(0.5, 2),
    A3x: between(-1, 2),
    A3y: between(0.5, 2),
    d1: between(0.2, 1.2),
    d3: between(0.2, 1.2),
    beta: between(0.35, 2.6),
  })
  .map(({ A2x, A3x, A3y, d1, d3, beta }) => ({
    A2x,
    A3x,
    A3y,
    d1,
    d2: Math.sqrt(d1 * d1 + d3 * d3 - 2 * d1 * d3 * Math.cos(beta)),
    d3,
    rmin: 0,
    rmax: 10,
  }));

export const poseArb: fc.Arbitrary<Pose> = fc.record({ x: between(-1, 2), y: between(-1, 2), phi: between(-Math.PI, Math.PI) });

/** The angle at B1 of the platform, by the law of cosines (independent of the core). */
export const betaOf = (g: ThreeRPRGeometry): number => Math.acos((g.d1 * g.d1 + g.d3 * g.d3 - g.d2 * g.d2) / (2 * g.d1 * g.d3));

/** Leg lengths of a pose, written from the conventions (DESIGN.md §1), not from the core. */
export function legsOf(g: ThreeRPRGeometry, p: Pose): [number, number, number] {
  const beta = betaOf(g);
  const b2 = [p.x + g.d1 * Math.cos(p.phi), p.y + g.d1 * Math.sin(p.phi)] as const;
  const b3 = [p.x + g.d3 * Math.cos(p.phi + beta), p.y + g.d3 * Math.sin(p.phi + beta)] as const;
  return [Math.hypot(p.x, p.y), Math.hypot(b2[0] - g.A2x, b2[1]), Math.hypot(b3[0] - g.A3x, b3[1] - g.A3y)];
}

/**
 * Real forward solutions by a method of its own (the reference's method b): for each φ, B1 on the circle |B1| = ρ1 and
 * on the circle |B1 − (A2 − d1·e(φ))| = ρ2 (two branches), and the residual of leg 3, |B3 − A3|² − ρ3², scanned on
 * `samples` values of φ; every sign change is bisected. Misses pairs of roots closer than the scan step (near
 * singularities), so use it on generic cases only.
 */
export function scanForward(g: ThreeRPRGeometry, rho: readonly [number, number, number], samples = 4000): Pose[] {
  const beta = betaOf(g);
  const residual = (phi: number, side: 1 | -1): number => {
    const cx = g.A2x - g.d1 * Math.cos(phi), cy = -g.d1 * Math.sin(phi);
    const d = Math.hypot(cx, cy);
    const a = (rho[0] * rho[0] - rho[1] * rho[1] + d * d) / (2 * d);
    const h2 = rho[0] * rho[0] - a * a;
    if (!(h2 >= 0) || d === 0) return NaN;
    const h = Math.sqrt(h2);
    const x = (a * cx) / d - (side * h * cy) / d, y = (a * cy) / d + (side * h * cx) / d;
    const b3x = x + g.d3 * Math.cos(phi + beta), b3y = y + g.d3 * Math.sin(phi + beta);
    return (b3x - g.A3x) ** 2 + (b3y - g.A3y) ** 2 - rho[2] * rho[2];
  };
  const point = (phi: number, side: 1 | -1): Pose => {
    const cx = g.A2x - g.d1 * Math.cos(phi), cy = -g.d1 * Math.sin(phi);
    const d = Math.hypot(cx, cy);
    const a = (rho[0] * rho[0] - rho[1] * rho[1] + d * d) / (2 * d);
    const h = Math.sqrt(Math.max(0, rho[0] * rho[0] - a * a));
    return { x: (a * cx) / d - (side * h * cy) / d, y: (a * cy) / d + (side * h * cx) / d, phi };
  };
  const found: Pose[] = [];
  /** Bisects a sign change of f on one branch between a and b (f(a) = fa). */
  const bisect = (a: number, b: number, fa: number, f: (phi: number) => number): number => {
    let lo = a, hi = b, flo = fa;
    for (let it = 0; it < 80; it++) {
      const mid = 0.5 * (lo + hi);
      const fm = f(mid);
      if ((fm < 0) === (flo < 0)) {
        lo = mid;
        flo = fm;
      } else hi = mid;
    }
    return 0.5 * (lo + hi);
  };
  for (const side of [1, -1] as const) {
    const f = (phi: number): number => residual(phi, side);
    let prevPhi = -Math.PI, prev = f(prevPhi);
    for (let k = 1; k <= samples; k++) {
      const phi = -Math.PI + (2 * Math.PI * k) / samples;
      const value = f(phi);
      if (Number.isFinite(value) && Number.isFinite(prev)) {
        if ((value < 0) !== (prev < 0)) found.push(point(bisect(prevPhi, phi, prev, f), side));
      } else if (Number.isFinite(value) !== Number.isFinite(prev)) {
        // The two circles stop meeting between the samples: the branch ends at an edge where both branches meet, and a
        // root may lie between the last sample and that edge.
        const inside = Number.isFinite(value) ? phi : prevPhi, fInside = Number.isFinite(value) ? value : prev;
        let a = inside, b = Number.isFinite(value) ? prevPhi : phi;
        for (let it = 0; it < 80; it++) {
          const mid = 0.5 * (a + b);
          if (Number.isFinite(f(mid))) a = mid;
          else b = mid;
        }
        const fEdge = f(a);
        if (Number.isFinite(fEdge) && (fEdge < 0) !== (fInside < 0)) found.push(point(bisect(inside, a, fInside, f), side));
      }
      prevPhi = phi;
      prev = value;
    }
  }
  return found.map((p) => ({ ...p, phi: p.phi > Math.PI ? p.phi - 2 * Math.PI : p.phi }));
}


/** det of the rows (ui, cross(Bi − B1, ui)/L) with unit leg directions ui: the type-2 measure, written from the definition (not the core). */
export function type2Of(g: ThreeRPRGeometry, p: Pose, L = 1): number {
  const beta = betaOf(g);
  const B = [
    [p.x, p.y],
    [p.x + g.d1 * Math.cos(p.phi), p.y + g.d1 * Math.sin(p.phi)],
    [p.x + g.d3 * Math.cos(p.phi + beta), p.y + g.d3 * Math.sin(p.phi + beta)],
  ] as const;
  const A = [[0, 0], [g.A2x, 0], [g.A3x, g.A3y]] as const;
  const rows: number[][] = B.map((b, i) => {
    const a = A[i] as readonly [number, number];
    const ux = b[0] - a[0], uy = b[1] - a[1];
    const n = Math.hypot(ux, uy);
    const rx = b[0] - p.x, ry = b[1] - p.y;
    return [ux / n, uy / n, (rx * uy - ry * ux) / n / L];
  });
  const [r0, r1, r2] = rows as [number[], number[], number[]];
  const [a, b, c] = r0 as [number, number, number];
  const [d, e, f] = r1 as [number, number, number];
  const [gg, h, i] = r2 as [number, number, number];
  return a * (e * i - f * h) - b * (d * i - f * gg) + c * (d * h - e * gg);
}

/**
 * The forward closure of the reference's own elimination (its conventions string): with p2 = d1·e(φ) − A2,
 * p3 = d3·e(φ + β) − A3 and ri = ρi² − ρ1² − |pi|², D = 4·cross(p2, p3), Nx = 2(r2·p3y − p2y·r3), Ny = 2(p2x·r3 − r2·p3x),
 * N(φ) = Nx² + Ny² − ρ1²·D². Written without the core.
 */
export function referenceClosure(g: ThreeRPRGeometry, rho: readonly [number, number, number], phi: number): number {
  const beta = betaOf(g);
  const p2x = g.d1 * Math.cos(phi) - g.A2x, p2y = g.d1 * Math.sin(phi);
  const p3x = g.d3 * Math.cos(phi + beta) - g.A3x, p3y = g.d3 * Math.sin(phi + beta) - g.A3y;
  const r2 = rho[1] * rho[1] - rho[0] * rho[0] - (p2x * p2x + p2y * p2y);
  const r3 = rho[2] * rho[2] - rho[0] * rho[0] - (p3x * p3x + p3y * p3y);
  const D = 4 * (p2x * p3y - p2y * p3x);
  const Nx = 2 * (r2 * p3y - p2y * r3), Ny = 2 * (p2x * r3 - r2 * p3x);
  return Nx * Nx + Ny * Ny - rho[0] * rho[0] * D * D;
}

/**
 * N as the trigonometric polynomial of degree 3 it is, from 7 equally spaced samples (an exact discrete Fourier fit):
 * N, N′, N″ and N‴ at any φ, and max |N| over φ (sampled finely), for residual tests independent of the core's jets.
 */
export function closureSeries(g: ThreeRPRGeometry, rho: readonly [number, number, number]): { at: (phi: number) => [number, number, number, number]; max: number } {
  const m = 7;
  const samples = Array.from({ length: m }, (_, k) => referenceClosure(g, rho, (2 * Math.PI * k) / m));
  const a0 = samples.reduce((s, v) => s + v, 0) / m;
  const a: number[] = [], b: number[] = [];
  for (let h = 1; h <= 3; h++) {
    a.push((2 / m) * samples.reduce((s, v, k) => s + v * Math.cos((2 * Math.PI * h * k) / m), 0));
    b.push((2 / m) * samples.reduce((s, v, k) => s + v * Math.sin((2 * Math.PI * h * k) / m), 0));
  }
  const at = (phi: number): [number, number, number, number] => {
    const out: [number, number, number, number] = [a0, 0, 0, 0];
    for (let h = 1; h <= 3; h++) {
      const c = Math.cos(h * phi), s = Math.sin(h * phi), ah = a[h - 1] as number, bh = b[h - 1] as number;
      out[0] += ah * c + bh * s;
      out[1] += h * (-ah * s + bh * c);
      out[2] += h * h * (-ah * c - bh * s);
      out[3] += h * h * h * (ah * s - bh * c);
    }
    return out;
  };
  let max = 0;
  for (let k = 0; k < 720; k++) max = Math.max(max, Math.abs(at((2 * Math.PI * k) / 720)[0]));
  return { at, max };
}

/**
 * The test's own continuation along a polyline of (ρ1, ρ2): steps halved until the root nearest the last one (in φ
 * and in B1) is at most a fifth as far as any other, recording whether it stayed real and its smallest |type2|.
 */
export function follow(g: ThreeRPRGeometry, rho3: number, path: readonly [number, number][], start: ForwardRoot): { last: ForwardRoot; real: boolean; minType2: number } {
  let [r1, r2] = path[0] as [number, number];
  let last = start, real = true, minType2 = Infinity;
  for (const [e1, e2] of path.slice(1)) {
    const d1 = e1 - r1, d2 = e2 - r2;
    let done = 0, h = 1;
    while (done < 1) {
      const next = Math.min(1, done + h);
      const rho: [number, number, number] = [r1 + next * d1, r2 + next * d2, rho3];
      const distance = (r: ForwardRoot): number => Math.hypot(angleDistance(r.phi.re, last.phi.re), r.phi.im - last.phi.im, r.pose.x - last.pose.x, r.pose.y - last.pose.y);
      const roots = threeRPRForward(g, rho).map((r) => ({ r, d: distance(r) })).sort((a, b) => a.d - b.d);
      const [best, second] = roots as [(typeof roots)[number], (typeof roots)[number]];
      if (best.d > 0.2 * second.d) {
        h /= 2;
        expect(h, 'the step did not get unambiguous').toBeGreaterThan(1e-8);
        continue;
      }
      last = best.r;
      real &&= best.r.real;
      if (best.r.real) minType2 = Math.min(minType2, Math.abs(threeRPRJacobians(g, rho, best.r.pose).type2));
      done = next;
      h = Math.min(1, 2 * h);
    }
    r1 = e1;
    r2 = e2;
  }
  return { last, real, minType2 };
}
