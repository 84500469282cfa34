// How forward roots are named in both p2 views of a legs-triangle robot (their colours: rootColours.ts), and the words the shared views need of the robot's catalogue.
import type { TrackedRoot } from '../../model/legsTriangleModel';
import type { Catalogue } from '../../i18n/en';
import { fill } from '../robotKit';

/** The words the shared complex φ plane and slice switch take from the robot's own catalogue (its words.ts, en and es). */
export type LegsTriangleWords = Record<
  'complexPanel' | 'reAxis' | 'imAxis' | 'rootReal' | 'rootComplex' | 'hintTapRoot' | 'showSlice' | 'showComplexPlane' | 'tabComplexPlane',
  string
>;
/** The page's catalogue with those words. */
export type LegsTriangleText = Catalogue & LegsTriangleWords;

export { ROOT_COLOURS, rootColour } from './rootColours';

const DEGREE = 180 / Math.PI;

/** "root 2: φ = 35.2°, real" or "root 3: φ = 12.0° + 48.1°i, complex". */
export function rootName(text: LegsTriangleWords, root: TrackedRoot, format: (v: number, digits: number) => string): string {
  const n = String(root.slot + 1);
  const re = format(root.phi.re * DEGREE, 1);
  if (root.real) return fill(text.rootReal, { n, re });
  const im = root.phi.im * DEGREE;
  return fill(text.rootComplex, { n, re, sign: im < 0 ? '−' : '+', im: format(Math.abs(im), 1) });
}
