// What every robot's chains share: the sign that labels a branch, and one RR chain's inverse solution.
import { circleIntersection } from './circleIntersection';
import { angleOf, type Vec2 } from './vec';

/** +1 / −1: the sign of a branch's defining cross product (0 counts as +1). */
export type Sign = 1 | -1;

/**
 * One chain's inverse solution: the angle of the crank from its base `a` (length `crank`) to the elbow,
 * for the working mode w = sign of cross(B − A, P − B). Since cross(B − A, P − B) = −cross(P − A, B − A),
 * w is the opposite side in circleIntersection(A, crank, P, distal).
 */
export function chainAngle(a: Vec2, crank: number, p: Vec2, distal: number, workingMode: Sign): number | null {
  const elbow = circleIntersection(a, crank, p, distal, workingMode === 1 ? -1 : 1);
  return elbow ? angleOf(a, elbow) : null;
}
