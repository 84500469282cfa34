// 3RRR velocity Jacobians A·ẋ = B·θ̇ (ẋ = (ẋ, ẏ, φ̇)), their type-1 and type-2 singularity measures, and where lines DA, EB, FC meet (DESIGN.md §3).
//
// Loop i is |Vi − Di|² = bi². Differentiating, with wi = Vi − Di, ri = Vi − G and Ḋi = θ̇i·k × (Di − Oi):
//   wi·(Ġ + φ̇·k × ri) = wi·Ḋi  ⇔  wi.x·ẋ + wi.y·ẏ + cross(ri, wi)·φ̇ = cross(Di − Oi, wi)·θ̇i,
// so row i of A is (wi.x, wi.y, cross(ri, wi)) and B = diag(cross(Di − Oi, wi)) (Gosselin & Angeles 1990 for the
// classification: det B = 0 is a type-1 singularity, a chain stretched or folded; det A = 0 is type 2, the lines
// along the distal bars meet in one point or are parallel, and the platform gains a freedom).
import { assertAngles, assertPose, assertThreeRRRGeometry, platformRadius, threeRRRInternal, type Pose, type ThreeRRRGeometry } from './threeRRR';
import type { Matrix3 } from '../planarJacobian3';
import { cross, sub, type Vec2 } from '../vec';

export type { Matrix3 };

export function det3(m: Matrix3): number {
  const [[a, b, c], [d, e, f], [g, h, i]] = m;
  return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
}

/** The three chains of a posture: base joint O, elbow D and platform vertex V, for chains 1–3. */
function chains(g: ThreeRRRGeometry, theta: readonly [number, number, number], pose: Pose): { O: Vec2; D: Vec2; V: Vec2 }[] {
  const { D, E, F } = threeRRRInternal.elbows(g, theta[0], theta[1], theta[2]);
  const { A, B, C } = threeRRRInternal.vertices(pose.x, pose.y, Math.cos(pose.phi), Math.sin(pose.phi), platformRadius(g));
  return [
    { O: { x: 0, y: 0 }, D, V: A },
    { O: { x: g.Qx, y: 0 }, D: E, V: B },
    { O: { x: g.Rx, y: g.Ry }, D: F, V: C },
  ];
}

/**
 * Jacobians of a posture. `detA` is det A (units length⁴); `type2` is det A over |w1||w2||w3|·r (r = h/√3), the
 * determinant of the rows (ŵi, cross(ri, ŵi)/r): scale-free, 0 at a type-2 singularity, for display. `type1[i]` is
 * cross(Di − Oi, wi)/(ai·|wi|), the sine of the elbow angle: 0 when chain i is stretched or folded.
 */
export function threeRRRJacobians(
  g: ThreeRRRGeometry,
  theta: readonly [number, number, number],
  pose: Pose,
): { A: Matrix3; B: Matrix3; detA: number; type2: number; type1: [number, number, number] } {
  assertThreeRRRGeometry(g);
  assertAngles(theta);
  assertPose(pose);
  const G = { x: pose.x, y: pose.y };
  const rows = chains(g, theta, pose).map(({ O, D, V }) => {
    const w = sub(V, D);
    return { w, row: [w.x, w.y, cross(sub(V, G), w)] as [number, number, number], b: cross(sub(D, O), w) };
  });
  const [c1, c2, c3] = rows as [(typeof rows)[0], (typeof rows)[0], (typeof rows)[0]];
  const A: Matrix3 = [c1.row, c2.row, c3.row];
  const B: Matrix3 = [
    [c1.b, 0, 0],
    [0, c2.b, 0],
    [0, 0, c3.b],
  ];
  const detA = det3(A);
  const norms = Math.hypot(c1.w.x, c1.w.y) * Math.hypot(c2.w.x, c2.w.y) * Math.hypot(c3.w.x, c3.w.y);
  const scale = norms * platformRadius(g);
  const lengths = [g.a1, g.a2, g.a3];
  const type1 = rows.map((c, i) => {
    const n = (lengths[i] as number) * Math.hypot(c.w.x, c.w.y);
    return n > 0 ? c.b / n : 0;
  }) as [number, number, number];
  return { A, B, detA, type2: scale > 0 ? detA / scale : 0, type1 };
}

/**
 * Least-squares meeting point of the lines DA, EB, FC (the point minimising the sum of squared distances to them) and
 * `spread`, the largest distance from it to a line over h: 0 exactly when the three lines are concurrent, which is
 * when det A = 0. When the lines are (nearly) parallel — pairwise sines all below ~1e-6 — `point` is null and `spread`
 * is the largest sine between two of them (0 when exactly parallel: they meet at infinity, also det A = 0).
 */
export function threeRRRLinesMeet(g: ThreeRRRGeometry, theta: readonly [number, number, number], pose: Pose): { point: Vec2 | null; spread: number } {
  assertThreeRRRGeometry(g);
  assertAngles(theta);
  assertPose(pose);
  const lines = chains(g, theta, pose).map(({ D, V }) => {
    const w = sub(V, D);
    const len = Math.hypot(w.x, w.y);
    // A zero-length bar defines no line; give it a zero normal so it carries no weight.
    const n = len > 0 ? { x: -w.y / len, y: w.x / len } : { x: 0, y: 0 };
    return { n, offset: n.x * D.x + n.y * D.y };
  });
  let sxx = 0, sxy = 0, syy = 0, bx = 0, by = 0;
  for (const { n, offset } of lines) {
    sxx += n.x * n.x;
    sxy += n.x * n.y;
    syy += n.y * n.y;
    bx += n.x * offset;
    by += n.y * offset;
  }
  // det = Σ_{i<j} cross(ni, nj)² (Cauchy–Binet): the squared sines between the lines.
  const det = sxx * syy - sxy * sxy;
  if (!(det > 1e-12)) {
    let sine = 0;
    for (const [i, j] of [[0, 1], [0, 2], [1, 2]] as const) sine = Math.max(sine, Math.abs(cross((lines[i] as (typeof lines)[0]).n, (lines[j] as (typeof lines)[0]).n)));
    return { point: null, spread: sine };
  }
  const point = { x: (syy * bx - sxy * by) / det, y: (sxx * by - sxy * bx) / det };
  const miss = Math.max(...lines.map(({ n, offset }) => Math.abs(n.x * point.x + n.y * point.y - offset)));
  return { point, spread: miss / g.h };
}
