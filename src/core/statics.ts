// What every robot's statics gives: the motor torques that hold a load (τ = −Jᵀ·load).

/**
 * Motor torques, counter-clockwise positive, in model length × force units. `unbounded` is true when some torque is
 * ±Infinity: at a type-2 singularity (det A = 0) a load with a component the structure cannot carry (the sign of an
 * infinite torque there is the limit from det A > 0, not physical). A component whose numerator is 0 is 0.
 */
export type JointTorques<T extends number[]> = { torques: T; unbounded: boolean };
