// Shared helpers for the condition-number tests: the reference cases, exact-oracle matrices built from postures, and an independent double-precision Jacobian.
import fixtures from '../fixtures/condition-cases.json';
import {
  arcsBounds,
  threeRRRInverseBranch,
  threeRRRPlatform,
  threeRRRWorkspace,
  type FiveBarGeometry,
  type Pose,
  type ThreeRRRAngles,
  type ThreeRRRGeometry,
  type ThreeRRRWorkingModes,
  type Vec2,
} from '../../src/core';
import { adjugate, dyadic, exactKappa2, exactKappa3, matMul, mul, sub, type Dyadic, type DyadicMatrix } from './exactConditionNumber';

export const fiveBarCases = fixtures.fiveBar.map((c) => ({
  g: c.geometry,
  t1: c.theta[0] as number,
  t2: c.theta[1] as number,
  p: { x: c.P[0] as number, y: c.P[1] as number },
  kappa: c.kappa,
}));

export const threeRRRCases = fixtures.threeRRR.map((c) => ({
  g: c.geometry,
  theta: [c.theta[0], c.theta[1], c.theta[2]] as ThreeRRRAngles,
  pose: { x: c.pose[0] as number, y: c.pose[1] as number, phi: c.pose[2] as number },
  length: c.length,
  kappa: c.kappa,
}));

const cross = (ax: Dyadic, ay: Dyadic, bx: Dyadic, by: Dyadic): Dyadic => sub(mul(ax, by), mul(ay, bx));
const diag = (d: readonly Dyadic[]): DyadicMatrix => d.map((v, i) => d.map((_, j) => (i === j ? v : { n: 0n, e: 0 })));

/** Elbows of the five-bar from the angles, in double as the model defines them (B1 = L1·e(θ1), B2 = (b, 0) + L4·e(θ2)). */
export const fiveBarElbows = (g: FiveBarGeometry, t1: number, t2: number): [Vec2, Vec2] => [
  { x: g.L1 * Math.cos(t1), y: g.L1 * Math.sin(t1) },
  { x: g.b + g.L4 * Math.cos(t2), y: g.L4 * Math.sin(t2) },
];

/** Exact κ of J = A⁻¹B for the five-bar posture, from the doubles B1, B2, P (oracle; no core code). */
export function fiveBarExactKappa(g: FiveBarGeometry, t1: number, t2: number, p: Vec2): number {
  const [b1, b2] = fiveBarElbows(g, t1, t2);
  const P = [dyadic(p.x), dyadic(p.y)] as const;
  const r1 = [sub(P[0], dyadic(b1.x)), sub(P[1], dyadic(b1.y))] as const;
  const r2 = [sub(P[0], dyadic(b2.x)), sub(P[1], dyadic(b2.y))] as const;
  const c1 = [dyadic(b1.x), dyadic(b1.y)] as const;
  const c2 = [sub(dyadic(b2.x), dyadic(g.b)), dyadic(b2.y)] as const;
  const A: DyadicMatrix = [
    [r1[0], r1[1]],
    [r2[0], r2[1]],
  ];
  const B = diag([cross(c1[0], c1[1], r1[0], r1[1]), cross(c2[0], c2[1], r2[0], r2[1])]);
  return exactKappa2(matMul(adjugate(A), B));
}

/** Platform vertices by the definition (DESIGN.md §1), with the angles added directly (not the core's rotations). */
export function platformVertices(g: ThreeRRRGeometry, pose: Pose): [Vec2, Vec2, Vec2] {
  const r = g.h / Math.sqrt(3);
  return [(7 * Math.PI) / 6, -Math.PI / 6, Math.PI / 2].map((offset) => ({
    x: pose.x + r * Math.cos(pose.phi + offset),
    y: pose.y + r * Math.sin(pose.phi + offset),
  })) as [Vec2, Vec2, Vec2];
}

export const threeRRRBases = (g: ThreeRRRGeometry): [Vec2, Vec2, Vec2] => [
  { x: 0, y: 0 },
  { x: g.Qx, y: 0 },
  { x: g.Rx, y: g.Ry },
];

export function threeRRRElbowsOf(g: ThreeRRRGeometry, theta: ThreeRRRAngles): [Vec2, Vec2, Vec2] {
  const lengths = [g.a1, g.a2, g.a3];
  return threeRRRBases(g).map((o, i) => ({
    x: o.x + (lengths[i] as number) * Math.cos(theta[i] as number),
    y: o.y + (lengths[i] as number) * Math.sin(theta[i] as number),
  })) as [Vec2, Vec2, Vec2];
}

