// Words of the 3-RPR's joint-space slice (ρ1, ρ2) at ρ3 and its cusp loop (issue 22 §2), in both languages: the 3RRR's (src/i18n/sliceWords.ts) said of leg lengths; only the lazy part "threeRPRSlice" imports them.
import type { SliceWords } from '../../../i18n/sliceWords';

export const threeRPRSliceWords: { en: SliceWords; es: SliceWords } = {
  en: {
    slicePanel: 'Joint-space slice (ρ1, ρ2) at the current ρ3, over the legs’ stroke: regions numbered by how many real solutions they have, red curves where two solutions meet, black diamonds at cusps',
    goAroundCusp: 'Go around the cusp',
    stopLoop: 'Stop',
    cuspLoopDoneMoved:
      'Root {root}, from φ = {phiPress}° straight to the ring and round: same leg lengths, another real assembly, φ = {phiTo}°, not {phiFrom}°. det A kept its sign, closest approach to a singularity 1/κ = {inverseKappa} (κ ≈ {kappa}).',
    cuspLoopDone:
      'Same leg lengths, another real assembly: root {root} is at φ = {phiTo}°, not {phiFrom}°. det A kept its sign, closest approach to a singularity 1/κ = {inverseKappa} (κ ≈ {kappa}). The red curves are where two other solutions meet.',
    cuspLoopItself:
      'Root {root} came back as itself (φ = {phiTo}°): det A kept its sign, closest approach to a singularity 1/κ = {inverseKappa} (κ ≈ {kappa}). The cusp exchanges roots {a} (φ = {phiA}°) and {b} (φ = {phiB}°): tap one, go again.',
    cuspLoopItselfMoved:
      'Root {root}, from φ = {phiPress}° straight to the ring and round, came back as itself (φ = {phiTo}°): det A kept its sign, 1/κ ≥ {inverseKappa} (κ ≤ {kappa}). The cusp exchanges roots {a} (φ = {phiA}°) and {b} (φ = {phiB}°).',
    cuspLoopFailed: 'The loop around the cusp did not bring the robot to another real solution without a singularity here.',
    cuspStopped: 'Stopped before the loop was complete: root {root} is at φ = {phi}°.',
    cuspComplex: 'Nothing moved: root {root} is complex here, there is no real robot to take round. Tap a real root, or drag the point into a shaded region.',
    cuspUnreachable: 'Nothing moved: root {root} {failure} at the cross, on the straight way (dashed) to the loop’s start. {detour}',
    cuspFailureMeets: 'would meet another solution (det A = 0)',
    cuspFailureComplex: 'would turn complex',
    cuspFailureNear: 'would come within |det A| < 0.001 of a singularity',
    cuspDetourTheta1: 'Drag ρ1 to {t1} first, then ρ2 to {t2}.',
    cuspDetourTheta2: 'Drag ρ2 to {t2} first, then ρ1 to {t1}.',
    cuspDetourNone: 'Drag round that red curve to the ring, or tap another root.',
    cuspMiddle:
      'Nothing moved: root {root} is the middle one of the horn’s three solutions and would meet another (det A = 0) either way round. The cusp exchanges those at φ = {phiA}° and {phiB}°: tap one, then go round.',
    noCuspLoop: 'This slice has no cusp with a loop around it within the stroke.',
    legendSliceCurve: 'two real solutions meet',
    legendCusp: 'cusp: three solutions meet',
    legendRegions: '0, 2, 4, 6: number of real solutions (lighter = fewer)',
    legendPoint: 'current ρ1, ρ2 (drag)',
    swapBefore: 'before',
    swapAfter: 'after',
    loopStart: 'start',
    legendLoop: 'the loop around the cusp: its start, direction and the move there (dashed)',
  },
  es: {
    slicePanel: 'Corte del espacio articular (ρ1, ρ2) al ρ3 actual, dentro de la carrera de las patas: regiones numeradas según cuántas soluciones reales tienen, curvas rojas donde se juntan dos soluciones, rombos negros en las cúspides',
    goAroundCusp: 'Rodear la cúspide',
    stopLoop: 'Detener',
    cuspLoopDoneMoved:
      'La raíz {root}, desde φ = {phiPress}° en línea recta al anillo y alrededor: mismas longitudes de las patas, otro montaje real, φ = {phiTo}°, no {phiFrom}°. det A conservó su signo, máxima cercanía a una singularidad 1/κ = {inverseKappa} (κ ≈ {kappa}).',
    cuspLoopDone:
      'Mismas longitudes de las patas, otro montaje real: raíz {root} en φ = {phiTo}°, no {phiFrom}°. det A conservó su signo, máxima cercanía a una singularidad 1/κ = {inverseKappa} (κ ≈ {kappa}). En las curvas rojas se juntan otras dos soluciones.',
    cuspLoopItself:
      'La raíz {root} volvió como ella misma (φ = {phiTo}°): det A conservó su signo, máxima cercanía a una singularidad 1/κ = {inverseKappa} (κ ≈ {kappa}). La cúspide intercambia las raíces {a} (φ = {phiA}°) y {b} (φ = {phiB}°): toque una y dé otra vuelta.',
    cuspLoopItselfMoved:
      'La raíz {root}, desde φ = {phiPress}° en línea recta al anillo y alrededor, volvió como ella misma (φ = {phiTo}°): det A conservó su signo, 1/κ ≥ {inverseKappa} (κ ≤ {kappa}). La cúspide intercambia las raíces {a} (φ = {phiA}°) y {b} (φ = {phiB}°).',
    cuspLoopFailed: 'La vuelta alrededor de la cúspide no llevó el robot a otra solución real sin singularidad aquí.',
    cuspStopped: 'Detenido antes de completar la vuelta: la raíz {root} está en φ = {phi}°.',
    cuspComplex: 'No se movió nada: la raíz {root} es compleja aquí, no hay un robot real que llevar alrededor. Toque una raíz real, o arrastre el punto a una región sombreada.',
    cuspUnreachable: 'No se movió nada: la raíz {root} {failure} en la cruz, en el camino recto (a trazos) al inicio de la vuelta. {detour}',
    cuspFailureMeets: 'se juntaría con otra solución (det A = 0)',
    cuspFailureComplex: 'se volvería compleja',
    cuspFailureNear: 'llegaría a |det A| < 0,001, junto a una singularidad',
    cuspDetourTheta1: 'Arrastre primero ρ1 hasta {t1} y luego ρ2 hasta {t2}.',
    cuspDetourTheta2: 'Arrastre primero ρ2 hasta {t2} y luego ρ1 hasta {t1}.',
    cuspDetourNone: 'Arrastre rodeando esa curva roja hasta el anillo, o toque otra raíz.',
    cuspMiddle:
      'No se movió nada: la raíz {root} es la del medio de las tres soluciones del cuerno y se juntaría con otra (det A = 0) en cualquier sentido. La cúspide intercambia las de φ = {phiA}° y {phiB}°: toque una y dé la vuelta.',
    noCuspLoop: 'Este corte no tiene ninguna cúspide que se pueda rodear dentro de la carrera.',
    legendSliceCurve: 'se juntan dos soluciones reales',
    legendCusp: 'cúspide: se juntan tres soluciones',
    legendRegions: '0, 2, 4, 6: número de soluciones reales (más claro = menos)',
    legendPoint: 'ρ1, ρ2 actuales (arrastre)',
    swapBefore: 'antes',
    swapAfter: 'después',
    loopStart: 'inicio',
    legendLoop: 'la vuelta a la cúspide: su inicio, su sentido y el camino hasta allí (a trazos)',
  },
};
