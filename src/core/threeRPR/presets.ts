// The 3-RPR designs the lab opens with (issue 22 §3): a compact default, the literature's cusp design and its cusp-loop start, as data the lab and the tests share.
import type { ThreeRPRGeometry } from './threeRPR';

/** A named design and its starting posture: leg lengths ρ and the forward root to open on (the real root nearest `phi`). */
export type ThreeRPRPreset = { id: 'default' | 'literature' | 'cusp'; geometry: ThreeRPRGeometry; rho: [number, number, number]; phi: number };

/**
 * Zein, Wenger & Chablat (2008), "Non-singular assembly-mode changing motions for 3-RPR parallel manipulators"
 * (Mechanism and Machine Theory 43), scaled by 1/10 into the lab's units, with the stroke [0.05, 4] that holds all six
 * cusps of its ρ3 = 1.2 slice.
 */
export const THREE_RPR_LITERATURE_GEOMETRY: ThreeRPRGeometry = { A2x: 1.591, A3x: 0, A3y: 1.0, d1: 1.704, d2: 1.654, d3: 2.084, rmin: 0.05, rmax: 4 };

/**
 * The lab's default: the 3RRR default's base (A2 = (2, 0), A3 = (1, 1.75)), a scalene platform of bars about 1 and
 * the stroke [0.2, 2]. At ρ = (1.513, 0.978, 0.76) four of the six assembly modes are real and the one it opens on
 * (B1 ≈ (1.5, 0.2), φ ≈ 70°) is nearly isotropic (κ ≈ 1.45); the workspace at that φ is crossed by type-2 curves and
 * the ρ3 = 0.76 slice has regions of 0, 2 and 4 real solutions and two cusps, each with a loop round it.
 */
export const THREE_RPR_DEFAULT_GEOMETRY: ThreeRPRGeometry = { A2x: 2, A3x: 1, A3y: 1.75, d1: 0.8, d2: 0.7, d3: 0.9, rmin: 0.2, rmax: 2 };

const DEG = Math.PI / 180;

export const THREE_RPR_PRESETS: readonly ThreeRPRPreset[] = [
  { id: 'default', geometry: THREE_RPR_DEFAULT_GEOMETRY, rho: [1.513, 0.978, 0.76], phi: 70 * DEG },
  // Six real assembly modes at the paper's ρ = (14.98, 15.38, 12); opened on the one with φ ≈ 57.4°.
  { id: 'literature', geometry: THREE_RPR_LITERATURE_GEOMETRY, rho: [1.498, 1.538, 1.2], phi: 1.00204 },
  {
    // Next to the cusp (ρ1, ρ2) ≈ (0.6951, 1.4613) of the ρ3 = 1.2 slice (its triple root φ ≈ 61.4°), 8° of the stroke's
    // 2π along its horn's axis: inside the horn, on the outer solution φ ≈ 75.1° that Go around the cusp
    // (threeRPRCuspLoop, radius ≈ 0.088) brings back as the other outer one, φ ≈ 46.2°, real and non-singular throughout.
    id: 'cusp',
    geometry: THREE_RPR_LITERATURE_GEOMETRY,
    // Exactly the loop's start (threeRPRCuspLoop's first point), so the press goes round at once, back to these lengths.
    rho: [0.7770238426430476, 1.4297760130548587, 1.2],
    phi: 1.3107,
  },
];
