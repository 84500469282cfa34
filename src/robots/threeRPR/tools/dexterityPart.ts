// Lazy part (threeRPRDexterity): the 3-RPR's dexterity tools. In the page it gives the dexterity view its adapter; run as a Web Worker it is the map worker, the shared loop with the 3-RPR's kernel.
import { inWorker } from '../../../view/dexterity/inWorker';
import { runMapWorker } from '../../../view/dexterity/mapWorker';
import { THREE_RPR_MAP_KERNELS } from './mapKernels';

import type { DexterityAdapter } from '../../../view/dexterity/types';
import type { ThreeRPRModel } from '../model/ThreeRPRModel';
import { threeRPRDexterity } from './dexterityTools';

/** This part's own script, so the map worker runs the same file (as the 3RRR's dexterity part). */
const OWN_URL = import.meta.env.DEV ? import.meta.url : typeof document === 'undefined' ? null : ((document.currentScript as HTMLScriptElement | null)?.src ?? null);

/** The adapter over the lab's model (the part's export every robot names alike: src/view/robotTools.ts). */
export const dexterityAdapter = (model: ThreeRPRModel): DexterityAdapter => threeRPRDexterity(model, OWN_URL);

if (inWorker()) runMapWorker(THREE_RPR_MAP_KERNELS);
