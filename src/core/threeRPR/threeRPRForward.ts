// 3-RPR forward kinematics: the three-legs-to-a-triangle problem (legsTriangleForward.ts) with base A1, A2, A3, legs ρ1, ρ2, ρ3 and the platform B1 B2 B3 — all six roots of the sextic, the real poses of B1.
//
// The kernel eliminates the unknown vertex of its first leg through the circle of that leg, N = X² + Y² − l1²Δ², so a
// first leg of length 0 gives only double real roots, which rounding splits by ~√ε. The longest leg therefore plays
// the kernel's first leg, the triangle relabelled cyclically (so it stays counter-clockwise): with leg 2 first the
// kernel's triangle is B2 B3 B1 and its φ′ = direction of B2→B3 = φ + π − β2; with leg 3 first it is B3 B1 B2 and
// φ′ = direction of B3→B1 = φ + π + β1. The kernel reports B1, and φ′ is shifted back to φ itself (legsTriangleShift).
import { FORWARD_FIELDS, FORWARD_STRIDE, LOOP_TOLERANCE, legsTriangle, legsTriangleInto, legsTriangleRoots, legsTriangleShift, legsTriangleSolve, type ForwardRoot } from '../legsTriangleForward';
import { assertLengths, assertThreeRPRGeometry, threeRPRShape, type ThreeRPRGeometry, type ThreeRPRShape } from './threeRPR';

export { FORWARD_FIELDS, FORWARD_STRIDE };

const problem = legsTriangle;
const shapeOf = threeRPRShape;

/** One-entry cache of the platform's shape: a drag or a grid solves many times with one geometry. */
let cachedFor: { d1: number; d2: number; d3: number } = { d1: NaN, d2: NaN, d3: NaN };
let cachedShape: ThreeRPRShape | null = null;
let shift2 = 0;
let shift3 = 0;

function shapeFor(g: ThreeRPRGeometry): ThreeRPRShape {
  if (!cachedShape || cachedFor.d1 !== g.d1 || cachedFor.d2 !== g.d2 || cachedFor.d3 !== g.d3) {
    cachedShape = shapeOf(g);
    cachedFor = { d1: g.d1, d2: g.d2, d3: g.d3 };
    shift2 = Math.atan2(cachedShape.at2.y, cachedShape.at2.x) - Math.PI;
    shift3 = -Math.atan2(cachedShape.at1.y, cachedShape.at1.x) - Math.PI;
  }
  return cachedShape;
}

/** Writes the kernel's problem for the leg lengths (r1, r2, r3), the longest leg first; the φ shift back to the 3-RPR's φ. */
function setProblem(g: ThreeRPRGeometry, r1: number, r2: number, r3: number): number {
  const shape = shapeFor(g);
  const { A2x, A3x, A3y, d1, d2, d3 } = g;
  problem.tol = LOOP_TOLERANCE * Math.max(1, d1, d2, d3, r1, r2, r3);
  if (r1 >= r2 && r1 >= r3) {
    // Leg 1 first: the triangle B1 B2 B3 itself.
    problem.dx = 0;
    problem.dy = 0;
    problem.ux = A2x;
    problem.uy = 0;
    problem.vx = A3x;
    problem.vy = A3y;
    problem.b1 = r1;
    problem.b2 = r2;
    problem.b3 = r3;
    problem.s = d1;
    problem.t = d3;
    problem.cb = shape.at1.x;
    problem.sb = shape.at1.y;
    problem.r = 0;
    problem.rc = 1;
    problem.rs = 0;
    return 0;
  } else if (r2 >= r3) {
    // Leg 2 first: B2 B3 B1, sides |B2B3| = d2 and |B2B1| = d1 about the angle β2; B1 = B2 + d1·e(φ′ + β2).
    problem.dx = A2x;
    problem.dy = 0;
    problem.ux = A3x - A2x;
    problem.uy = A3y;
    problem.vx = -A2x;
    problem.vy = 0;
    problem.b1 = r2;
    problem.b2 = r3;
    problem.b3 = r1;
    problem.s = d2;
    problem.t = d1;
    problem.cb = shape.at2.x;
    problem.sb = shape.at2.y;
    problem.r = d1;
    problem.rc = shape.at2.x;
    problem.rs = shape.at2.y;
    return shift2;
  } else {
    // Leg 3 first: B3 B1 B2, sides |B3B1| = d3 and |B3B2| = d2 about the angle β3; B1 = B3 + d3·e(φ′).
    problem.dx = A3x;
    problem.dy = A3y;
    problem.ux = -A3x;
    problem.uy = -A3y;
    problem.vx = A2x - A3x;
    problem.vy = -A3y;
    problem.b1 = r3;
    problem.b2 = r1;
    problem.b3 = r2;
    problem.s = d3;
    problem.t = d2;
    problem.cb = shape.at3.x;
    problem.sb = shape.at3.y;
    problem.r = d3;
    problem.rc = 1;
    problem.rs = 0;
    return shift3;
  }
}

