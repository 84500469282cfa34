// The five-bar's tools for the shared dexterity and path features (issue 21 "Capabilities"): the loaders of its lazy parts (dexterityPart, also its map worker, and pathTools in this folder, listed in vite.config.ts as fiveBarDexterity and fiveBarPaths), loaded when a feature first needs them.
import { robotTools } from '../../../view/robotKit';
import type { RobotTools } from '../../../view/robotTools';
import type { FiveBarModel } from '../model/FiveBarModel';

export const fiveBarTools = (model: FiveBarModel): RobotTools =>
  robotTools(model, 'fiveBar', false, import.meta.env.DEV ? () => import('./dexterityPart') : null, import.meta.env.DEV ? () => import('./pathTools') : null);
