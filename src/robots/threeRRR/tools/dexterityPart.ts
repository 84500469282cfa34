// Lazy part (threeRRRDexterity): the 3RRR's dexterity tools. In the page it gives the dexterity view its adapter; run as a Web Worker it is the map worker, the shared loop with the 3RRR's kernel (one script, one entry in the first load's list of parts).
import { inWorker } from '../../../view/dexterity/inWorker';
import { runMapWorker } from '../../../view/dexterity/mapWorker';
import { THREE_RRR_MAP_KERNELS } from './mapKernels';

export { dexterityAdapter } from './dexterityTools';

if (inWorker()) runMapWorker(THREE_RRR_MAP_KERNELS);
