// The five-bar lab's URL schema: robot=five-bar, mode, b, L1..L4, t1, t2 (degrees), x, y, asm, wm; invalid values are refused one by one.
import {
  fiveBarForwardBranch,
  fiveBarInverseBranch,
  type FiveBarGeometry,
  type Sign,
} from '../core';
import { DEXTERITY_KEYS } from './dexterityQuery';
import type { FiveBarInputs } from './fiveBarPosture';
import { notice, type Notice } from './notice';
import { LENGTH_RANGE, OFFSET_RANGE, POSITION_RANGE } from './limits';
import {
  buildQuery,
  degrees,
  formatQueryNumber,
  formatSigns,
  givenValues,
  parseNumber,
  parseSigns,
  radians,
} from './queryValues';

const GEOMETRY_KEYS = ['b', 'L1', 'L2', 'L3', 'L4'] as const;
/** Every key the five-bar reads from a link (page options aside). */
export const FIVE_BAR_KEYS = ['mode', ...GEOMETRY_KEYS, 't1', 't2', 'x', 'y', 'asm', 'wm', ...DEXTERITY_KEYS, 'path', 'at'] as const;
const ANGLE_RANGE = { min: -360, max: 360 } as const;

export type QueryResult<T> = { state: T; notices: Notice[] };

/** Applies the query on top of `base`; every refused value leaves the base value and adds a notice. */
export function parseFiveBarQuery(params: URLSearchParams, base: FiveBarInputs): QueryResult<FiveBarInputs> {
  const notices: Notice[] = [];
  const read = (key: string, range: { min: number; max: number }, unit = ''): number | undefined => {
    const raw = params.get(key);
    if (raw === null) return undefined;
    const parsed = parseNumber(key, raw, range, unit);
    if (!parsed.ok) {
      notices.push(parsed.notice);
      return undefined;
    }
    return parsed.value;
  };

  const geometry: FiveBarGeometry = { ...base.geometry };
  for (const key of GEOMETRY_KEYS) {
    const v = read(key, key === 'b' ? OFFSET_RANGE : LENGTH_RANGE);
    if (v !== undefined) geometry[key] = v;
  }

  let mode = base.mode;
  const rawMode = params.get('mode');
  if (rawMode !== null) {
    if (rawMode === 'fk' || rawMode === 'ik') mode = rawMode;
    else notices.push(notice('noticeChoice', { key: 'mode', raw: rawMode, choices: 'fk, ik' }));
  }

  let assemblyMode = base.assemblyMode;
  const rawAsm = params.get('asm');
  if (rawAsm !== null) {
    const parsed = parseSigns('asm', rawAsm, 1);
    if (parsed.ok) assemblyMode = parsed.value[0] ?? assemblyMode;
    else notices.push(parsed.notice);
  }
  let workingModes = base.workingModes;
  const rawWm = params.get('wm');
  if (rawWm !== null) {
    const parsed = parseSigns('wm', rawWm, 2);
    if (parsed.ok) workingModes = [parsed.value[0] ?? 1, parsed.value[1] ?? 1];
    else notices.push(parsed.notice);
  }

  const t1 = read('t1', ANGLE_RANGE, '°');
  const t2 = read('t2', ANGLE_RANGE, '°');
  const x = read('x', POSITION_RANGE);
  const y = read('y', POSITION_RANGE);

  const state: FiveBarInputs = { mode, geometry, theta: base.theta, target: base.target, assemblyMode, workingModes };
  const theta: [number, number] = [t1 !== undefined ? radians(t1) : base.theta[0], t2 !== undefined ? radians(t2) : base.theta[1]];
  const target = { x: x ?? base.target.x, y: y ?? base.target.y };
  const hasTheta = t1 !== undefined || t2 !== undefined;
  const hasTarget = x !== undefined || y !== undefined;

  // The mode's own input wins; the other one is only used when the mode's input is absent.
  const tryTheta = (): boolean => {
    const p = fiveBarForwardBranch(geometry, theta[0], theta[1], assemblyMode);
    if (!p) return false;
    state.theta = theta;
    state.target = p;
    return true;
  };
  // The mode's own input is taken even when the robot cannot close with it: the lab draws it broken, as after a drag,
  // with its notice, so a link restores what was on screen. Forward: the angles (the target stays the last closed P).
  const keepTheta = (): void => {
    state.theta = theta;
    if (hasTarget) state.target = target;
  };
  // Inverse, outside the workspace: the target, with the link's angles as the ones the chains keep.
  const keepTarget = (): void => {
    state.theta = theta;
    state.target = target;
  };
  const tryTarget = (wm: readonly [Sign, Sign]): boolean => {
    const t = fiveBarInverseBranch(geometry, target, wm);
    if (!t) return false;
    state.theta = t;
    state.target = target;
    return true;
  };
  const thetaText = givenValues(params, ['t1', 't2']);
  const targetText = givenValues(params, ['x', 'y']);
  const noTheta = notice('noticeNoRealPosture', { angles: thetaText });
  const noTarget = notice('noticeOutsideWorkspace', { position: targetText });
  if (mode === 'fk') {
    if (hasTheta && !tryTheta()) keepTheta();
    else if (!hasTheta && hasTarget && !tryTarget(workingModes)) notices.push(noTarget);
  } else {
    if (hasTarget && !tryTarget(workingModes)) keepTarget();
    else if (!hasTarget && hasTheta && !tryTheta()) notices.push(noTheta);
  }
  return { state, notices };
}

export function fiveBarQuery(s: FiveBarInputs, closedTheta: readonly [number, number]): string {
  const g = s.geometry;
  return buildQuery([
    ['robot', 'five-bar'],
    ['mode', s.mode],
    ...GEOMETRY_KEYS.map((k) => [k, formatQueryNumber(g[k])] as const),
    ['t1', formatQueryNumber(degrees(closedTheta[0]))],
    ['t2', formatQueryNumber(degrees(closedTheta[1]))],
    ['x', formatQueryNumber(s.target.x)],
    ['y', formatQueryNumber(s.target.y)],
    ['asm', formatSigns([s.assemblyMode])],
    ['wm', formatSigns(s.workingModes)],
  ]);
}
