// The 3-RPR's tools for the shared dexterity and path features (issue 22): the load has a moment (its platform turns), and the loaders of its lazy parts (dexterityPart, also its map worker, and pathTools, listed in vite.config.ts as threeRPRDexterity and threeRPRPaths).
import { robotTools } from '../../../view/robotKit';
import type { RobotTools } from '../../../view/robotTools';
import type { ThreeRPRModel } from '../model/ThreeRPRModel';

export const threeRPRTools = (model: ThreeRPRModel): RobotTools =>
  robotTools(model, 'threeRPR', true, import.meta.env.DEV ? () => import('./dexterityPart') : null, import.meta.env.DEV ? () => import('./pathTools') : null);
