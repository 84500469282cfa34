// Named 3RRR designs a teacher can link to (preset=…), each with a starting posture that the forward kinematics closes.
import { threeRRRForward, threeRRRWorkingModes, type Sign } from '../../../core';
import type { Preset } from '../../../model/preset';
import { THREE_RRR_DEFAULT } from './ThreeRRRModel';
import type { ThreeRRRInputs } from './threeRRRPosture';

const deg = Math.PI / 180;

/** Starts from the real forward solution nearest `phiDeg`, so the preset opens on a closed posture. */
function closedAt(geometry: ThreeRRRInputs['geometry'], thetaDeg: [number, number, number], phiDeg: number): ThreeRRRInputs {
  const theta: [number, number, number] = [thetaDeg[0] * deg, thetaDeg[1] * deg, thetaDeg[2] * deg];
  const real = threeRRRForward(geometry, theta).filter((r) => r.real);
  const root = real.reduce<(typeof real)[number] | undefined>(
    (best, r) => (!best || Math.abs(r.phi.re - phiDeg * deg) < Math.abs(best.phi.re - phiDeg * deg) ? r : best),
    undefined,
  );
  // A unit test checks every preset closes; the fallback only keeps the function total.
  if (!root) return THREE_RRR_DEFAULT;
  const wm = threeRRRWorkingModes(geometry, theta, root.pose);
  return { mode: 'fk', geometry, theta, target: root.pose, rootPhi: root.phi, workingModes: [wm[0], wm[1], wm[2]] as [Sign, Sign, Sign] };
}

/** Equilateral base of side 1 and identical chains. */
const SIX_REAL_DESIGN = { Qx: 1, Rx: 0.5, Ry: 0.866025, h: 0.38, a1: 0.36, b1: 0.59, a2: 0.36, b2: 0.59, a3: 0.36, b3: 0.59 };

export const THREE_RRR_PRESETS: readonly Preset<ThreeRRRInputs>[] = [
  { id: 'default', state: THREE_RRR_DEFAULT },
  {
    // Symmetric: equilateral base of side 1, identical chains; with these cranks all six forward solutions are real
    // (φ ≈ −153°, −73°, −37°, −9°, 19°, 111°), the most the sextic allows (Gosselin & Sefrioui 1991).
    id: 'six-real',
    state: closedAt(SIX_REAL_DESIGN, [15, -178, -15], -9.3),
  },
  {
    // The six-real design at θ3 = 130.67°: its slice has a cusp at (θ1, θ2) ≈ (7.47°, −153.82°). The cranks start inside
    // the cusp's horn, 8° from it along the horn's axis, on the outer solution φ ≈ −61.4° that "Go around the cusp"
    // (threeRRRCuspLoop) brings back as the other outer one, φ ≈ −22.55°, without a singularity (issue 11 §3).
    id: 'cusp',
    state: closedAt(SIX_REAL_DESIGN, [13.508967079386178, -159.06711765358088, 130.67], -61.40170544329945),
  },
];
