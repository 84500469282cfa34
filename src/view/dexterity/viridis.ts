// The viridis colour map (perceptually uniform, colour-blind safe) as a 256-entry RGB table and as CSS gradient stops, from nine samples of matplotlib's table.

/** Nine evenly spaced samples of viridis, 0 → 1 (van der Walt & Smith, matplotlib 2015). */
export const VIRIDIS_STOPS = ['#440154', '#472d7b', '#3b528b', '#2c728e', '#21918c', '#28ae80', '#5ec962', '#addc30', '#fde725'] as const;

const channel = (hex: string, at: number): number => parseInt(hex.slice(at, at + 2), 16);

/** 256 RGB triples, linearly interpolated between the stops (the samples are close enough for the eye). */
export const VIRIDIS_TABLE: Uint8Array = (() => {
  const table = new Uint8Array(256 * 3);
  const last = VIRIDIS_STOPS.length - 1;
  for (let i = 0; i < 256; i++) {
    const u = (i / 255) * last;
    const k = Math.min(last - 1, Math.floor(u));
    const f = u - k;
    const a = VIRIDIS_STOPS[k] as string;
    const b = VIRIDIS_STOPS[k + 1] as string;
    for (let c = 0; c < 3; c++) table[3 * i + c] = Math.round(channel(a, 1 + 2 * c) * (1 - f) + channel(b, 1 + 2 * c) * f);
  }
  return table;
})();

/** CSS linear-gradient stops of the same map, for the colour scale. */
export const viridisGradient = (direction: string): string => `linear-gradient(${direction}, ${VIRIDIS_STOPS.join(', ')})`;
