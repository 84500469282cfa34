// Which chains cannot reach, as one sentence in the student's language: "Chain 2 cannot reach P.", "Neither chain can reach P.", "None of the three chains…".
import { fill, type Catalogue } from '../i18n/en';

/** The five-bar's chains that cannot reach the gripper (inverse mode, outside the workspace). */
export function fiveBarUnreachable(text: Catalogue, reaches: readonly [boolean, boolean]): string {
  if (!reaches[0] && !reaches[1]) return text.reachNoneP;
  if (reaches[0] && reaches[1]) return '';
  return fill(text.reachOneP, { chain: reaches[0] ? text.chain2 : text.chain1 });
}

/** The 3RRR's chains that cannot reach their platform vertex (inverse mode, outside the workspace). */
export function threeRRRUnreachable(text: Catalogue, reaches: readonly [boolean, boolean, boolean]): string {
  const names = [text.chain1, text.chain2, text.chain3].filter((_, i) => !reaches[i]);
  if (names.length === 3) return text.reachNonePlatform;
  if (names.length === 0) return '';
  const chains = names.length === 2 ? fill(text.chainsAnd, { first: names[0] ?? '', second: names[1] ?? '' }) : (names[0] ?? '');
  return fill(text.reachSomePlatform, { chains });
}