/** Exact κ of diag(1, 1, L)·A⁻¹B for the 3RRR posture (oracle), or null when the oracle cannot separate the roots. */
export function threeRRRExactKappa(g: ThreeRRRGeometry, theta: ThreeRRRAngles, pose: Pose, length = g.h / Math.sqrt(3)): number | null {
  const vertices = platformVertices(g, pose);
  const elbows = threeRRRElbowsOf(g, theta);
  const bases = threeRRRBases(g);
  const G = [dyadic(pose.x), dyadic(pose.y)] as const;
  const rows: DyadicMatrix = [];
  const bs: Dyadic[] = [];
  for (let i = 0; i < 3; i++) {
    const v = vertices[i] as Vec2, d = elbows[i] as Vec2, o = bases[i] as Vec2;
    const w = [sub(dyadic(v.x), dyadic(d.x)), sub(dyadic(v.y), dyadic(d.y))] as const;
    const rho = [sub(dyadic(v.x), G[0]), sub(dyadic(v.y), G[1])] as const;
    const u = [sub(dyadic(d.x), dyadic(o.x)), sub(dyadic(d.y), dyadic(o.y))] as const;
    rows.push([w[0], w[1], cross(rho[0], rho[1], w[0], w[1])]);
    bs.push(cross(u[0], u[1], w[0], w[1]));
  }
  const scale = diag([dyadic(1), dyadic(1), dyadic(length)]);
  return exactKappa3(matMul(matMul(scale, adjugate(rows)), diag(bs)));
}

/** J = A⁻¹B of the five-bar in plain double by explicit inversion (independent of the core's formulas). */
export function fiveBarJacobianDouble(g: FiveBarGeometry, t1: number, t2: number, p: Vec2): [[number, number], [number, number]] {
  const [b1, b2] = fiveBarElbows(g, t1, t2);
  const r1 = { x: p.x - b1.x, y: p.y - b1.y };
  const r2 = { x: p.x - b2.x, y: p.y - b2.y };
  const d = r1.x * r2.y - r1.y * r2.x;
  const b11 = b1.x * r1.y - b1.y * r1.x;
  const b22 = (b2.x - g.b) * r2.y - b2.y * r2.x;
  return [
    [(r2.y / d) * b11, (-r1.y / d) * b22],
    [(-r2.x / d) * b11, (r1.x / d) * b22],
  ];
}

/** 3×3 inverse by Gaussian elimination with partial pivoting (double). */
function inverse3(a: number[][]): number[][] {
  const m = a.map((row, i) => [...row, ...[0, 1, 2].map((j) => (i === j ? 1 : 0))]);
  for (let c = 0; c < 3; c++) {
    let pivot = c;
    for (let r = c + 1; r < 3; r++) if (Math.abs(m[r]?.[c] ?? 0) > Math.abs(m[pivot]?.[c] ?? 0)) pivot = r;
    [m[c], m[pivot]] = [m[pivot] as number[], m[c] as number[]];
    const row = m[c] as number[];
    const p = row[c] as number;
    for (let k = 0; k < 6; k++) row[k] = (row[k] as number) / p;
    for (let r = 0; r < 3; r++) {
      if (r === c) continue;
      const other = m[r] as number[];
      const f = other[c] as number;
      for (let k = 0; k < 6; k++) other[k] = (other[k] as number) - f * (row[k] as number);
    }
  }
  return m.map((row) => row.slice(3));
}

/** A and the diagonal of B of the 3RRR in plain double, from the definition (rows (wi, cross(ρi, wi)), bi = cross(Di − Oi, wi)). */
export function threeRRRMatricesDouble(g: ThreeRRRGeometry, theta: ThreeRRRAngles, pose: Pose): { A: number[][]; b: number[]; detA: number } {
  const vertices = platformVertices(g, pose);
  const elbows = threeRRRElbowsOf(g, theta);
  const bases = threeRRRBases(g);
  const A: number[][] = [];
  const b: number[] = [];
  for (let i = 0; i < 3; i++) {
    const v = vertices[i] as Vec2, d = elbows[i] as Vec2, o = bases[i] as Vec2;
    const w = { x: v.x - d.x, y: v.y - d.y };
    const rho = { x: v.x - pose.x, y: v.y - pose.y };
    A.push([w.x, w.y, rho.x * w.y - rho.y * w.x]);
    b.push((d.x - o.x) * w.y - (d.y - o.y) * w.x);
  }
  const [r0, r1, r2] = A as [number[], number[], number[]];
  const e = (r: number[], k: number): number => r[k] as number;
  const detA =
    e(r0, 0) * (e(r1, 1) * e(r2, 2) - e(r1, 2) * e(r2, 1)) -
    e(r0, 1) * (e(r1, 0) * e(r2, 2) - e(r1, 2) * e(r2, 0)) +
    e(r0, 2) * (e(r1, 0) * e(r2, 1) - e(r1, 1) * e(r2, 0));
  return { A, b, detA };
}

/** J = A⁻¹B of the 3RRR (unscaled) in plain double by explicit inversion. */
export function threeRRRJacobianDouble(g: ThreeRRRGeometry, theta: ThreeRRRAngles, pose: Pose): number[][] {
  const { A, b } = threeRRRMatricesDouble(g, theta, pose);
  return inverse3(A).map((row) => row.map((v, j) => v * (b[j] as number)));
}

/**
 * Extremes of |J_t·θ̇| over unit θ̇ for a 2×n matrix `rows` (rows[0] = x, rows[1] = y) by brute force: they equal the
 * extremes of |J_tᵀ·u| over unit u in the plane (the same σ1, σ2), found by sampling u densely and refining each
 * extreme by golden-section search. Returns the largest and smallest gains and the direction u of the largest.
 */
