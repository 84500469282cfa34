// Named five-bar designs a teacher can link to (preset=…): each is a full, closed starting posture.
import { fiveBarForwardBranch } from '../../../core';
import type { FiveBarInputs } from './fiveBarPosture';
import type { Preset } from '../../../model/preset';

function closed(state: Omit<FiveBarInputs, 'target'>): FiveBarInputs {
  const p = fiveBarForwardBranch(state.geometry, state.theta[0], state.theta[1], state.assemblyMode);
  // Every preset is checked by a unit test to close; the fallback only keeps the type total.
  return { ...state, target: p ?? { x: 0, y: 0 } };
}

const deg = Math.PI / 180;

export const FIVE_BAR_PRESETS: readonly Preset<FiveBarInputs>[] = [
  {
    id: 'default',
    state: closed({ mode: 'fk', geometry: { b: 1, L1: 1, L2: 1.4, L3: 1.4, L4: 1 }, theta: [120 * deg, 60 * deg], assemblyMode: 1, workingModes: [-1, 1] }),
  },
  {
    // The paper's example: a small base with similar bars gives a wide, nearly circular workspace with large singularity-free regions.
    id: 'wide-workspace',
    state: closed({ mode: 'fk', geometry: { b: 0.2, L1: 1, L2: 1.1, L3: 1.1, L4: 1 }, theta: [110 * deg, 70 * deg], assemblyMode: 1, workingModes: [-1, 1] }),
  },
  {
    id: 'asymmetric',
    state: closed({ mode: 'fk', geometry: { b: 1.2, L1: 0.8, L2: 1.5, L3: 1.2, L4: 1 }, theta: [100 * deg, 45 * deg], assemblyMode: 1, workingModes: [-1, 1] }),
  },
];
