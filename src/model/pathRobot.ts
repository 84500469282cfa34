// What the path tool's model code (CSV columns, the `path` link value, the plots) needs to know of a robot (issue 21): its joint variables, whether its pose has an orientation φ, its branch labels and an example value. Each robot's path tools supply one (src/robots/<robot>/tools/pathTools.ts).

/** One joint variable (an input): its plot key and label, its CSV column, and its unit (an angle in degrees, or a length). */
export type PathJoint = { key: string; label: string; column: string; unit: 'deg' | 'length' };

/** A branch label of a sample, as the CSV writes it: the five-bar's assembly mode, the chains' working modes. */
export type PathBranchLabel = 'assembly_mode' | 'working_modes';

export type PathRobotSpec = {
  /** The inputs, in order: a forward path's ends, a sample's `theta`, the CSV's joint columns, the inverse-mode plots. */
  joints: readonly PathJoint[];
  /** The pose has an orientation φ: task paths may turn it (`~phi_`), the CSV has `phi_deg`, the plots and the bar show it. */
  orientation: boolean;
  /** The branch label columns of the CSV, in order. */
  labels: readonly PathBranchLabel[];
  /** A `path` value the notice gives as an example of what the robot reads. */
  example: string;
  /** How far a new forward path moves each input (radians for an angle, model units for a length). */
  jointDelta: number;
};

/** Crank angles θ1…θn as joint variables (degrees in the CSV): the robots whose inputs are turning joints. */
export const crankJoints = (count: number): PathJoint[] =>
  Array.from({ length: count }, (_, i) => ({ key: `theta${String(i + 1)}`, label: `θ${String(i + 1)}`, column: `theta${String(i + 1)}_deg`, unit: 'deg' }));

/** A new forward path turns each crank this far (radians). */
const CRANK_PATH_TURN = (40 * Math.PI) / 180;

/** The spec of a robot whose inputs are `count` cranks: angle columns, a new forward path turning each crank 40°. */
export const crankPathSpec = (count: number, orientation: boolean, labels: readonly PathBranchLabel[], example: string): PathRobotSpec => ({
  joints: crankJoints(count),
  orientation,
  labels,
  example,
  jointDelta: CRANK_PATH_TURN,
});

/** The pose columns of the CSV: x, y (P or the platform's point), and φ in degrees for a robot with an orientation. */
export const pathPoseColumns = (spec: PathRobotSpec): string[] => (spec.orientation ? ['x', 'y', 'phi_deg'] : ['x', 'y']);

/** The joint columns of the CSV. */
export const pathJointColumns = (spec: PathRobotSpec): string[] => spec.joints.map((j) => j.column);