export function sampledGains(rows: readonly (readonly number[])[]): { max: number; min: number; angleOfMax: number } {
  const n = (rows[0] ?? []).length;
  const gain = (a: number): number => {
    const ux = Math.cos(a), uy = Math.sin(a);
    let s = 0;
    for (let j = 0; j < n; j++) {
      const v = ux * (rows[0]?.[j] ?? 0) + uy * (rows[1]?.[j] ?? 0);
      s += v * v;
    }
    return Math.sqrt(s);
  };
  const steps = 720;
  const step = Math.PI / steps;
  let best = 0, worst = 0;
  for (let k = 1; k < steps; k++) {
    if (gain(k * step) > gain(best * step)) best = k;
    if (gain(k * step) < gain(worst * step)) worst = k;
  }
  const refine = (center: number, sign: 1 | -1): number => {
    const ratio = (Math.sqrt(5) - 1) / 2;
    let lo = center - step, hi = center + step;
    for (let k = 0; k < 80; k++) {
      const a = hi - ratio * (hi - lo), b = lo + ratio * (hi - lo);
      if (sign * gain(a) > sign * gain(b)) hi = b;
      else lo = a;
    }
    return (lo + hi) / 2;
  };
  const angleOfMax = refine(best * step, 1);
  return { max: gain(angleOfMax), min: gain(refine(worst * step, -1)), angleOfMax };
}

/** Points of the type-2 locus at the φ and working modes of each reference case: sign changes of det A on a grid, bisected. */
export function typeTwoPoints(g: ThreeRRRGeometry, phi: number, modes: ThreeRRRWorkingModes): { pose: Pose; theta: ThreeRRRAngles }[] {
  const bounds = arcsBounds(threeRRRWorkspace(g, phi));
  if (!bounds) return [];
  const n = 40;
  const at = (x: number, y: number): { pose: Pose; theta: ThreeRRRAngles; det: number } | null => {
    const pose = { x, y, phi };
    const theta = threeRRRInverseBranch(g, pose, modes);
    return theta ? { pose, theta, det: threeRRRMatricesDouble(g, theta, pose).detA } : null;
  };
  const found: { pose: Pose; theta: ThreeRRRAngles }[] = [];
  for (let j = 0; j < n; j++) {
    const y = bounds.yMin + ((j + 0.5) * (bounds.yMax - bounds.yMin)) / n;
    for (let i = 0; i + 1 < n; i++) {
      let x0 = bounds.xMin + ((i + 0.5) * (bounds.xMax - bounds.xMin)) / n;
      let x1 = x0 + (bounds.xMax - bounds.xMin) / n;
      let a = at(x0, y);
      const b = at(x1, y);
      if (!a || !b || Math.sign(a.det) === Math.sign(b.det)) continue;
      let ok = true;
      for (let k = 0; k < 80 && x1 - x0 > 0; k++) {
        const xm = 0.5 * (x0 + x1);
        if (xm === x0 || xm === x1) break;
        const m = at(xm, y);
        if (!m) {
          ok = false;
          break;
        }
        if (Math.sign(m.det) === Math.sign(a.det)) {
          x0 = xm;
          a = m;
        } else x1 = xm;
      }
      if (ok) found.push({ pose: a.pose, theta: a.theta });
    }
  }
  return found;
}

/** A posture with chain 1 (and optionally chain 2) exactly stretched: φ = 0 and y = r/2 put A (and B) on the x axis, θ = 0 puts D (E) there too. */
export function stretchedPosture(twoChains: boolean): { g: ThreeRRRGeometry; theta: ThreeRRRAngles; pose: Pose } {
  const probe = { Qx: 1.2, Rx: 0.55, Ry: 1.1, h: 0.3, a1: 0.25, b1: 1, a2: 0.3, b2: 1, a3: 0.45, b3: 1 };
  const r = probe.h / Math.sqrt(3);
  const pose = { x: 0.6, y: r / 2, phi: 0 };
  const { A, B, C } = threeRRRPlatform(probe, pose);
  const theta: ThreeRRRAngles = [0, twoChains ? 0 : 2.2, -1.9];
  const bases = threeRRRBases(probe);
  const lengths = [probe.a1, probe.a2, probe.a3];
  const bars = [A, B, C].map((v, i) => {
    const o = bases[i] as Vec2;
    const t = theta[i] as number;
    const d = { x: o.x + (lengths[i] as number) * Math.cos(t), y: o.y + (lengths[i] as number) * Math.sin(t) };
    return Math.hypot(v.x - d.x, v.y - d.y);
  });
  return { g: { ...probe, b1: bars[0] as number, b2: bars[1] as number, b3: bars[2] as number }, theta, pose };
}

/** Distance between two axis directions (angles modulo π). */
export const axisDistance = (a: number, b: number): number => {
  const d = Math.abs(a - b) % Math.PI;
  return Math.min(d, Math.PI - d);
};

export const relativeError = (actual: number, expected: number): number => Math.abs(actual - expected) / Math.abs(expected);
