// Words of the 3RRR slice view and the cusp loop (issue 11), in both languages: only the lazy part "slice" imports them, so they stay out of the first load.
export const sliceWords = {
  en: {
    slicePanel: 'Joint-space slice (θ1, θ2) at the current θ3: regions numbered by how many real solutions they have, red curves where two solutions meet, black diamonds at cusps',
    goAroundCusp: 'Go around the cusp',
    stopLoop: 'Stop',
    cuspApproach: 'From φ = {phiPress}° straight to the loop’s start, then round. ',
    cuspLoopDone: 
      'Same cranks, another real assembly: root {root} is at φ = {phiTo}°, not {phiFrom}°. det A kept its sign, closest approach to a singularity 1/κ = {inverseKappa} (κ ≈ {kappa}). The red curves are where two other solutions meet.',
    cuspLoopItself: 
      'Root {root} came back as itself (φ = {phiTo}° at the same cranks). det A kept its sign, closest approach to a singularity 1/κ = {inverseKappa} (κ ≈ {kappa}). The cusp exchanges roots {a} (φ = {phiA}°) and {b} (φ = {phiB}°): tap one in the φ plane, go round again.',
    cuspLoopFailed: 'The loop around the cusp did not bring the robot to another real solution without a singularity here.',
    cuspStopped: 'Stopped before the loop was complete: root {root} is at φ = {phi}°.',
    cuspComplex: 'Root {root} is complex here: there is no real robot to take round the cusp. Nothing was changed. Tap a real root in the φ plane, or drag the point of the slice into a shaded region.',
    cuspUnreachable:
      'Root {root} (φ = {phi}°) cannot reach this cusp’s loop by continuity: on the straight move of θ1, θ2 to its start ({t1}°, {t2}°) it {failure} at ({f1}°, {f2}°). Nothing was changed. {detour}',
    cuspFailureMeets: 'meets another solution (det A = 0)',
    cuspFailureComplex: 'turns complex',
    cuspFailureNear: 'comes within |det A| < 0.001 of a singularity',
    cuspDetourTheta1: 'Drag θ1 to {t1}° first, then θ2 to {t2}°: that way it gets there, and the loop can start.',
    cuspDetourTheta2: 'Drag θ2 to {t2}° first, then θ1 to {t1}°: that way it gets there, and the loop can start.',
    cuspDetourNone: 'Drag the point of the slice to the loop’s start another way, round the end of the red curve it meets, or show another root (tap it in the φ plane).',
    cuspMiddle:
      'Root {root} (φ = {phi}° at the loop’s start) is the middle one of the three solutions in the cusp’s horn: whichever way round, it would meet another solution (det A = 0). Nothing was changed. The cusp exchanges the solutions at φ = {phiA}° and {phiB}° there: show one of them (tap it in the φ plane) and go round again.',
    noCuspLoop: 'This slice has no cusp with a loop around it.',
    legendSliceCurve: 'two real solutions meet',
    legendCusp: 'cusp: three solutions meet',
    legendRegions: '0, 2, 4, 6: number of real solutions (lighter = fewer)',
    legendPoint: 'current θ1, θ2 (drag)',
    swapBefore: 'before',
    swapAfter: 'after',
    loopStart: 'start',
    legendLoop: 'the loop around the cusp: its start, direction and the move there (dashed)',
  },
  es: {
    slicePanel: 'Corte del espacio articular (θ1, θ2) al θ3 actual: regiones numeradas según cuántas soluciones reales tienen, curvas rojas donde se juntan dos soluciones, rombos negros en las cúspides',
    goAroundCusp: 'Rodear la cúspide',
    stopLoop: 'Detener',
    cuspApproach: 'Desde φ = {phiPress}° en línea recta al inicio de la vuelta, y alrededor. ',
    cuspLoopDone: 
      'Mismas manivelas, otro montaje real: la raíz {root} está en φ = {phiTo}°, no {phiFrom}°. det A conservó su signo, máxima cercanía a una singularidad 1/κ = {inverseKappa} (κ ≈ {kappa}). Las curvas rojas son donde se juntan otras dos soluciones.',
    cuspLoopItself: 
      'La raíz {root} volvió como ella misma (φ = {phiTo}° con las mismas manivelas). det A conservó su signo, máxima cercanía a una singularidad 1/κ = {inverseKappa} (κ ≈ {kappa}). La cúspide intercambia las raíces {a} (φ = {phiA}°) y {b} (φ = {phiB}°): toque una en el plano φ y dé otra vuelta.',
    cuspLoopFailed: 'La vuelta alrededor de la cúspide no llevó el robot a otra solución real sin singularidad aquí.',
    cuspStopped: 'Detenido antes de completar la vuelta: la raíz {root} está en φ = {phi}°.',
    cuspComplex: 'La raíz {root} es compleja aquí: no hay un robot real que llevar alrededor de la cúspide. No se cambió nada. Toque una raíz real en el plano φ, o arrastre el punto del corte a una región sombreada.',
    cuspUnreachable:
      'La raíz {root} (φ = {phi}°) no puede llegar por continuidad a la vuelta de esta cúspide: en el movimiento recto de θ1, θ2 hasta su inicio ({t1}°, {t2}°) {failure} en ({f1}°, {f2}°). No se cambió nada. {detour}',
    cuspFailureMeets: 'se junta con otra solución (det A = 0)',
    cuspFailureComplex: 'se vuelve compleja',
    cuspFailureNear: 'llega a |det A| < 0,001, junto a una singularidad',
    cuspDetourTheta1: 'Arrastre primero θ1 hasta {t1}° y luego θ2 hasta {t2}°: por ahí llega, y la vuelta puede empezar.',
    cuspDetourTheta2: 'Arrastre primero θ2 hasta {t2}° y luego θ1 hasta {t1}°: por ahí llega, y la vuelta puede empezar.',
    cuspDetourNone: 'Arrastre el punto del corte hasta el inicio de la vuelta por otro camino, rodeando el extremo de la curva roja con la que se junta, o muestre otra raíz (tóquela en el plano φ).',
    cuspMiddle:
      'La raíz {root} (φ = {phi}° en el inicio de la vuelta) es la del medio de las tres soluciones del cuerno de la cúspide: dé la vuelta que dé, se juntaría con otra solución (det A = 0). No se cambió nada. La cúspide intercambia allí las soluciones en φ = {phiA}° y {phiB}°: muestre una de ellas (tóquela en el plano φ) y dé la vuelta otra vez.',
    noCuspLoop: 'Este corte no tiene ninguna cúspide que se pueda rodear.',
    legendSliceCurve: 'se juntan dos soluciones reales',
    legendCusp: 'cúspide: se juntan tres soluciones',
    legendRegions: '0, 2, 4, 6: número de soluciones reales (más claro = menos)',
    legendPoint: 'θ1, θ2 actuales (arrastre)',
    swapBefore: 'antes',
    swapAfter: 'después',
    loopStart: 'inicio',
    legendLoop: 'la vuelta a la cúspide: su inicio, su sentido y el camino hasta allí (a trazos)',
  },
} as const;

export type SliceWords = { [K in keyof (typeof sliceWords)['en']]: string };
