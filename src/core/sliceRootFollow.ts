// Follows one forward solution along a path of a slice's joint coordinates by continuation, refining the steps wherever another root comes near: the reference for "the robot follows its tracked root" (issue 11 §3), for any slice (sliceProblem.ts).
//
// Each step solves the forward problem afresh (SliceProblem.forwardInto) and takes the root nearest the prediction (the
// last root plus its last change), in the complex φ plane and in the platform's position (distinct assemblies may
// share φ). A step is taken only when that choice is unambiguous — the nearest root at most a quarter as far as the
// second nearest — and otherwise halved, so the followed root never jumps to a neighbour however close the two come
// (near a singular curve the roots split like √ of the distance to it). Path coordinates are the slice's normalised
// ones (u, v), differences taken the short way round on a torus.
import { FORWARD_FIELDS, FORWARD_STRIDE } from './legsTriangleForward';
import type { SliceProblem } from './sliceProblem';
import { wrapAngle } from './vec';

export type SliceRootFollowing = {
  /** φ of the followed root at each path vertex (Re φ where it turned complex). */
  phi: number[];
  /** True when the followed root was real at every step. */
  real: boolean;
  /** Smallest |type2| (the robot's scale-free det A, SliceType2) of the followed posture over all steps. */
  minType2: number;
  /** False when some step could not be made unambiguous (two roots coincide), or the forward problem degenerated. */
  tracked: boolean;
  /** Forward solves made. */
  steps: number;
};

const buffer = new Float64Array(6 * FORWARD_STRIDE);
/** Largest step of u, v between solves (radians). */
const MAX_STEP = 0.25 * (Math.PI / 180);
const MIN_STEP = 1e-9;
const MAX_SOLVES = 200000;

/**
 * The root of `buffer` nearest the prediction (φ = re + i·im, G = (x, y)) and the ratio of its distance to the second
 * nearest's, into `pick`. The distance takes G into account (over the length `scale`): two distinct assemblies can
 * share φ (with equal distal bars their φ cross along whole curves of the slice), and φ alone would confuse them there.
 */
const pick = { index: -1, ratio: Infinity, distance: Infinity };
function nearestRoot(re: number, im: number, x: number, y: number, scale: number): void {
  let best = Infinity, second = Infinity, index = -1;
  for (let k = 0; k < 6; k++) {
    const o = k * FORWARD_STRIDE;
    const d = Math.hypot(
      wrapAngle((buffer[o + FORWARD_FIELDS.phiRe] as number) - re),
      (buffer[o + FORWARD_FIELDS.phiIm] as number) - im,
      ((buffer[o + FORWARD_FIELDS.x] as number) - x) / scale,
      ((buffer[o + FORWARD_FIELDS.y] as number) - y) / scale,
    );
    if (d < best) {
      second = best;
      best = d;
      index = k;
    } else if (d < second) second = d;
  }
  pick.index = index;
  pick.distance = best;
  pick.ratio = second > 0 ? best / second : Infinity;
}

/** The type-2 measure of a real posture at (u, v) with the platform at (x, y, φ): scale-free det A, 0 at a type-2 singularity. */
export type SliceType2 = (u: number, v: number, x: number, y: number, phi: number) => number;

/**
 * Follows the real forward solution nearest φ0 at path[0] along the polyline `path` of (u, v); `scale` is the length
 * that makes a change of the platform's position commensurate with one of φ. Inputs are not validated here.
 */
export function sliceFollowRoot(problem: SliceProblem, type2: SliceType2, scale: number, path: readonly (readonly [number, number])[], phi0: number): SliceRootFollowing {
  const periodic = problem.periodic;
  const difference = (d: number): number => (periodic ? wrapAngle(d) : d);
  const result: SliceRootFollowing = { phi: [], real: true, minType2: Infinity, tracked: true, steps: 0 };
  const first = path[0] as readonly [number, number];
  let t1 = first[0], t2 = first[1];
  if (problem.forwardInto(t1, t2, buffer) === 0) return { ...result, tracked: false, real: false };
  result.steps++;
  // The start: the real root nearest φ0 (its pose unknown to the caller, so by φ alone).
  let startIndex = -1;
  for (let k = 0, best = Infinity; k < 6; k++) {
    const o = k * FORWARD_STRIDE;
    const d = Math.hypot(wrapAngle((buffer[o + FORWARD_FIELDS.phiRe] as number) - phi0), buffer[o + FORWARD_FIELDS.phiIm] as number);
    if (d < best) {
      best = d;
      startIndex = k;
    }
  }
  pick.index = startIndex;
  let re = buffer[startIndex * FORWARD_STRIDE + FORWARD_FIELDS.phiRe] as number;
  let im = buffer[startIndex * FORWARD_STRIDE + FORWARD_FIELDS.phiIm] as number;
  let x = buffer[startIndex * FORWARD_STRIDE + FORWARD_FIELDS.x] as number;
  let y = buffer[startIndex * FORWARD_STRIDE + FORWARD_FIELDS.y] as number;
  // Rates of change of the followed root per radian of crank motion, for the prediction.
  let rateRe = 0, rateIm = 0, rateX = 0, rateY = 0;
  const observe = (): void => {
    const o = pick.index * FORWARD_STRIDE;
    if (buffer[o + FORWARD_FIELDS.real] !== 1) {
      result.real = false;
      return;
    }
    result.minType2 = Math.min(result.minType2, Math.abs(type2(t1, t2, buffer[o + FORWARD_FIELDS.x] as number, buffer[o + FORWARD_FIELDS.y] as number, buffer[o + FORWARD_FIELDS.phiRe] as number)));
  };
  observe();
  result.phi.push(re);
  for (let v = 1; v < path.length; v++) {
    const [e1, e2] = path[v] as readonly [number, number];
    const total1 = difference(e1 - t1), total2 = difference(e2 - t2);
    const length = Math.max(Math.abs(total1), Math.abs(total2));
    let done = 0;
    let h = Math.min(1, MAX_STEP / Math.max(length, 1e-300));
    const s1 = t1, s2 = t2;
    while (done < 1 && result.tracked) {
      const next = Math.min(1, done + h);
      const n1 = s1 + next * total1, n2 = s2 + next * total2;
      if (result.steps >= MAX_SOLVES || problem.forwardInto(n1, n2, buffer) === 0) {
        result.tracked = false;
        break;
      }
      result.steps++;
      const ds = (next - done) * length;
      nearestRoot(re + rateRe * ds, im + rateIm * ds, x + rateX * ds, y + rateY * ds, scale);
      if (pick.ratio <= 0.25) {
        const o = pick.index * FORWARD_STRIDE;
        const nre = buffer[o + FORWARD_FIELDS.phiRe] as number, nim = buffer[o + FORWARD_FIELDS.phiIm] as number;
        const nx = buffer[o + FORWARD_FIELDS.x] as number, ny = buffer[o + FORWARD_FIELDS.y] as number;
        if (ds > 0) {
          rateRe = wrapAngle(nre - re) / ds;
          rateIm = (nim - im) / ds;
          rateX = (nx - x) / ds;
          rateY = (ny - y) / ds;
        }
        x = nx;
        y = ny;
        re = nre;
        im = nim;
        t1 = n1;
        t2 = n2;
        done = next;
        observe();
        h = Math.min(2 * h, MAX_STEP / Math.max(length, 1e-300));
      } else {
        h *= 0.5;
        if (h * length < MIN_STEP) result.tracked = false;
      }
    }
    t1 = e1;
    t2 = e2;
    result.phi.push(re);
    if (!result.tracked) break;
  }
  return result;
}
