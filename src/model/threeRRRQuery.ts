// The 3RRR lab's URL schema: robot=3rrr, mode, the ten design keys, t1..t3, x, y, phi, phiIm (degrees), wm, roots, view (p2's view); invalid values are refused one by one.
import { threeRRRForward, threeRRRInverseBranch, type Complex, type Pose, type Sign, type ThreeRRRGeometry } from '../core';
import { DEXTERITY_KEYS } from './dexterityQuery';
import type { QueryResult } from './fiveBarQuery';
import { LENGTH_RANGE, OFFSET_RANGE, POSITION_RANGE } from './limits';
import { notice, type Notice } from './notice';
import { buildQuery, degrees, formatQueryNumber, formatSigns, givenValues, parseNumber, parseSigns, radians, type Range } from './queryValues';
import { parseRootOrder, rootOrderKey } from './threeRRRRootOrder';
import { phiDistance } from './threeRRRRoots';
import type { ThreeRRRInputs, TrackedRoot, Triple } from './threeRRRPosture';

export const THREE_RRR_GEOMETRY_KEYS = ['Qx', 'Rx', 'Ry', 'h', 'a1', 'b1', 'a2', 'b2', 'a3', 'b3'] as const;
/** Every key the 3RRR reads from a link (page options aside). */
export const THREE_RRR_KEYS = ['mode', ...THREE_RRR_GEOMETRY_KEYS, 't1', 't2', 't3', 'x', 'y', 'phi', 'phiIm', 'wm', 'roots', 'view', ...DEXTERITY_KEYS, 'path', 'at'] as const;
const OFFSET_KEYS: ReadonlySet<string> = new Set(['Qx', 'Rx', 'Ry']);
const ANGLE_RANGE = { min: -360, max: 360 } as const;
/**
 * Im φ of the chosen root (degrees). It grows without bound only as a root nears t = ±i, where the solver's digits are
 * gone anyway; the lab writes at most this, and compares roots with Im φ clipped to it.
 */
export const PHI_IM_RANGE = { min: -3600, max: 3600 } as const;
const PHI_IM_MAX = radians(PHI_IM_RANGE.max);
const clipIm = (p: Complex): Complex => ({ re: p.re, im: Math.max(-PHI_IM_MAX, Math.min(PHI_IM_MAX, p.im)) });

/** What the forward roots add to a 3RRR link: the chosen root's Im φ and the roots' numbers (`roots`). */
export type ForwardRoots = { roots: readonly TrackedRoot[]; chosen: TrackedRoot | null };

/**
 * The 3RRR query read on top of a state: besides the state, `slotsInLinkOrder` (from `roots`, for ThreeRRRModel.apply)
 * numbers the forward roots as the link's lab did, or is null to number them afresh.
 */
export type ThreeRRRQueryResult = QueryResult<ThreeRRRInputs> & { slotsInLinkOrder: number[] | null };

/** Applies the query on top of `base`; every refused value leaves the base value and adds a notice. */
export function parseThreeRRRQuery(params: URLSearchParams, base: ThreeRRRInputs): ThreeRRRQueryResult {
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
  // Im φ and the roots' numbers only choose among forward roots; in inverse mode they are checked and not used.
  const phiImDeg = read('phiIm', PHI_IM_RANGE, '°');
  let slotsInLinkOrder: number[] | null = null;
  const rawRoots = params.get('roots');
  if (rawRoots !== null) {
    const parsed = parseRootOrder('roots', rawRoots);
    if (parsed.ok) slotsInLinkOrder = parsed.value;
    else notices.push(parsed.notice);
  }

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
    const near = { re: target.phi, im: phiImDeg !== undefined ? radians(phiImDeg) : 0 };
    const gap = (phi: Complex): number => phiDistance(clipIm(phi), near);
    let best = roots[0];
    for (const r of roots) if (best && gap(r.phi) < gap(best.phi)) best = r;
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
  return { state, notices, slotsInLinkOrder: mode === 'fk' ? slotsInLinkOrder : null };
}

/**
 * The lab state as a query: `theta` are the drawn angles, `pose` the drawn pose (the real parts for a complex root).
 * In forward mode `forward` adds the chosen root's Im φ (when it is complex) and the roots' numbers.
 */
export function threeRRRQuery(
  s: ThreeRRRInputs,
  theta: Triple<number>,
  pose: Pose,
  workingModes: Triple<Sign>,
  forward: ForwardRoots | null = null,
): string {
  const g = s.geometry;
  const fk = s.mode === 'fk' ? forward : null;
  const im = fk?.chosen?.phi.im ?? 0;
  const order = fk ? rootOrderKey(fk.roots) : '';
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
    ...(im !== 0 ? [['phiIm', formatQueryNumber(Math.max(PHI_IM_RANGE.min, Math.min(PHI_IM_RANGE.max, degrees(im))))] as const] : []),
    ['wm', formatSigns(workingModes)],
    ...(order !== '' ? [['roots', order] as const] : []),
  ]);
}

/** What p2 shows in forward mode: the complex φ plane or the joint-space slice (θ1, θ2) at θ3 (issue 11 §2). */
export type P2View = 'complex' | 'slice';
const P2_VIEWS: readonly P2View[] = ['complex', 'slice'];

/** The `view` key: p2's view, or undefined (absent, or refused with a notice in `notices`). */
export function parseP2View(params: URLSearchParams, notices: Notice[]): P2View | undefined {
  const raw = params.get('view');
  if (raw === null) return undefined;
  if ((P2_VIEWS as readonly string[]).includes(raw)) return raw as P2View;
  notices.push(notice('noticeChoice', { key: 'view', raw, choices: P2_VIEWS.join(', ') }));
  return undefined;
}
