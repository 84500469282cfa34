// The 3-RPR's capabilities for the dexterity view (issue 22): ℓ the platform's circumradius (κ's length), the gripper B1, κ, the legs' actuator forces for a load with its moment (forces, in the load's unit), the ellipses with the rotation gain, and its map at the current φ.
import { threeRPRConditionNumber, threeRPREllipses, threeRPRLegForces, threeRPRShape, type Pose } from '../../../core';
import { requireClosed } from '../../../model/requireClosed';
import type { DexterityAdapter } from '../../../view/dexterity/types';
import type { ThreeRPRModel } from '../model/ThreeRPRModel';
import { THREE_RPR_MAP_KERNELS, type ThreeRPRTaskMap } from './mapKernels';

/** The adapter over the lab's model; `mapWorker`: the script of its map worker (dexterityPart.ts), or null. */
export function threeRPRDexterity(model: ThreeRPRModel, mapWorker: string | null): DexterityAdapter {
  /** The pose (B1, φ), or null while the legs do not close within their stroke. */
  const pose = (): Pose | null => model.posture.pose;
  const closedPose = requireClosed(pose, 'the legs do not close');
  return {
    // κ's own length (the core's default): the ellipses and the load are drawn in the unit κ is computed in.
    characteristicLength: () => threeRPRShape(model.state.geometry).circumradius,
    gripper: pose,
    kappa: () => {
      const p = pose();
      return p ? threeRPRConditionNumber(model.state.geometry, model.posture.rho, p) : null;
    },
    efforts: (load) => {
      const p = pose();
      return p ? threeRPRLegForces(model.state.geometry, model.posture.rho, p, load).forces : null;
    },
    ellipses: () => {
      const e = threeRPREllipses(model.state.geometry, model.posture.rho, closedPose());
      return { velocity: e.velocity, force: e.force, rotationGain: e.rotationGain };
    },
    mapRequests: (size) => {
      const task: ThreeRPRTaskMap = { kind: '3rpr-task', geometry: { ...model.state.geometry }, phi: model.posture.phi, size };
      return { task, joint: null };
    },
    mapKernels: THREE_RPR_MAP_KERNELS,
    mapWorker,
    // In forward mode the shown root's φ moves with the legs, and the map is drawn at that φ.
    mapsFollowPosture: true,
    legs: true,
  };
}
