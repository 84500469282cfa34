// Colours and line styles of the paper's figures (yellow = input, magenta = geometry, blue = workspace, red = singular), at WCAG AA contrast on the panel background.

export const palette = {
  background: '#fbfbf7',
  grid: '#e3e5ea',
  axis: '#b7bcc8',
  text: '#2a2f3a',
  /** Tick labels: quieter than text, still 4.5:1 on the panel background. */
  muted: '#5a6275',
  bar: '#1f2a44',
  distal: '#38507a',
  broken: '#b0341e',
  joint: '#ffffff',
  workspace: '#1565c0',
  singular: '#c62828',
  input: '#f5c400',
  inputEdge: '#4d3d00',
  geometry: '#c2185b',
  geometryEdge: '#5e0b2c',
  platform: '#5b8c3a',
  /** 3RRR singularity aid lines (violet, so they are not taken for the red singular curves or the blue workspace). */
  singularAid: '#6a3d9a',
} as const;

/** Solid lines (setLineDash takes an array; one shared empty one instead of a new [] per call). */
export const NO_DASH: readonly number[] = [];
/** Singular curves are dashed so they differ from the solid workspace boundary without colour. */
export const SINGULAR_DASH = [7, 5];
/** Bars of a loop that cannot close are dotted. */
export const BROKEN_DASH = [3, 4];
/** 3RRR singularity aid lines are dashed finer than singular curves. */
export const AID_DASH = [6, 4];