/** Solves with the longest leg first and shifts φ back; false when degenerate. */
function solve(g: ThreeRPRGeometry, r1: number, r2: number, r3: number): boolean {
  const shift = setProblem(g, r1, r2, r3);
  if (!legsTriangleSolve()) return false;
  if (shift !== 0) legsTriangleShift(shift);
  return true;
}

/**
 * Raw forward kinematics, allocation-free: the six roots (sorted: real by φ, then complex by Re φ, Im φ) into `out`
 * (length ≥ 36, stride FORWARD_STRIDE, fields FORWARD_FIELDS; x, y are B1) and 6, or 0 when the problem is degenerate
 * (the sextic vanishes identically: a continuum of assemblies; the slice's grid counts 0 there). Inputs are not
 * validated here; threeRPRForward does.
 */
export function threeRPRForwardInto(g: ThreeRPRGeometry, rho1: number, rho2: number, rho3: number, out: Float64Array): number {
  if (!solve(g, rho1, rho2, rho3)) return 0;
  legsTriangleInto(out);
  return 6;
}

/**
 * All six roots of the forward sextic of the 3-RPR, with multiplicity, φ = π included: real assemblies first (sorted
 * by φ), then the complex roots (by Re φ, Im φ). `pose` is B1 and φ; a root is `real` when its pose closes the three
 * legs to 1e-9·max(1, longest side or leg); a complex root's pose holds the real parts of the complex assembly. The
 * stroke is ignored. Six roots always: where the sextic vanishes identically (a continuum of assemblies), six of the
 * continuum's; never NaN.
 * RangeError for a bad geometry (assertThreeRPRGeometry) or a non-finite or negative ρ.
 */
export function threeRPRForward(g: ThreeRPRGeometry, rho: readonly [number, number, number]): ForwardRoot[] {
  assertThreeRPRGeometry(g);
  assertLengths(rho);
  if (!solve(g, rho[0], rho[1], rho[2])) return continuum(g, rho);
  return legsTriangleRoots();
}

/**
 * Six assemblies of a continuum (the sextic vanishes identically: e.g. A1 = A2 = A3 with every leg the platform's
 * circumradius, where it turns freely about that point): at φ spread over the turn, B1 from the two loop differences
 * (2·pi·B1 = ρi² − ρ1² − |pi|², pi = (Bi − B1) − Ai) wherever they are independent, each `real` when it closes the legs.
 */
function continuum(g: ThreeRPRGeometry, rho: readonly [number, number, number]): ForwardRoot[] {
  const { at1 } = threeRPRShape(g);
  const tol = LOOP_TOLERANCE * Math.max(1, g.d1, g.d2, g.d3, rho[0], rho[1], rho[2]);
  const roots: ForwardRoot[] = [];
  for (let k = 0; k < 24 && roots.length < 6; k++) {
    const phi = -Math.PI + ((k * 7) % 24 + 0.5) * (Math.PI / 12);
    const c = Math.cos(phi), s = Math.sin(phi);
    const p2x = g.d1 * c - g.A2x, p2y = g.d1 * s;
    const p3x = g.d3 * (c * at1.x - s * at1.y) - g.A3x, p3y = g.d3 * (s * at1.x + c * at1.y) - g.A3y;
    const r2 = 0.5 * (rho[1] * rho[1] - rho[0] * rho[0] - (p2x * p2x + p2y * p2y));
    const r3 = 0.5 * (rho[2] * rho[2] - rho[0] * rho[0] - (p3x * p3x + p3y * p3y));
    const det = p2x * p3y - p2y * p3x;
    if (!(Math.abs(det) > 1e-9 * (Math.hypot(p2x, p2y) * Math.hypot(p3x, p3y)))) continue;
    const x = (r2 * p3y - p2y * r3) / det, y = (p2x * r3 - r2 * p3x) / det;
    const miss = Math.max(
      Math.abs(Math.hypot(x, y) - rho[0]),
      Math.abs(Math.hypot(x + p2x, y + p2y) - rho[1]),
      Math.abs(Math.hypot(x + p3x, y + p3y) - rho[2]),
    );
    roots.push({ phi: { re: phi, im: 0 }, real: miss <= tol, pose: { x, y, phi } });
  }
  return roots.sort((a, b) => Number(b.real) - Number(a.real) || a.phi.re - b.phi.re);
}
