// A refused value, as a message id and its values: the model says what was refused, the view says it in the student's language.
import type { MessageKey } from '../i18n/en';
import type { CsvNoticeId } from '../i18n/pathWords';

/** A notice of the catalogue, or one of a CSV file (said by the paths part in its own words, out of the first load). */
export type NoticeId = Extract<MessageKey, `notice${string}`> | CsvNoticeId;
export type Notice = { readonly id: NoticeId; readonly values: Readonly<Record<string, string>> };

export const notice = (id: NoticeId, values: Record<string, string> = {}): Notice => ({ id, values });

/**
 * The notice with the link key `key` said as `label`: the parameter sheet names its rows θ2 and φ, not t2 and phi.
 * A value that is the key, or lists it ("t1=30, t2=400"), is rewritten; nothing else is. With `typed`, the value the
 * sheet sent for that key is quoted as the student typed it ("0,01", "pi/100"), not as the number it sent ("0.01").
 */
export function relabelled(n: Notice, key: string, label: string, typed?: string): Notice {
  const listed = new RegExp(`(^|, )${key.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}=([^,]*)`, 'g');
  const ours = typed !== undefined && n.values.key === key;
  const values: Record<string, string> = {};
  for (const [name, value] of Object.entries(n.values)) {
    values[name] = value === key ? label : name === 'raw' && ours ? typed : value.replace(listed, (_, before: string, v: string) => `${before}${label}=${typed ?? v}`);
  }
  return { id: n.id, values };
}
