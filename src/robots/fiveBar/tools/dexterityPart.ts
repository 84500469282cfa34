// Lazy part (fiveBarDexterity): the five-bar's dexterity tools. In the page it gives the dexterity view its adapter; run as a Web Worker it is the map worker, the shared loop with the five-bar's kernels (one script, one entry in the first load's list of parts).
import { inWorker } from '../../../view/dexterity/inWorker';
import { runMapWorker } from '../../../view/dexterity/mapWorker';
import { FIVE_BAR_MAP_KERNELS } from './mapKernels';

export { dexterityAdapter } from './dexterityTools';

if (inWorker()) runMapWorker(FIVE_BAR_MAP_KERNELS);
