// The `view` URL key of a robot whose p2 shows the complex φ plane or the joint-space slice (the 3RRR, the 3-RPR; issue 11 §2).
import type { Notice } from './notice';
import { parseChoice, readValue } from './queryValues';

/** What p2 shows in forward mode: the complex φ plane or the joint-space slice (issue 11 §2). */
export type P2View = 'complex' | 'slice';
const P2_VIEWS: readonly P2View[] = ['complex', 'slice'];

/** The `view` key: p2's view, or undefined (absent, or refused with a notice in `notices`). */
export function parseP2View(params: URLSearchParams, notices: Notice[]): P2View | undefined {
  return readValue(params, 'view', (raw) => parseChoice('view', raw, P2_VIEWS), notices);
}
