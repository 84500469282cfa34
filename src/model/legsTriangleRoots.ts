// Follows the six forward roots of a robot whose forward problem is three legs to a triangle (the 3RRR, the 3-RPR) by continuity, so the chosen assembly mode never jumps to another by itself (issue 3 §2).
//
// Each root keeps a slot (its number and colour). After a change of θ or of the design the new roots are matched to the
// slots: the chosen slot first, to the root nearest its previous φ (complex plane) and G, then the others greedily by
// distance. A change of the joints (θ, or ρ) is taken in steps of at most the solver's step, halved near close roots (issue 11 §3), so the matching
// stays local even in a fast drag and around a cusp. G is part of the distance because with equal distal bars distinct
// assemblies share φ along whole curves of the slice.
// A link rebuilds the slots from the order it carries (rootOrder.ts).
import { FORWARD_FIELDS, FORWARD_STRIDE, wrapAngle, type Complex } from '../core';
import type { TrackedRoot, Triple } from './legsTriangleModel';
import { linkOrder } from './rootOrder';

/** The robot's forward solver, as the tracker calls it. */
export type LegsTriangleSolver<G> = {
  /** The six forward roots at the joints (a, b, c) into `out` (FORWARD_STRIDE layout): 6, or 0 when degenerate. */
  solve: (g: G, a: number, b: number, c: number, out: Float64Array) => number;
  /** Length over which platform distances count like radians of φ (the largest platform or leg length). */
  scale: (g: G) => number;
  /** A change of the joints as followed: angles (the default, wrapAngle) go the short way round; lengths give it as is. */
  turn?: (d: number) => number;
  /** Largest step of any joint between two matchings: 1° of an angle unless given (the 3-RPR: 1/360 of the stroke). */
  step?: (g: G) => number;
};

/** The 3RRR's step: 1° of a crank (radians). */
export const ANGLE_STEP = Math.PI / 180;

/** Smallest step the ambiguity rule halves down to (radians): below it two roots coincide for the solver. */
const MIN_STEP = 1e-7;
/** Cap on the solves of one change, so a pathological jump costs at most a few ms; past it the rest is one step. */
const MAX_SOLVES = 1500;
/** A match is unambiguous when the nearest root is at most this fraction as far as the second nearest. */
const AMBIGUITY = 0.25;

/** Distance in the complex φ plane, with Re φ taken modulo 2π (φ = π and φ = −π are the same assembly). */
export function phiDistance(a: Complex, b: Complex): number {
  return Math.hypot(wrapAngle(a.re - b.re), a.im - b.im);
}

export class RootTracker<G> {
  /** Roots by slot (slot i at index i); empty when the forward problem is degenerate. */
  roots: TrackedRoot[] = [];
  /** The chosen slot. */
  chosen = 0;
  /**
   * Whether the chosen root turned complex while it was followed (it met another one at a singularity), rather than
   * being complex when it was chosen, loaded or solved afresh.
   */
  turnedComplex = false;
  private readonly buffer = new Float64Array(6 * FORWARD_STRIDE);
  /** Last known φ of each slot (re, im), kept through degenerate steps. */
  private readonly slotPhi = new Float64Array(12);
  /** Last known G of each slot (x, y). */
  private readonly slotG = new Float64Array(12);
  /** Length over which G distances count like radians of φ (the largest platform or distal bar). */
  private scale = 1;
  private count = 0;
  /** Whether slotPhi holds a previous solution to match against. */
  private hasSlots = false;
  /** order[s] = index in `buffer` of slot s's root. */
  private readonly order = [0, 1, 2, 3, 4, 5];

  constructor(private readonly solver: LegsTriangleSolver<G>) {}

  /**
   * Solves afresh, the chosen one nearest to `near`. Slots are in the core's order (real roots by φ first), or, given
   * `slotsInLinkOrder` (a link's `roots`), the slot of each root in link order.
   */
  reset(g: G, theta: Triple<number>, near: Complex, slotsInLinkOrder: readonly number[] | null = null): void {
    this.count = this.solver.solve(g, theta[0], theta[1], theta[2], this.buffer);
    this.scale = this.solver.scale(g);
    for (let s = 0; s < 6; s++) this.order[s] = s;
    if (slotsInLinkOrder && this.count === 6) {
      const phis: Complex[] = [];
      for (let j = 0; j < 6; j++) {
        const o = j * FORWARD_STRIDE;
        phis.push({ re: this.buffer[o + FORWARD_FIELDS.phiRe] as number, im: this.buffer[o + FORWARD_FIELDS.phiIm] as number });
      }
      linkOrder(phis).forEach((j, k) => {
        this.order[slotsInLinkOrder[k] ?? k] = j;
      });
    }
    this.hasSlots = false;
    this.publish();
    this.chosen = this.nearestSlot(near);
    this.turnedComplex = false;
  }

