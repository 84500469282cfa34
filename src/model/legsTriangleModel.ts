// What the shared p2 views of a robot whose forward problem is three legs to a rigid triangle (the 3RRR at fixed cranks, the 3-RPR) read and call on its model: the six tracked forward roots, the three joint inputs and the pose (issue 22 S6).
import type { Complex, Pose } from '../core';
import type { Emitter } from './Emitter';
import type { KinematicsMode, LabChange } from './labTypes';

export type Triple<T> = readonly [T, T, T];

/** One forward root as the lab shows it: `slot` is its identity (colour, number) kept by continuity across changes; a real root's pose closes every loop. */
export type TrackedRoot = { slot: number; phi: Complex; real: boolean; pose: Pose };

/**
 * The model the complex φ plane, the joint-space slice and Go around the cusp work on. The joints are the robot's own
 * inputs (3RRR: the crank angles θ1, θ2, θ3 in radians; 3-RPR: the leg lengths ρ1, ρ2, ρ3); the slice is over the
 * first two at the third.
 */
export interface LegsTriangleModel<G> {
  readonly changed: Emitter<LabChange>;
  readonly state: { readonly mode: KinematicsMode; readonly geometry: G };
  /** The six forward roots by slot (forward mode; empty in inverse mode or for a degenerate design). */
  readonly roots: readonly TrackedRoot[];
  readonly chosenSlot: number;
  /** The shown root (null in inverse mode). */
  readonly chosenRoot: TrackedRoot | null;
  /** Shows forward root `slot` (a tap in the complex plane). */
  chooseRoot(slot: number): void;
  /** The joint inputs of the drawn posture. */
  readonly joints: Triple<number>;
  /** Forward input: the chosen root is followed by continuity from the previous joints. */
  setJoints(joints: Triple<number>): void;
}
