// The 3-RPR's dexterity map (issue 22), as the shared map job runs it: p1's over the constant-orientation workspace of B1 at φ (three annuli). DOM-free: its map worker part runs it too.
import { arcsBounds, threeRPRDexterityMap, threeRPRWorkspace, type ThreeRPRGeometry } from '../../../core';
import { fittedGrid, mapKernel, type MapKernels } from '../../../view/dexterity/mapJob';

/** p1's map: the task space of B1 at orientation φ (a prismatic leg has one inverse solution: no working modes). */
export type ThreeRPRTaskMap = { kind: '3rpr-task'; geometry: ThreeRPRGeometry; phi: number; size: number };

export const THREE_RPR_MAP_KERNELS: MapKernels = {
  '3rpr-task': mapKernel<ThreeRPRTaskMap>({
    grid: (r, size) => fittedGrid(arcsBounds(threeRPRWorkspace(r.geometry, r.phi)), size),
    fill: (r, band, out) => {
      threeRPRDexterityMap(r.geometry, r.phi, band, out);
    },
  }),
};
