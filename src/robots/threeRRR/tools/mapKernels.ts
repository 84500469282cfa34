// The 3RRR's dexterity map (issue 12), as the shared map job runs it (issue 21): p1's over the constant-orientation workspace at φ in the chosen working modes. DOM-free: its map worker part runs it too.
import { arcsBounds, threeRRRDexterityMap, threeRRRWorkspace, type ThreeRRRGeometry, type ThreeRRRWorkingModes } from '../../../core';
import { fittedGrid, mapKernel, type MapKernels } from '../../../view/dexterity/mapJob';

/** p1's map: the task space of G at orientation φ, working modes fixed. */
export type ThreeRRRTaskMap = { kind: '3rrr-task'; geometry: ThreeRRRGeometry; workingModes: ThreeRRRWorkingModes; phi: number; size: number };

export const THREE_RRR_MAP_KERNELS: MapKernels = {
  '3rrr-task': mapKernel<ThreeRRRTaskMap>({
    grid: (r, size) => fittedGrid(arcsBounds(threeRRRWorkspace(r.geometry, r.phi)), size),
    fill: (r, band, out) => {
      threeRRRDexterityMap(r.geometry, r.phi, r.workingModes, band, out);
    },
  }),
};
