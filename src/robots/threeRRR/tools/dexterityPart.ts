// Lazy part (threeRRRDexterity): the 3RRR's dexterity tools. In the page it gives the dexterity view its adapter; run as a Web Worker it is the map worker, the shared loop with the 3RRR's kernel (one script, one entry in the first load's list of parts).
import { inWorker } from '../../../view/dexterity/inWorker';
import { runMapWorker } from '../../../view/dexterity/mapWorker';
import { THREE_RRR_MAP_KERNELS } from './mapKernels';

import type { DexterityAdapter } from '../../../view/dexterity/types';
import type { ThreeRRRModel } from '../model/ThreeRRRModel';
import { threeRRRDexterity } from './dexterityTools';

/**
 * This part's own script, so the map worker runs the same file: in a build its classic script (read while it runs,
 * as the slice part does), in dev its module (a module worker).
 */
const OWN_URL = import.meta.env.DEV ? import.meta.url : typeof document === 'undefined' ? null : ((document.currentScript as HTMLScriptElement | null)?.src ?? null);

/** The adapter over the lab's model (the part's export every robot names alike: src/view/robotTools.ts). */
export const dexterityAdapter = (model: ThreeRRRModel): DexterityAdapter => threeRRRDexterity(model, OWN_URL);

if (inWorker()) runMapWorker(THREE_RRR_MAP_KERNELS);
