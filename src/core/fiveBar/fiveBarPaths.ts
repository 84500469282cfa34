// Five-bar path tracking (issue 13 §2): inverse mode keeps the working modes and forward mode the assembly mode, the branch rules of a drag (FiveBarModel).
//
// Both labels change only where the tracked solution meets another: a working mode where chain i is stretched or
// folded (the edge of its reach), the assembly mode where B1, P, B2 line up (the loop is about to open). Holding the
// label is therefore the continuous branch, and the posture at any s is solved directly, with no stepping.
import {
  assertFiveBarGeometry,
  fiveBarA1,
  fiveBarA2,
  fiveBarAssemblyMode,
  fiveBarForwardBranch,
  fiveBarWorkingModes,
  type FiveBarGeometry,
  type WorkingModes,
} from './fiveBar';
import { chainAngle, type Sign } from '../chains';
import { fiveBarConditionNumber } from './fiveBarConditioning';
import { fiveBarJacobians } from './fiveBarJacobian';
import { jointPathFunction, pathParameters, taskPathFunction, type JointPath, type PathFunction, type TaskPath } from '../paths';
import { trackedPath, type PathMeasures, type PathSample, type PathSolver, type TrackedPath } from '../pathTracking';
import { assertFinite } from '../validate';
import { wrapAngle, type Vec2 } from '../vec';

function measures(g: FiveBarGeometry, theta1: number, theta2: number, p: Vec2): PathMeasures {
  const { type1, type2 } = fiveBarJacobians(g, theta1, theta2, p);
  return { type1, type2, inverseKappa: 1 / fiveBarConditionNumber(g, theta1, theta2, p) };
}

function assertSign(value: number, field: string): void {
  if (value !== 1 && value !== -1) throw new RangeError(`${field} must be +1 or -1 (got ${String(value)})`);
}

/** Inverse mode: P = path(s) (x, y), both chains in `workingModes`; a chain out of reach keeps its last angle. */
export function fiveBarInverseSolver(g: FiveBarGeometry, path: PathFunction, workingModes: WorkingModes): PathSolver {
  assertFiveBarGeometry(g);
  assertSign(workingModes[0], 'workingModes[0]');
  assertSign(workingModes[1], 'workingModes[1]');
  const a1 = fiveBarA1(), a2 = fiveBarA2(g);
  return (s, from) => {
    const [x = 0, y = 0] = path(s);
    assertFinite(x, 'x');
    assertFinite(y, 'y');
    const p = { x, y };
    const t1 = chainAngle(a1, g.L1, p, g.L2, workingModes[0]);
    const t2 = chainAngle(a2, g.L4, p, g.L3, workingModes[1]);
    const reachable = t1 !== null && t2 !== null;
    const theta = [t1 ?? from?.theta[0] ?? 0, t2 ?? from?.theta[1] ?? 0] as const;
    return {
      s,
      pose: p,
      theta,
      reachable,
      assemblyMode: reachable ? fiveBarAssemblyMode(g, theta[0], theta[1], p) : null,
      workingModes,
      phiIm: 0,
      measures: reachable ? measures(g, theta[0], theta[1], p) : null,
    };
  };
}

/** Forward mode: (θ1, θ2) = path(s), P in `assemblyMode`; where the loop is open P stays where it last closed. */
export function fiveBarForwardSolver(g: FiveBarGeometry, path: PathFunction, assemblyMode: Sign): PathSolver {
  assertFiveBarGeometry(g);
  assertSign(assemblyMode, 'assemblyMode');
  return (s, from) => {
    const [a = 0, b = 0] = path(s);
    assertFinite(a, 'theta1');
    assertFinite(b, 'theta2');
    const theta = [wrapAngle(a), wrapAngle(b)] as const;
    const p = fiveBarForwardBranch(g, theta[0], theta[1], assemblyMode);
    const sample: PathSample = {
      s,
      pose: p ?? from?.pose ?? { x: 0, y: 0 },
      theta,
      reachable: p !== null,
      assemblyMode,
      workingModes: p ? fiveBarWorkingModes(g, theta[0], theta[1], p) : null,
      phiIm: 0,
      measures: p ? measures(g, theta[0], theta[1], p) : null,
    };
    return sample;
  };
}

/** P along `path` in `workingModes`, sampled at `count` evenly spaced s (RangeError for a bad path, modes or count). */
export function fiveBarInversePath(g: FiveBarGeometry, path: TaskPath, workingModes: WorkingModes, count: number): TrackedPath {
  return trackedPath(fiveBarInverseSolver(g, taskPathFunction(path), workingModes), pathParameters(count));
}

/** The cranks along the joint segment `path` (θ1, θ2), P in `assemblyMode`, sampled at `count` evenly spaced s. */
export function fiveBarForwardPath(g: FiveBarGeometry, path: JointPath, assemblyMode: Sign, count: number): TrackedPath {
  return trackedPath(fiveBarForwardSolver(g, jointPathFunction(path, 2), assemblyMode), pathParameters(count));
}
