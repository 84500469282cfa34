// The 3RRR's tools for the shared dexterity and path features (issue 21 "Capabilities"): the load has a moment (its platform turns), and the loaders of its lazy parts (dexterityPart, also its map worker, and pathTools in this folder, listed in vite.config.ts as threeRRRDexterity and threeRRRPaths), loaded when a feature first needs them.
import { robotTools } from '../../../view/robotKit';
import type { RobotTools } from '../../../view/robotTools';
import type { ThreeRRRModel } from '../model/ThreeRRRModel';

export const threeRRRTools = (model: ThreeRRRModel): RobotTools =>
  robotTools(model, 'threeRRR', true, import.meta.env.DEV ? () => import('./dexterityPart') : null, import.meta.env.DEV ? () => import('./pathTools') : null);
