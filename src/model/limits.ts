// Ranges the labs accept for design parameters, so a drag or a typed value can never make a degenerate robot.

/** Every bar length (L1..L4, h, a_i, b_i), in model units. */
export const LENGTH_RANGE = { min: 0.05, max: 10 } as const;
/** Base offsets that may be zero or negative (b, Qx, Rx, Ry), in model units. */
export const OFFSET_RANGE = { min: -10, max: 10 } as const;
/** Positions typed or restored from a URL (x, y), in model units. */
export const POSITION_RANGE = { min: -50, max: 50 } as const;

/** A bar length the labs accept (NaN is not). */
export const lengthOk = (v: number): boolean => v >= LENGTH_RANGE.min && v <= LENGTH_RANGE.max;
/** A base offset the labs accept (NaN is not). */
export const offsetOk = (v: number): boolean => v >= OFFSET_RANGE.min && v <= OFFSET_RANGE.max;