  /**
   * Re-solves after the joints moved from `from` to `to` (or only the design changed, when they are equal), following every slot.
   * The steps are halved wherever the chosen root's match is ambiguous (threeRRRFollowRoot's rule): the root nearest its
   * last one must be at most a quarter as far as the second nearest, so each step stays well below the gap to the
   * nearest other root and the chosen root cannot swap with a neighbour however close they come (around a cusp).
   */
  follow(g: G, from: Triple<number>, to: Triple<number>): void {
    const turn = this.solver.turn ?? wrapAngle;
    const d0 = turn(to[0] - from[0]);
    const d1 = turn(to[1] - from[1]);
    const d2 = turn(to[2] - from[2]);
    this.scale = this.solver.scale(g);
    // Followed step by step, so a root that turns real and complex again within one change is caught too.
    let real = this.chosenRoot?.real === true;
    let turned = this.turnedComplex;
    const length = Math.max(Math.abs(d0), Math.abs(d1), Math.abs(d2));
    const longest = length > 0 ? Math.min(1, (this.solver.step?.(g) ?? ANGLE_STEP) / length) : 1;
    let done = 0;
    let h = longest;
    let solves = 0;
    while (done < 1) {
      const next = Math.min(1, done + h);
      const last = next === 1;
      this.count = this.solver.solve(g, last ? to[0] : from[0] + d0 * next, last ? to[1] : from[1] + d1 * next, last ? to[2] : from[2] + d2 * next, this.buffer);
      solves++;
      if (this.count > 0 && this.hasSlots && length > 0) {
        // Past the budget, or where two roots truly coincide (no step makes the match unambiguous), the step is taken as is.
        const ambiguous = this.ambiguity() > AMBIGUITY;
        if (ambiguous && solves < MAX_SOLVES && (h * length) / 2 >= MIN_STEP) {
          h /= 2;
          continue;
        }
      }
      if (this.count > 0) {
        this.match();
        const nowReal = this.buffer[(this.order[this.chosen] as number) * FORWARD_STRIDE + FORWARD_FIELDS.real] === 1;
        turned = !nowReal && (real || turned);
        real = nowReal;
      }
      done = next;
      h = solves >= MAX_SOLVES ? 1 : Math.min(2 * h, longest);
    }
    this.publish();
    this.turnedComplex = this.chosenRoot !== null && turned;
  }

  /** A way back to exactly this tracking state: the same roots in the same slots, the same one chosen. */
  snapshot(): () => void {
    const buffer = this.buffer.slice();
    const slotPhi = this.slotPhi.slice();
    const slotG = this.slotG.slice();
    const order = [...this.order];
    const { count, hasSlots, chosen, roots, turnedComplex } = this;
    return () => {
      this.buffer.set(buffer);
      this.slotPhi.set(slotPhi);
      this.slotG.set(slotG);
      order.forEach((o, s) => {
        this.order[s] = o;
      });
      this.count = count;
      this.hasSlots = hasSlots;
      this.chosen = chosen;
      this.turnedComplex = turnedComplex;
      // publish() always builds a new array, so the one kept here is never changed in place.
      this.roots = roots;
    };
  }

  /** Makes `slot` the chosen root (a tap in the complex plane). */
  choose(slot: number): boolean {
    if (slot < 0 || slot >= this.roots.length || slot === this.chosen) return false;
    this.chosen = slot;
    this.turnedComplex = false;
    return true;
  }

  get chosenRoot(): TrackedRoot | null {
    return this.roots[this.chosen] ?? null;
  }

  private nearestSlot(near: Complex): number {
    let best = 0;
    let bestDistance = Infinity;
    this.roots.forEach((r, i) => {
      const d = phiDistance(r.phi, near);
      if (d < bestDistance) {
        bestDistance = d;
        best = i;
      }
    });
    return best;
  }

