// Which keys a link may hold: a key the lab does not know, or one given twice, is named in a notice instead of being dropped without a word.
import { notice, type Notice } from './notice';

/** Page options (README: Page options); `bench` is the frame benchmark's switch. */
export const PAGE_KEYS = ['robot', 'preset', 'lang', 'embed', 'hint', 'lock', 'modes', 'panels', 'parent', 'bench'] as const;

/**
 * Notices for the keys of `params` that the lab for `robot` does not read (`labKeys`: robotQueryKeys of its query
 * schema, FIVE_BAR_KEYS or THREE_RRR_KEYS), and for keys given more than once (URLSearchParams reads the first).
 * `pageKeys` are the page options this query may set: all of them in a link, none in a message from a parent page.
 */
export function keyNotices(params: URLSearchParams, robot: string, labKeys: readonly string[], pageKeys: readonly string[]): Notice[] {
  const known = new Set([...labKeys, ...pageKeys]);
  const pageOnly = new Set<string>(PAGE_KEYS.filter((k) => !pageKeys.includes(k)));
  const counts = new Map<string, number>();
  for (const key of params.keys()) counts.set(key, (counts.get(key) ?? 0) + 1);
  const notices: Notice[] = [];
  for (const [key, count] of counts) {
    if (pageOnly.has(key)) notices.push(notice('noticePageOptionByMessage', { key }));
    else if (!known.has(key)) notices.push(notice('noticeUnknownKey', { key, robot }));
    else if (count > 1) notices.push(notice('noticeRepeatedKey', { key, count: String(count), raw: params.get(key) ?? '' }));
  }
  return notices;
}
