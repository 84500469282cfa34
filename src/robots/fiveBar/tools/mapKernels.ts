// The five-bar's dexterity maps (issue 12), as the shared map job runs them (issue 21): p1's over the workspace in the chosen working modes, p2's over the (θ1, θ2) square in the chosen assembly mode. DOM-free: its map worker part runs them too.
import { arcsBounds, fiveBarDexterityMap, fiveBarJointDexterityMap, fiveBarWorkspace, type FiveBarGeometry, type Sign } from '../../../core';
import { fittedGrid, mapKernel, type MapKernels } from '../../../view/dexterity/mapJob';

/** p1's map: the task space, working modes fixed. */
export type FiveBarTaskMap = { kind: 'five-bar-task'; geometry: FiveBarGeometry; workingModes: readonly [Sign, Sign]; size: number };
/** p2's map: the joint space (θ1, θ2) ∈ [−π, π]², assembly mode fixed. */
export type FiveBarJointMap = { kind: 'five-bar-joint'; geometry: FiveBarGeometry; assemblyMode: Sign; size: number };

export const FIVE_BAR_MAP_KERNELS: MapKernels = {
  'five-bar-task': mapKernel<FiveBarTaskMap>({
    grid: (r, size) => fittedGrid(arcsBounds(fiveBarWorkspace(r.geometry)), size),
    fill: (r, band, out) => {
      fiveBarDexterityMap(r.geometry, r.workingModes, band, out);
    },
  }),
  'five-bar-joint': mapKernel<FiveBarJointMap>({
    grid: (_r, size) => ({ xMin: -Math.PI, xMax: Math.PI, yMin: -Math.PI, yMax: Math.PI, columns: size, rows: size }),
    fill: (r, band, out) => {
      fiveBarJointDexterityMap(r.geometry, r.assemblyMode, band, out);
    },
  }),
};
