// Which of the five-bar's chains cannot reach, as one sentence in the student's language: "Chain 2 cannot reach P.", "Neither chain can reach P." (the 3RRR's sentence comes with its part: src/robots/threeRRR/view/words.ts).
import { fill, type Catalogue } from '../i18n/en';

/** The five-bar's chains that cannot reach the gripper (inverse mode, outside the workspace). */
export function fiveBarUnreachable(text: Catalogue, reaches: readonly [boolean, boolean]): string {
  if (!reaches[0] && !reaches[1]) return text.reachNoneP;
  if (reaches[0] && reaches[1]) return '';
  return fill(text.reachOneP, { chain: reaches[0] ? text.chain2 : text.chain1 });
}
