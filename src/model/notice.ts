// A refused value, as a message id and its values: the model says what was refused, the view says it in the student's language.
import type { MessageKey } from '../i18n/en';

export type NoticeId = Extract<MessageKey, `notice${string}`>;
export type Notice = { readonly id: NoticeId; readonly values: Readonly<Record<string, string>> };

export const notice = (id: NoticeId, values: Record<string, string> = {}): Notice => ({ id, values });