  /** For the chosen slot: the distance to the nearest fresh root over that to the second nearest (0 = unambiguous, 1 = a tie). */
  private ambiguity(): number {
    let best = Infinity;
    let second = Infinity;
    for (let j = 0; j < 6; j++) {
      const d = this.distanceTo(this.chosen, j);
      if (d < best) {
        second = best;
        best = d;
      } else if (d < second) second = d;
    }
    return second > 0 ? best / second : 1;
  }

  /** Assigns the freshly solved roots in `buffer` to slots, the chosen slot first. */
  private match(): void {
    const order = this.order;
    if (!this.hasSlots) {
      for (let s = 0; s < 6; s++) order[s] = s;
      this.recordSlots();
      return;
    }
    for (let s = 0; s < 6; s++) order[s] = -1;
    const taken = [false, false, false, false, false, false];
    const assign = (slot: number): void => {
      let best = -1;
      let bestDistance = Infinity;
      for (let j = 0; j < 6; j++) {
        if (taken[j]) continue;
        const d = this.distanceTo(slot, j);
        if (d < bestDistance) {
          bestDistance = d;
          best = j;
        }
      }
      order[slot] = best;
      taken[best] = true;
    };
    assign(this.chosen);
    // Greedy for the rest: repeatedly the closest (slot, root) pair among those left.
    for (let n = 1; n < 6; n++) {
      let bestSlot = -1;
      let bestRoot = -1;
      let bestDistance = Infinity;
      for (let s = 0; s < 6; s++) {
        if (order[s] !== -1) continue;
        for (let j = 0; j < 6; j++) {
          if (taken[j]) continue;
          const d = this.distanceTo(s, j);
          if (d < bestDistance) {
            bestDistance = d;
            bestSlot = s;
            bestRoot = j;
          }
        }
      }
      order[bestSlot] = bestRoot;
      taken[bestRoot] = true;
    }
    this.recordSlots();
  }

  /** Stores each slot's root as the one to match against next. */
  private recordSlots(): void {
    for (let s = 0; s < 6; s++) {
      const o = (this.order[s] as number) * FORWARD_STRIDE;
      this.slotPhi[2 * s] = this.buffer[o + FORWARD_FIELDS.phiRe] as number;
      this.slotPhi[2 * s + 1] = this.buffer[o + FORWARD_FIELDS.phiIm] as number;
      this.slotG[2 * s] = this.buffer[o + FORWARD_FIELDS.x] as number;
      this.slotG[2 * s + 1] = this.buffer[o + FORWARD_FIELDS.y] as number;
    }
    this.hasSlots = true;
  }

  /** Distance of fresh root j from slot's last root, in the complex φ plane (Re φ modulo 2π) and in G (over `scale`). */
  private distanceTo(slot: number, j: number): number {
    const o = j * FORWARD_STRIDE;
    const b = this.buffer;
    return Math.hypot(
      wrapAngle((b[o + FORWARD_FIELDS.phiRe] as number) - (this.slotPhi[2 * slot] as number)),
      (b[o + FORWARD_FIELDS.phiIm] as number) - (this.slotPhi[2 * slot + 1] as number),
      ((b[o + FORWARD_FIELDS.x] as number) - (this.slotG[2 * slot] as number)) / this.scale,
      ((b[o + FORWARD_FIELDS.y] as number) - (this.slotG[2 * slot + 1] as number)) / this.scale,
    );
  }

  /** Builds the slot records from the last solve: slot s is root order[s] of the buffer. */
  private publish(): void {
    if (this.count === 0) {
      this.roots = [];
      return;
    }
    if (!this.hasSlots) this.recordSlots();
    const roots: TrackedRoot[] = [];
    for (let s = 0; s < 6; s++) {
      const o = (this.order[s] as number) * FORWARD_STRIDE;
      const re = this.buffer[o + FORWARD_FIELDS.phiRe] as number;
      roots.push({
        slot: s,
        phi: { re, im: this.buffer[o + FORWARD_FIELDS.phiIm] as number },
        real: this.buffer[o + FORWARD_FIELDS.real] === 1,
        pose: { x: this.buffer[o + FORWARD_FIELDS.x] as number, y: this.buffer[o + FORWARD_FIELDS.y] as number, phi: re },
      });
    }
    this.roots = roots;
  }
}
