// Chooses the language (lang= or the browser's) and gives its catalogue, falling back to English key by key.
import type { Language } from '../model/pageOptions';
import type { Notice, NoticeId } from '../model/notice';
import { en, fill, type Catalogue } from './en';
import { es } from './es';

const catalogues: Record<Language, Partial<Catalogue>> = { en, es };

export function catalogue(lang: Language): Catalogue {
  return completeCatalogue(catalogues[lang]);
}

/** A translation completed key by key from English (the page loads the Spanish one as a lazy part and uses this). */
export function completeCatalogue(translation: Partial<Catalogue>): Catalogue {
  return { ...en, ...translation };
}

/** The explicit choice, else the first browser language we have, else English. */
export function pickLanguage(explicit: Language | null, browserLanguages: readonly string[]): Language {
  if (explicit) return explicit;
  for (const tag of browserLanguages) {
    const base = tag.toLowerCase().split('-')[0];
    if (base === 'es' || base === 'en') return base;
  }
  return 'en';
}

/** What a message repeats of a value it quotes: enough to recognise it, never a wall of digits across a phone. */
const QUOTED_LENGTH = 80;
const shortened = (value: string): string => (value.length > QUOTED_LENGTH ? `${value.slice(0, QUOTED_LENGTH - 1)}…` : value);

/**
 * A refused value in words of the catalogue, or of `words` (a lazy part's own notices, e.g. a CSV file's); quoted
 * values shortened: a link or a typed value may be any length. A quote stays as it was written (a link's "L1=0.01");
 * the lab's own numbers, the range's ends, take the language's decimal mark ("0,05…10").
 */
export function formatNotice(text: Catalogue, n: Notice, words?: Readonly<Partial<Record<NoticeId, string>>>): string {
  const values: Record<string, string> = {};
  for (const [key, value] of Object.entries(n.values)) values[key] = shortened(key === 'min' || key === 'max' ? value.replace('.', text.decimalMark) : value);
  return fill(words?.[n.id] ?? (text as Partial<Record<NoticeId, string>>)[n.id] ?? n.id, values);
}

/** Short names keep the tools row on one line on a phone; the select itself is labelled "Language". */
export const LANGUAGE_NAMES: Record<Language, string> = { en: 'EN', es: 'ES' };
