// The 3-RPR lab's URL schema: robot=3rpr, mode, the eight design keys, r1..r3 (leg lengths), x, y, phi, phiIm (degrees), roots, view; read and written by the one query mechanism (robotQuery.ts).
//
// What the mechanism cannot check key by key is checked here, each refused value leaving the state's with a notice
// in the words every robot uses (noticeOutOfRange): d1, d2, d3 must make a triangle (each side within the range the
// other two leave), rmin must be below rmax, and each r within the stroke [rmin, rmax].
import { threeRPRForward, threeRPRInverse, threeRPRInStroke, type Pose, type ThreeRPRGeometry } from '../../../core';
import { LENGTH_RANGE } from '../../../model/limits';
import { notice, type Notice } from '../../../model/notice';
import { buildQuery } from '../../../model/queryValues';
import { IK_ANGLE, IK_POSITION, LENGTH, OFFSET, onlyKeys, readRobotQuery, robotQueryKeys, writeRobotQuery, type PostureRule, type QueryResult, type RobotQuerySchema } from '../../../model/robotQuery';
import { phiDistance } from '../../../model/legsTriangleRoots';
import { clipIm, parseRootOrder, PHI_IM_RANGE, rootOrderKey } from '../../../model/rootOrder';
import type { TrackedRoot, Triple } from '../../../model/legsTriangleModel';
import type { ThreeRPRInputs } from './threeRPRPosture';

/** A leg length may be 0 (Bi on Ai) up to the longest length the lab accepts. */
const LEG_RANGE = { min: 0, max: 10 } as const;
const FK_LENGTH = { kind: 'length', input: 'fk', range: LEG_RANGE } as const;
const FK_DERIVED_POSITION = { ...IK_POSITION, derivedIn: 'fk' } as const;

export const THREE_RPR_QUERY = {
  robot: '3rpr',
  geometry: { A2x: OFFSET, A3x: OFFSET, A3y: OFFSET, d1: LENGTH, d2: LENGTH, d3: LENGTH, rmin: { kind: 'length', range: LEG_RANGE }, rmax: LENGTH },
  // In forward mode the lengths set the pose: x and y are then only what the lab wrote of the drawn pose, and φ (with
  // Im φ) only picks the assembly (the root nearest it); the roots' numbers number the six as the link's lab did. In
  // inverse mode Im φ and the numbers are checked and not used.
  posture: {
    r1: FK_LENGTH,
    r2: FK_LENGTH,
    r3: FK_LENGTH,
    x: FK_DERIVED_POSITION,
    y: FK_DERIVED_POSITION,
    phi: IK_ANGLE,
    phiIm: { kind: 'angle', range: PHI_IM_RANGE, optional: true },
    roots: { parse: parseRootOrder, optional: true },
  },
  labKeys: ['view'],
} as const satisfies RobotQuerySchema;

/** Every key the 3-RPR reads from a link (page options aside). */
export const THREE_RPR_KEYS = robotQueryKeys(THREE_RPR_QUERY);

const shown = (v: number): string => String(Number(v.toFixed(4)));
const outOfRange = (params: URLSearchParams, key: string, min: number, max: number): Notice =>
  notice('noticeOutOfRange', { key, raw: params.get(key) ?? '', min: shown(min), max: shown(max), unit: '' });

/**
 * The keys of the link's design that do not fit together go back to the state's: the sides (d1, d2, d3) that make no
 * triangle, a stroke with rmin ≥ rmax. Each given key of a refused group gets a notice with the range the others leave.
 */
function checkDesign(params: URLSearchParams, g: ThreeRPRGeometry, base: ThreeRPRGeometry, notices: Notice[]): void {
  const sides = ['d1', 'd2', 'd3'] as const;
  if (!(g.d1 < g.d2 + g.d3 && g.d2 < g.d1 + g.d3 && g.d3 < g.d1 + g.d2)) {
    for (const [i, key] of sides.entries()) {
      if (!params.has(key)) continue;
      const a = g[sides[(i + 1) % 3] as 'd1'], b = g[sides[(i + 2) % 3] as 'd1'];
      notices.push(outOfRange(params, key, Math.abs(a - b), a + b));
    }
    for (const key of sides) if (params.has(key)) g[key] = base[key];
  }
  if (!(g.rmin < g.rmax)) {
    if (params.has('rmin')) notices.push(outOfRange(params, 'rmin', LEG_RANGE.min, g.rmax));
    if (params.has('rmax')) notices.push(outOfRange(params, 'rmax', g.rmin, LENGTH_RANGE.max));
    if (params.has('rmin')) g.rmin = base.rmin;
    if (params.has('rmax')) g.rmax = base.rmax;
  }
}

