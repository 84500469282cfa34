// The 3RRR lab's URL schema: robot=3rrr, mode, the ten design keys, t1..t3, x, y, phi, phiIm (degrees), wm, roots, view (p2's view); read and written by the one query mechanism (robotQuery.ts).
import { threeRRRForward, threeRRRInverseBranch, type Complex, type Pose, type Sign } from '../../../core';
import { buildQuery } from '../../../model/queryValues';
import { FK_ANGLE, IK_ANGLE, IK_POSITION, LENGTH, OFFSET, readRobotQuery, robotQueryKeys, writeRobotQuery, type PostureRule, type QueryResult, type RobotQuerySchema } from '../../../model/robotQuery';
import { clipIm, parseRootOrder, PHI_IM_RANGE, rootOrderKey } from '../../../model/rootOrder';
import { phiDistance } from '../../../model/legsTriangleRoots';
import { onlyKeys } from '../../../model/robotQuery';
import type { ThreeRRRInputs, TrackedRoot, Triple } from './threeRRRPosture';

export { PHI_IM_RANGE } from '../../../model/rootOrder';

const FK_DERIVED_POSITION = { ...IK_POSITION, derivedIn: 'fk' } as const;

export const THREE_RRR_QUERY = {
  robot: '3rrr',
  geometry: { Qx: OFFSET, Rx: OFFSET, Ry: OFFSET, h: LENGTH, a1: LENGTH, b1: LENGTH, a2: LENGTH, b2: LENGTH, a3: LENGTH, b3: LENGTH },
  // In forward mode the angles set the pose: x and y are then only what the lab wrote of the drawn pose. Im φ and the
  // roots' numbers only choose among forward roots; in inverse mode they are checked and not used.
  posture: {
    t1: FK_ANGLE,
    t2: FK_ANGLE,
    t3: FK_ANGLE,
    x: FK_DERIVED_POSITION,
    y: FK_DERIVED_POSITION,
    phi: IK_ANGLE,
    phiIm: { kind: 'angle', range: PHI_IM_RANGE, optional: true },
    wm: { signs: 3 },
    roots: { parse: parseRootOrder, optional: true },
  },
  labKeys: ['view'],
} as const satisfies RobotQuerySchema;

/** Every key the 3RRR reads from a link (page options aside). */
export const THREE_RRR_KEYS = robotQueryKeys(THREE_RRR_QUERY);

/** What the forward roots add to a 3RRR link: the chosen root's Im φ and the roots' numbers (`roots`). */
export type ForwardRoots = { roots: readonly TrackedRoot[]; chosen: TrackedRoot | null };

/**
 * The 3RRR query read on top of a state: besides the state, `slotsInLinkOrder` (from `roots`, for ThreeRRRModel.apply)
 * numbers the forward roots as the link's lab did, or is null to number them afresh; `followJoints` says the query gave
 * only cranks, in forward mode (a typed θ), which the model follows from the angles before as a drag would.
 */
export type ThreeRRRQueryResult = QueryResult<ThreeRRRInputs> & { slotsInLinkOrder: number[] | null; followJoints: boolean };

/** The forward inputs: a query of these alone is a typed θ. */
const CRANK_KEYS: ReadonlySet<string> = new Set(['t1', 't2', 't3']);

/**
 * Forward: φ (or the previous one) and Im φ pick the nearest root, real or complex, so the mode's own angles always
 * close, drawn broken from a complex root's real parts when they have no real assembly; as the fallback input of
 * inverse mode they must have a real one. Inverse: the pose closes the chains (the working modes'), or is kept, drawn
 * broken, the chains keeping the link's angles.
 */
const posture: PostureRule<typeof THREE_RRR_QUERY, ThreeRRRInputs> = (v, state) => {
  const { geometry, theta: t, target: p } = state;
  const workingModes = (state.workingModes = v.wm ?? state.workingModes);
  const theta: Triple<number> = [v.t1 ?? t[0], v.t2 ?? t[1], v.t3 ?? t[2]];
  const target: Pose = { x: v.x ?? p.x, y: v.y ?? p.y, phi: v.phi ?? p.phi };
  const set = (t: Triple<number>, pose: Pose, rootPhi: Complex = { re: pose.phi, im: 0 }): true => {
    state.theta = t;
    state.target = pose;
    state.rootPhi = rootPhi;
    return true;
  };
  return {
    fk: {
      close: (own) => {
        const roots = threeRRRForward(geometry, theta);
        if (!own && !roots.some((r) => r.real)) return false;
        const near = { re: target.phi, im: v.phiIm ?? 0 };
        const gap = (phi: Complex): number => phiDistance(clipIm(phi), near);
        let best = roots[0];
        for (const r of roots) if (best && gap(r.phi) < gap(best.phi)) best = r;
        return best !== undefined && set(theta, best.pose, best.phi);
      },
    },
    ik: {
      close: () => {
        const solved = threeRRRInverseBranch(geometry, target, workingModes);
        return solved !== null && set(solved, target);
      },
      keep: () => set(theta, target),
    },
  };
};

/** Applies the query on top of `base`; every refused value leaves the base value and adds a notice. */
export function parseThreeRRRQuery(params: URLSearchParams, base: ThreeRRRInputs): ThreeRRRQueryResult {
  const read = readRobotQuery(THREE_RRR_QUERY, params, base, posture);
  // The roots' numbers only in forward mode.
  const forward = read.state.mode === 'fk' && base.mode === 'fk';
  return { ...read, slotsInLinkOrder: (forward && read.given.roots) || null, followJoints: forward && onlyKeys(params, CRANK_KEYS) };
}

/**
 * The lab state as a query: `theta` are the drawn angles, `pose` the drawn pose (the real parts for a complex root).
 * In forward mode `forward` adds the chosen root's Im φ (when it is complex, clipped to PHI_IM_RANGE) and the roots' numbers.
 */
export function threeRRRQuery(
  s: ThreeRRRInputs,
  theta: Triple<number>,
  pose: Pose,
  workingModes: Triple<Sign>,
  forward: ForwardRoots | null = null,
): string {
  const fk = s.mode === 'fk' ? forward : null;
  // Im φ only for a complex root, the roots' numbers only where there are roots.
  const phiIm = (fk?.chosen && clipIm(fk.chosen.phi).im) || undefined;
  const roots = (fk && rootOrderKey(fk.roots)) || undefined;
  const posture = { t1: theta[0], t2: theta[1], t3: theta[2], ...pose, phiIm, wm: workingModes, roots };
  return buildQuery(writeRobotQuery(THREE_RRR_QUERY, s.mode, s.geometry, posture));
}

/** p2's view (complex φ plane or the slice (θ1, θ2) at θ3): the shared `view` key. */
export { parseP2View, type P2View } from '../../../model/p2View';
