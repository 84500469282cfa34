// One RR chain's inverse solution (a crank from its base joint and a distal bar to a point): the crank angle of a working mode, shared by every robot built of such chains (the five-bar's two, the 3RRR's three).
import { circleIntersection } from './circleIntersection';
import { angleOf, type Sign, type Vec2 } from './vec';

/**
 * One chain's inverse solution: the angle of the crank from its base `a` (length `crank`) to the elbow,
 * for the working mode w = sign of cross(B − A, P − B). Since cross(B − A, P − B) = −cross(P − A, B − A),
 * w is the opposite side in circleIntersection(A, crank, P, distal).
 */
export function chainAngle(a: Vec2, crank: number, p: Vec2, distal: number, workingMode: Sign): number | null {
  const elbow = circleIntersection(a, crank, p, distal, workingMode === 1 ? -1 : 1);
  return elbow ? angleOf(a, elbow) : null;
}
