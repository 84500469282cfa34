// Named 3-RPR designs a teacher can link to (preset=…): the core's default, literature and cusp designs (issue 22 §3), each opened on the real forward root nearest its φ.
import { threeRPRForward, THREE_RPR_PRESETS, type ThreeRPRPreset } from '../../../core';
import type { ThreeRPRInputs } from './threeRPRPosture';

export type Preset<T> = { id: string; state: T };

/** A forward-mode state at the preset's lengths, on its real root nearest its φ (every preset has one: the tests check). */
export function closedPreset(p: ThreeRPRPreset): ThreeRPRInputs {
  const roots = threeRPRForward(p.geometry, p.rho).filter((r) => r.real);
  const gap = (phi: number): number => Math.abs(Math.atan2(Math.sin(phi - p.phi), Math.cos(phi - p.phi)));
  const best = roots.reduce<(typeof roots)[number] | undefined>((b, r) => (b && gap(b.pose.phi) <= gap(r.pose.phi) ? b : r), undefined);
  const target = best?.pose ?? { x: 0, y: 0, phi: p.phi };
  return { mode: 'fk', geometry: p.geometry, rho: p.rho, target, rootPhi: { re: target.phi, im: 0 } };
}

/** In the order of the design menu: the lab's default first. */
export const THREE_RPR_LAB_PRESETS: readonly Preset<ThreeRPRInputs>[] = THREE_RPR_PRESETS.map((p) => ({ id: p.id, state: closedPreset(p) }));
