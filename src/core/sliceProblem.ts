// What a joint-space slice is traced on, for any robot whose forward problem is the legs-to-a-triangle one: its closure over two normalised joint coordinates, the forward roots there, and whether the coordinates wrap.
//
// The 3RRR's slice is over (θ1, θ2) at fixed θ3, a torus of angles; the 3-RPR's over (ρ1, ρ2) at fixed ρ3 within the
// stroke, a box of lengths. The shared tracing works in coordinates (u, v) ∈ [−π, π]² either way: the angles
// themselves, or the box mapped onto that square (so one step rule, one grid and one set of tolerances serve both).

/** A slice of a robot's joint space, in normalised coordinates (u, v) ∈ [−π, π]². */
export type SliceProblem = {
  /** Equal for equal slices: the one-entry memos of the grid and the curves compare it. */
  readonly key: string;
  /** True when (u, v) are angles on the torus; false for a box whose edges u, v = ±π are the ends of the joints' ranges. */
  readonly periodic: boolean;
  /** The closure jet (legsTriangleClosure.ts layout) at (u, v, φ), derivatives in u and v. */
  jet(u: number, v: number, phi: number, out: Float64Array): void;
  /** A lower bound on max over φ of |f| at (u, v) (legsTriangleClosureScale). */
  scale(u: number, v: number): number;
  /** The loop differences' distance from rank one at (u, v, φ) (legsTriangleClosureDegeneracy): < 1e-8 where two assemblies share φ. */
  degeneracy(u: number, v: number, phi: number): number;
  /** The six forward roots at (u, v) into `out` (FORWARD_STRIDE layout): 6, or 0 when degenerate. */
  forwardInto(u: number, v: number, out: Float64Array): number;
};
