// What every robot's path adapter says alike (issue 21): its id and spec, and its mode read and set on the lab's model.
import type { KinematicsMode } from '../../model/labTypes';
import type { PathRobotSpec } from '../../model/pathRobot';
import type { PathRobot } from './types';

/** A lab model as far as the path tool's mode goes. */
type ModedModel = { readonly state: { readonly mode: KinematicsMode }; setMode: (mode: KinematicsMode) => void };

/** The fields of a path adapter that are the same for every robot: spread it into the robot's own. */
export function pathRobotBase(id: string, spec: PathRobotSpec, model: ModedModel): Pick<PathRobot, 'id' | 'spec' | 'mode' | 'setMode'> {
  return {
    id,
    spec,
    mode: () => model.state.mode,
    setMode: (mode) => {
      model.setMode(mode);
    },
  };
}
