// The whole map job the dexterity worker runs per request (grid, 1/κ cells, viridis image, GCI): 256 cells along the longer side, the exact map; 64, the draft of a drag.
import { bench, describe } from 'vitest';
import { computeMap } from '../src/view/dexterity/mapJob';
import { FIVE_BAR_MAP_KERNELS, type FiveBarJointMap, type FiveBarTaskMap } from '../src/robots/fiveBar/tools/mapKernels';
import { THREE_RRR_MAP_KERNELS, type ThreeRRRTaskMap } from '../src/robots/threeRRR/tools/mapKernels';

const KERNELS = { ...FIVE_BAR_MAP_KERNELS, ...THREE_RRR_MAP_KERNELS };

const fiveBar = { b: 1, L1: 1, L2: 1.4, L3: 1.4, L4: 1 };
const threeRRR = { Qx: 2, Rx: 1, Ry: 1.75, h: 0.7, a1: 0.8, b1: 0.8, a2: 0.8, b2: 0.8, a3: 0.8, b3: 0.8 };
let stretch = 0;
/** Each call a slightly different design, as during a drag. */
const next = (): number => (stretch = (stretch + 1) % 50) * 1e-3;

for (const size of [256, 64]) {
  describe(`map job, ${String(size)} cells along the longer side (target for 256: ≤ 30 ms off the main thread)`, () => {
    bench('five-bar task map', () => {
      computeMap(KERNELS, { kind: 'five-bar-task', geometry: { ...fiveBar, L2: 1.4 + next() }, workingModes: [-1, 1], size } satisfies FiveBarTaskMap);
    });
    bench('five-bar joint map', () => {
      computeMap(KERNELS, { kind: 'five-bar-joint', geometry: { ...fiveBar, L2: 1.4 + next() }, assemblyMode: 1, size } satisfies FiveBarJointMap);
    });
    bench('3RRR task map', () => {
      computeMap(KERNELS, { kind: '3rrr-task', geometry: { ...threeRRR, a1: 0.8 + next() }, workingModes: [1, 1, 1], phi: 0.17, size } satisfies ThreeRRRTaskMap);
    });
  });
}
