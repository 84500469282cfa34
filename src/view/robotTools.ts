// What a robot hands the shared dexterity and path features (issue 21 "Capabilities"): a fact the first load needs, and loaders of its adapters, which live in the robot's own folder (src/robots/<robot>/tools/) as lazy parts loaded when a feature first needs them.
import type { DexterityAdapter } from './dexterity/types';
import { loadNamedPart } from './lazyParts';
import type { PathRobot } from './paths/types';

export type RobotTools = {
  /**
   * The load has a moment M besides the force (a platform that turns): the `load` key's third value, the dial and the
   * rotation gauge. Known before the part loads: the link keys depend on it.
   */
  withMoment: boolean;
  /** The robot's dexterity adapter (κ, statics, ellipses, map requests and kernels), its part loaded once. */
  dexterity: () => Promise<DexterityAdapter>;
  /** The robot's path adapter (posture, tracked paths, its columns and link example), its part loaded once. */
  paths: () => Promise<PathRobot>;
};

/** A robot's dexterity tools part (src/robots/<robot>/tools/dexterityPart.ts): its adapter over the lab's model; run as a worker, its map worker. */
export type DexterityToolsPart<M> = { dexterityAdapter: (model: M) => DexterityAdapter };
/** A robot's path tools part (src/robots/<robot>/tools/pathTools.ts): its adapter over the lab's model. */
export type PathToolsPart<M> = { pathRobot: (model: M) => PathRobot };

/**
 * The tools of robot `robot` (the prefix of its parts' names in vite.config.ts: `<robot>Dexterity`, `<robot>Paths`)
 * over `model`. `dexterity` and `paths` import the parts' sources in dev: pass `import.meta.env.DEV ? () => import(…) :
 * null`, which a build folds to null (lazyParts.ts, loadNamedPart).
 */
export function robotTools<M>(
  model: M,
  robot: string,
  withMoment: boolean,
  dexterity: (() => Promise<DexterityToolsPart<M>>) | null,
  paths: (() => Promise<PathToolsPart<M>>) | null,
): RobotTools {
  return {
    withMoment,
    dexterity: () => loadNamedPart(`${robot}Dexterity`, dexterity).then((part) => part.dexterityAdapter(model)),
    paths: () => loadNamedPart(`${robot}Paths`, paths).then((part) => part.pathRobot(model)),
  };
}
