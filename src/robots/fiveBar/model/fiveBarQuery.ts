// The five-bar lab's URL schema: robot=five-bar, mode, b, L1..L4, t1, t2 (degrees), x, y, asm, wm; read and written by the one query mechanism (robotQuery.ts).
import { fiveBarForwardBranch, fiveBarInverseBranch, type Vec2 } from '../../../core';
import type { FiveBarInputs } from './fiveBarPosture';
import { buildQuery } from '../../../model/queryValues';
import { FK_ANGLE, IK_POSITION, LENGTH, OFFSET, readRobotQuery, robotQueryKeys, writeRobotQuery, type PostureRule, type QueryResult, type RobotQuerySchema } from '../../../model/robotQuery';

export type { QueryResult } from '../../../model/robotQuery';

export const FIVE_BAR_QUERY = {
  robot: 'five-bar',
  geometry: { b: OFFSET, L1: LENGTH, L2: LENGTH, L3: LENGTH, L4: LENGTH },
  posture: { t1: FK_ANGLE, t2: FK_ANGLE, x: IK_POSITION, y: IK_POSITION, asm: { signs: 1 }, wm: { signs: 2 } },
} as const satisfies RobotQuerySchema;

/** Every key the five-bar reads from a link (page options aside). */
export const FIVE_BAR_KEYS = robotQueryKeys(FIVE_BAR_QUERY);

/**
 * Forward: the angles close at P (the assembly mode's), or are kept, drawn broken, the target staying the last closed
 * P unless the link gives one. Inverse: the target closes each chain (the working modes'), or is kept with the link's
 * angles as the ones the chains keep.
 */
const posture: PostureRule<typeof FIVE_BAR_QUERY, FiveBarInputs> = (v, state) => {
  const { geometry, theta: t, target: p } = state;
  const assemblyMode = (state.assemblyMode = v.asm?.[0] ?? state.assemblyMode);
  const workingModes = (state.workingModes = v.wm ?? state.workingModes);
  const theta = [v.t1 ?? t[0], v.t2 ?? t[1]] as const;
  const target = { x: v.x ?? p.x, y: v.y ?? p.y };
  const set = (t: readonly [number, number], p: Vec2): true => {
    state.theta = t;
    state.target = p;
    return true;
  };
  // Drawn broken: the link's angles, and its target, or (the same values) the last closed P when it gives none.
  const keep = (): true => set(theta, target);
  return {
    fk: {
      close: () => {
        const p = fiveBarForwardBranch(geometry, theta[0], theta[1], assemblyMode);
        return p !== null && set(theta, p);
      },
      keep,
    },
    ik: {
      close: () => {
        const t = fiveBarInverseBranch(geometry, target, workingModes);
        return t !== null && set(t, target);
      },
      keep,
    },
  };
};

/** Applies the query on top of `base`; every refused value leaves the base value and adds a notice. */
export function parseFiveBarQuery(params: URLSearchParams, base: FiveBarInputs): QueryResult<FiveBarInputs> {
  return readRobotQuery(FIVE_BAR_QUERY, params, base, posture);
}

export function fiveBarQuery(s: FiveBarInputs, closedTheta: readonly [number, number]): string {
  const posture = { t1: closedTheta[0], t2: closedTheta[1], ...s.target, asm: [s.assemblyMode], wm: s.workingModes };
  return buildQuery(writeRobotQuery(FIVE_BAR_QUERY, s.mode, s.geometry, posture));
}
