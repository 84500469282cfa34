// The five-bar's capabilities for the dexterity view (issue 12; issue 21: supplied from the robot's folder, a lazy part loaded with the view): ℓ, the gripper P, κ, the motor torques of a load, the ellipses, and its two maps.
import { fiveBarConditionNumber, fiveBarEllipses, fiveBarJointTorques, type FiveBarGeometry, type Vec2 } from '../../../core';
import { requireClosed } from '../../../model/requireClosed';
import type { DexterityAdapter } from '../../../view/dexterity/types';
import type { FiveBarModel } from '../model/FiveBarModel';
import { FIVE_BAR_MAP_KERNELS, type FiveBarJointMap, type FiveBarTaskMap } from './mapKernels';

/** ℓ: the mean of the four links (issue 12). */
const meanLink = (g: FiveBarGeometry): number => (g.L1 + g.L2 + g.L3 + g.L4) / 4;

/** The adapter over the lab's model; `mapWorker`: the script of its map worker (dexterityPart.ts), or null. */
export function fiveBarDexterity(model: FiveBarModel, mapWorker: string | null): DexterityAdapter {
  /** P, or null while the loop is open. */
  const gripper = (): Vec2 | null => (model.posture.closed ? model.posture.P : null);
  const closedP = requireClosed(gripper, 'the loop is open');
  return {
    characteristicLength: () => meanLink(model.state.geometry),
    gripper,
    kappa: () => {
      const P = gripper();
      const t = model.posture.theta;
      return P ? fiveBarConditionNumber(model.state.geometry, t[0], t[1], P) : null;
    },
    efforts: (load) => {
      const P = gripper();
      const t = model.posture.theta;
      return P ? fiveBarJointTorques(model.state.geometry, t[0], t[1], P, { Fx: load.Fx, Fy: load.Fy }).torques : null;
    },
    ellipses: () => {
      const t = model.posture.theta;
      const e = fiveBarEllipses(model.state.geometry, t[0], t[1], closedP());
      return { velocity: e.velocity, force: e.force, rotationGain: null };
    },
    mapRequests: (size) => {
      const p = model.posture;
      const s = model.state;
      const w = p.workingModes ?? s.workingModes;
      const task: FiveBarTaskMap = { kind: 'five-bar-task', geometry: { ...s.geometry }, workingModes: [w[0], w[1]], size };
      const joint: FiveBarJointMap = { kind: 'five-bar-joint', geometry: { ...s.geometry }, assemblyMode: p.assemblyMode ?? s.assemblyMode, size };
      return { task, joint };
    },
    mapKernels: FIVE_BAR_MAP_KERNELS,
    mapWorker,
    mapsFollowPosture: false,
  };
}