/** The forward inputs: a query of these alone is a typed ρ. */
const LEG_KEYS: ReadonlySet<string> = new Set(['r1', 'r2', 'r3']);

/**
 * The 3-RPR query read on top of a state; every refused value leaves the state's and adds a notice. `slotsInLinkOrder`
 * (from `roots`, for ThreeRPRModel.apply) numbers the forward roots as the link's lab did, or is null to number them afresh;
 * `followJoints` says the query gave only leg lengths, in forward mode (a typed ρ), which the model follows from the
 * lengths before as a drag would.
 */
export function parseThreeRPRQuery(
  params: URLSearchParams,
  base: ThreeRPRInputs,
): QueryResult<ThreeRPRInputs> & { slotsInLinkOrder: number[] | null; followJoints: boolean } {
  const late: Notice[] = [];
  /**
   * Forward: the lengths (each within the stroke) close on the root nearest φ, real or complex (drawn broken from a
   * complex root's real parts); as the fallback input of inverse mode they must have a real one. Inverse: the pose
   * closes when its legs are within the stroke, or is kept, drawn broken, as after a drag.
   */
  const posture: PostureRule<typeof THREE_RPR_QUERY, ThreeRPRInputs> = (v, state) => {
    const geometry = state.geometry;
    checkDesign(params, geometry, base.geometry, late);
    const { rho: r, target: p } = state;
    const leg = (i: 0 | 1 | 2, given: number | undefined): number => {
      if (given === undefined) return r[i];
      if (given >= geometry.rmin && given <= geometry.rmax) return given;
      late.push(outOfRange(params, `r${i + 1}`, geometry.rmin, geometry.rmax));
      return r[i];
    };
    const rho: Triple<number> = [leg(0, v.r1), leg(1, v.r2), leg(2, v.r3)];
    const target: Pose = { x: v.x ?? p.x, y: v.y ?? p.y, phi: v.phi ?? p.phi };
    const set = (lengths: Triple<number>, pose: Pose, im = 0): true => {
      state.rho = lengths;
      state.target = pose;
      state.rootPhi = { re: pose.phi, im };
      return true;
    };
    return {
      fk: {
        close: (own) => {
          const roots = threeRPRForward(geometry, rho);
          if (!own && !roots.some((root) => root.real)) return false;
          const near = clipIm({ re: target.phi, im: v.phiIm ?? 0 });
          let best = roots[0];
          for (const root of roots) if (best && phiDistance(clipIm(root.phi), near) < phiDistance(clipIm(best.phi), near)) best = root;
          return best !== undefined && set(rho, best.pose, best.phi.im);
        },
      },
      ik: {
        close: () => {
          const lengths = threeRPRInverse(geometry, target);
          return threeRPRInStroke(geometry, lengths) && set(lengths, target);
        },
        keep: () => set(rho, target),
      },
    };
  };
  const read = readRobotQuery(THREE_RPR_QUERY, params, base, posture);
  // The roots' numbers only in forward mode; a query of leg lengths alone (a typed ρ) is followed, as a drag would.
  const forward = read.state.mode === 'fk' && base.mode === 'fk';
  return {
    state: read.state,
    notices: [...read.notices, ...late],
    slotsInLinkOrder: (forward && read.given.roots) || null,
    followJoints: forward && onlyKeys(params, LEG_KEYS),
  };
}

/**
 * The lab state as a query: `rho` the drawn lengths, `pose` the drawn pose (the real parts for a complex root); in
 * forward mode `forward` adds the chosen root's Im φ (when it is complex, clipped to PHI_IM_RANGE) and the roots' numbers.
 */
export function threeRPRQuery(s: ThreeRPRInputs, rho: Triple<number>, pose: Pose, forward: { roots: readonly TrackedRoot[]; chosen: TrackedRoot | null } | null = null): string {
  const fk = s.mode === 'fk' ? forward : null;
  const phiIm = (fk?.chosen && clipIm(fk.chosen.phi).im) || undefined;
  const roots = (fk && rootOrderKey(fk.roots)) || undefined;
  return buildQuery(writeRobotQuery(THREE_RPR_QUERY, s.mode, s.geometry, { r1: rho[0], r2: rho[1], r3: rho[2], ...pose, phiIm, roots }));
}
