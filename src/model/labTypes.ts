// Types every lab model shares: the kinematics mode and the record of what a change touched.

export type KinematicsMode = 'fk' | 'ik';

/** What a model change touched, so views know which layers to redraw. */
export type LabChange = {
  /** Geometry (design parameters) changed: static layers (workspace, singular curves) must be rebuilt. */
  geometry: boolean;
  /** Mode or chosen branch changed: mode-dependent static layers and handle roles must be refreshed. */
  mode: boolean;
  /** Inputs or outputs moved: the robot layer must be redrawn. */
  posture: boolean;
};

export const ALL_CHANGED: LabChange = { geometry: true, mode: true, posture: true };
