// The 3RRR's capabilities for the dexterity view (issue 12; issue 21: supplied from the robot's folder, a lazy part loaded with the view): ℓ, the platform centre G, κ, the motor torques of a load with its moment, the ellipses with the rotation gain, and its map at the current φ.
import { threeRRRConditionNumber, threeRRREllipses, threeRRRJointTorques, type Pose, type ThreeRRRGeometry } from '../../../core';
import { requireClosed } from '../../../model/requireClosed';
import type { DexterityAdapter } from '../../../view/dexterity/types';
import type { ThreeRRRModel } from '../model/ThreeRRRModel';
import { THREE_RRR_MAP_KERNELS, type ThreeRRRTaskMap } from './mapKernels';

/** ℓ: the mean of the six chain links (issue 12). */
const meanLink = (g: ThreeRRRGeometry): number => (g.a1 + g.b1 + g.a2 + g.b2 + g.a3 + g.b3) / 6;

/** The adapter over the lab's model; `mapWorker`: the script of its map worker (dexterityPart.ts), or null. */
export function threeRRRDexterity(model: ThreeRRRModel, mapWorker: string | null): DexterityAdapter {
  /** The pose (G, φ), or null while the loops are open. */
  const pose = (): Pose | null => (model.posture.closed ? model.posture.pose : null);
  const closedPose = requireClosed(pose, 'the loops are open');
  return {
    characteristicLength: () => meanLink(model.state.geometry),
    gripper: pose,
    kappa: () => {
      const p = pose();
      return p ? threeRRRConditionNumber(model.state.geometry, model.posture.theta, p) : null;
    },
    efforts: (load) => {
      const p = pose();
      return p ? threeRRRJointTorques(model.state.geometry, model.posture.theta, p, load).torques : null;
    },
    ellipses: () => {
      const e = threeRRREllipses(model.state.geometry, model.posture.theta, closedPose());
      return { velocity: e.velocity, force: e.force, rotationGain: e.rotationGain };
    },
    mapRequests: (size) => {
      const p = model.posture;
      const task: ThreeRRRTaskMap = { kind: '3rrr-task', geometry: { ...model.state.geometry }, workingModes: [...(p.workingModes ?? model.state.workingModes)], phi: p.phi, size };
      return { task, joint: null };
    },
    mapKernels: THREE_RRR_MAP_KERNELS,
    mapWorker,
    // In forward mode the shown root's φ moves with the cranks, and the map is drawn at that φ.
    mapsFollowPosture: true,
  };
}
