// The 3RRR lab's URL schema: robot=3rrr, mode, the ten design keys, t1..t3, x, y, phi (degrees), wm; invalid values are refused one by one.
import { threeRRRForward, threeRRRInverseBranch, type Pose, type Sign, type ThreeRRRGeometry } from '../core';
import type { QueryResult } from './fiveBarQuery';
import { LENGTH_RANGE, OFFSET_RANGE, POSITION_RANGE } from './limits';
import { notice, type Notice } from './notice';
import { buildQuery, degrees, formatQueryNumber, formatSigns, givenValues, parseNumber, parseSigns, radians, type Range } from './queryValues';
import { phiDistance } from './threeRRRRoots';
import type { ThreeRRRInputs, Triple } from './threeRRRPosture';

export const THREE_RRR_GEOMETRY_KEYS = ['Qx', 'Rx', 'Ry', 'h', 'a1', 'b1', 'a2', 'b2', 'a3', 'b3'] as const;
/** Every key the 3RRR reads from a link (page options aside). */
export const THREE_RRR_KEYS = ['mode', ...THREE_RRR_GEOMETRY_KEYS, 't1', 't2', 't3', 'x', 'y', 'phi', 'wm'] as const;
const OFFSET_KEYS: ReadonlySet<string> = new Set(['Qx', 'Rx', 'Ry']);
const ANGLE_RANGE = { min: -360, max: 360 } as const;

/** Applies the query on top of `base`; every refused value leaves the base value and adds a notice. */
export function parseThreeRRRQuery(params: URLSearchParams, base: ThreeRRRInputs): QueryResult<ThreeRRRInputs> {
  const notices: Notice[] = [];
  const read = (key: string, range: Range, unit = ''): number | undefined => {
    const raw = params.get(key);
    if (raw === null) return undefined;
    const parsed = parseNumber(key, raw, range, unit);
    if (!parsed.ok) {
      notices.push(parsed.notice);
      return undefined;
    }
    return parsed.value;
  };

  const geometry: ThreeRRRGeometry = { ...base.geometry };
  for (const key of THREE_RRR_GEOMETRY_KEYS) {
    const v = read(key, OFFSET_KEYS.has(key) ? OFFSET_RANGE : LENGTH_RANGE);
    if (v !== undefined) geometry[key] = v;
  }

  let mode = base.mode;
  const rawMode = params.get('mode');
  if (rawMode !== null) {
    if (rawMode === 'fk' || rawMode === 'ik') mode = rawMode;
    else notices.push(notice('noticeChoice', { key: 'mode', raw: rawMode, choices: 'fk, ik' }));
  }

  let workingModes = base.workingModes;
  const rawWm = params.get('wm');
  if (rawWm !== null) {
    const parsed = parseSigns('wm', rawWm, 3);
    if (parsed.ok) workingModes = [parsed.value[0] ?? 1, parsed.value[1] ?? 1, parsed.value[2] ?? 1];
    else notices.push(parsed.notice);
  }

  const t = [read('t1', ANGLE_RANGE, '°'), read('t2', ANGLE_RANGE, '°'), read('t3', ANGLE_RANGE, '°')] as const;
  // In forward mode the angles set the pose: x and y are then only what the lab wrote of the drawn pose, which for a
  // complex root (drawn from its real parts) may lie beyond the range a typed position has; they are not read.
  const poseFromAngles = mode === 'fk' && ['t1', 't2', 't3'].some((k) => params.has(k));
  const x = poseFromAngles ? undefined : read('x', POSITION_RANGE);
  const y = poseFromAngles ? undefined : read('y', POSITION_RANGE);
  const phiDeg = read('phi', ANGLE_RANGE, '°');

  const theta: Triple<number> = [
    t[0] !== undefined ? radians(t[0]) : base.theta[0],
    t[1] !== undefined ? radians(t[1]) : base.theta[1],
    t[2] !== undefined ? radians(t[2]) : base.theta[2],
  ];
  const target: Pose = { x: x ?? base.target.x, y: y ?? base.target.y, phi: phiDeg !== undefined ? radians(phiDeg) : base.target.phi };
  const hasTheta = t.some((v) => v !== undefined);
  const hasTarget = x !== undefined || y !== undefined || phiDeg !== undefined;
  const state: ThreeRRRInputs = { mode, geometry, theta: base.theta, target: base.target, rootPhi: base.rootPhi, workingModes };

  // Forward: φ (or the previous one) picks the nearest root, real or complex. In forward mode angles with no real
  // assembly are taken too, drawn broken as the lab draws them after a drag, so a link restores what was on screen;
  // as the fallback input of inverse mode they must have a real one.
  const tryTheta = (requireReal: boolean): boolean => {
    const roots = threeRRRForward(geometry, theta);
    if (requireReal && !roots.some((r) => r.real)) return false;
    const near = { re: target.phi, im: 0 };
    let best = roots[0];
    for (const r of roots) if (best && phiDistance(r.phi, near) < phiDistance(best.phi, near)) best = r;
    if (!best) return false;
    state.theta = theta;
    state.target = best.pose;
    state.rootPhi = best.phi;
    return true;
  };
  const tryTarget = (wm: Triple<Sign>): boolean => {
    const solved = threeRRRInverseBranch(geometry, target, wm);
    if (!solved) return false;
    state.theta = solved;
    state.target = target;
    state.rootPhi = { re: target.phi, im: 0 };
    return true;
  };
  /** Inverse mode outside the workspace: the pose is kept and drawn broken, the chains keep the link's angles. */
  const keepTarget = (): void => {
    state.theta = theta;
    state.target = target;
    state.rootPhi = { re: target.phi, im: 0 };
  };
  const thetaText = givenValues(params, ['t1', 't2', 't3']);
  const targetText = givenValues(params, ['x', 'y', 'phi']);
  const noTheta = notice('noticeNoRealPosture', { angles: thetaText });
  const noTarget = notice('noticeOutsideWorkspace', { position: targetText });
  // The mode's own input wins; the other one is only used when the mode's input is absent.
  if (mode === 'fk') {
    if (hasTheta && !tryTheta(false)) notices.push(noTheta);
    else if (!hasTheta && hasTarget && !tryTarget(workingModes)) notices.push(noTarget);
  } else {
    if (hasTarget && !tryTarget(workingModes)) keepTarget();
    else if (!hasTarget && hasTheta && !tryTheta(true)) notices.push(noTheta);
  }
  return { state, notices };
}

/** The lab state as a query: `theta` are the drawn angles, `pose` the drawn pose (the real parts for a complex root). */
export function threeRRRQuery(s: ThreeRRRInputs, theta: Triple<number>, pose: Pose, workingModes: Triple<Sign>): string {
  const g = s.geometry;
  return buildQuery([
    ['robot', '3rrr'],
    ['mode', s.mode],
    ...THREE_RRR_GEOMETRY_KEYS.map((k) => [k, formatQueryNumber(g[k])] as const),
    ['t1', formatQueryNumber(degrees(theta[0]))],
    ['t2', formatQueryNumber(degrees(theta[1]))],
    ['t3', formatQueryNumber(degrees(theta[2]))],
    ['x', formatQueryNumber(pose.x)],
    ['y', formatQueryNumber(pose.y)],
    ['phi', formatQueryNumber(degrees(pose.phi))],
    ['wm', formatSigns(workingModes)],
  ]);
}
