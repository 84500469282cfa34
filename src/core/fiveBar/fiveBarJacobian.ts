// Five-bar velocity Jacobians A·ẋ = B·θ̇ and their normalised singularity measures (DESIGN.md §3).
import { assertFiveBarGeometry, crankCross, fiveBarB1, fiveBarB2, type FiveBarGeometry } from './fiveBar';
import { assertFinite } from '../validate';
import { cross, sub, type Vec2 } from '../vec';

export type Matrix2 = [[number, number], [number, number]];

export type FiveBarJacobians = {
  A: Matrix2;
  B: Matrix2;
  detA: number;
  /** type-2 measure normalised: detA/(L2·L3) = sin of angle between B1P and B2P, in [-1,1] */
  type2: number;
  /** type-1 measures per chain normalised: cross(Bi−Ai, P−Bi)/(L_crank·L_distal) */
  type1: [number, number];
};

/**
 * Differentiating the loop closure |P − Bi|² = Ldistal² gives (P − Bi)·Ṗ = (P − Bi)·Ḃi, and
 * Ḃi = θ̇i·rot90(Bi − Ai), so (P − Bi)·Ḃi = cross(Bi − Ai, P − Bi)·θ̇i. Hence A has rows (P − Bi)ᵀ and
 * B = diag(cross(Bi − Ai, P − Bi)). P should close both loops (a forward or inverse solution); the
 * formulas are evaluated as given otherwise.
 */
export function fiveBarJacobians(g: FiveBarGeometry, theta1: number, theta2: number, p: Vec2): FiveBarJacobians {
  assertFiveBarGeometry(g);
  assertFinite(theta1, 'theta1');
  assertFinite(theta2, 'theta2');
  assertFinite(p.x, 'x');
  assertFinite(p.y, 'y');
  const b1 = fiveBarB1(g, theta1);
  const b2 = fiveBarB2(g, theta2);
  const r1 = sub(p, b1);
  const r2 = sub(p, b2);
  const detA = cross(r1, r2);
  // From the shorter of P − Bi and P − Ai (crankCross): the same cross product, with less cancellation near a fold.
  const b11 = crankCross(b1.x, b1.y, r1.x, r1.y, p.x, p.y);
  const b22 = crankCross(b2.x - g.b, b2.y, r2.x, r2.y, p.x - g.b, p.y);
  return {
    A: [
      [r1.x, r1.y],
      [r2.x, r2.y],
    ],
    B: [
      [b11, 0],
      [0, b22],
    ],
    detA,
    type2: detA / (g.L2 * g.L3),
    type1: [b11 / (g.L1 * g.L2), b22 / (g.L4 * g.L3)],
  };
}
