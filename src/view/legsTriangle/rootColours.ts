// How forward roots look in both p2 views: six colour-blind-safe colours (Okabe–Ito) plus a number; no imports, so tests and any part can read them.

/** Okabe & Ito (2008) palette without its yellow (too light on white); every root also carries its number. */
export const ROOT_COLOURS = ['#e69f00', '#56b4e9', '#009e73', '#0072b2', '#d55e00', '#cc79a7'] as const;

export const rootColour = (slot: number): string => ROOT_COLOURS[slot % ROOT_COLOURS.length] ?? '#000000';
