// Words of the 3RRR slice view and the cusp loop (issue 11), in both languages: only the lazy part "slice" imports them, so they stay out of the first load.
export const sliceWords = {
  en: {
    slicePanel: 'Joint-space slice (θ1, θ2) at the current θ3: regions numbered by how many real solutions they have, red curves where two solutions meet, black diamonds at cusps',
    goAroundCusp: 'Go around the cusp',
    cuspLoopDone:
      'Same angles, another real assembly: root {root}, followed all the way, is at φ = {phiTo}°, not {phiFrom}°, and never met a singularity (det A ≠ 0). The red curves crossed are where two other solutions meet.',
    cuspLoopFailed: 'The loop around the cusp did not bring the robot to another real solution without a singularity here.',
    noCuspLoop: 'This slice has no cusp with a loop around it.',
    legendSliceCurve: 'two real solutions meet',
    legendCusp: 'cusp: three solutions meet',
    legendRegions: '0, 2, 4, 6: number of real solutions (lighter = fewer)',
    legendPoint: 'current θ1, θ2 (drag)',
    swapBefore: 'before',
    swapAfter: 'after',
  },
  es: {
    slicePanel: 'Corte del espacio articular (θ1, θ2) al θ3 actual: regiones numeradas según cuántas soluciones reales tienen, curvas rojas donde se juntan dos soluciones, rombos negros en las cúspides',
    goAroundCusp: 'Rodear la cúspide',
    cuspLoopDone:
      'Mismos ángulos, otro montaje real: la raíz {root}, seguida todo el camino, está en φ = {phiTo}°, no {phiFrom}°, y nunca pasó por una singularidad (det A ≠ 0). Las curvas rojas cruzadas son donde se juntan otras dos soluciones.',
    cuspLoopFailed: 'La vuelta alrededor de la cúspide no llevó el robot a otra solución real sin singularidad aquí.',
    noCuspLoop: 'Este corte no tiene ninguna cúspide que se pueda rodear.',
    legendSliceCurve: 'se juntan dos soluciones reales',
    legendCusp: 'cúspide: se juntan tres soluciones',
    legendRegions: '0, 2, 4, 6: número de soluciones reales (más claro = menos)',
    legendPoint: 'θ1, θ2 actuales (arrastre)',
    swapBefore: 'antes',
    swapAfter: 'después',
  },
} as const;

export type SliceWords = { [K in keyof (typeof sliceWords)['en']]: string };
