// Reading and writing lab state in a URL query: number parsing with ranges, branch signs, and compact formatting.
import type { Sign } from '../core';
import { notice, type Notice } from './notice';

export type Range = { readonly min: number; readonly max: number };

/** A parsed value, or the reason it was refused (shown to the user as a notice). */
export type Parsed<T> = { ok: true; value: T } | { ok: false; notice: Notice };

/** A plain decimal such as 1.5, -.25 or 2e-3: Number() alone would also take 0x5, 0b11 and 0o7. */
const DECIMAL = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;

export function parseNumber(key: string, raw: string, range: Range, unit = ''): Parsed<number> {
  const text = raw.trim();
  const value = DECIMAL.test(text) ? Number(text) : Number.NaN;
  if (!Number.isFinite(value)) return { ok: false, notice: notice('noticeNotNumber', { key, raw }) };
  if (value < range.min || value > range.max) {
    return { ok: false, notice: notice('noticeOutOfRange', { key, raw, min: String(range.min), max: String(range.max), unit }) };
  }
  return { ok: true, value };
}

/**
 * Branch signs such as `+`, `-+`, `+-+`. A literal `+` in a query decodes to a space, so spaces read as `+`.
 */
export function parseSigns(key: string, raw: string, count: number): Parsed<Sign[]> {
  const text = raw.replace(/ /g, '+');
  if (text.length !== count || !/^[+-]+$/.test(text)) {
    if (count === 1) return { ok: false, notice: notice('noticeSign', { key, raw: text }) };
    // An example of the right length, alternating so both signs show: +-, +-+.
    const example = Array.from({ length: count }, (_, i) => (i % 2 === 0 ? '+' : '-')).join('');
    return { ok: false, notice: notice('noticeSigns', { key, raw: text, count: String(count), example }) };
  }
  return { ok: true, value: Array.from(text, (c) => (c === '-' ? -1 : 1)) };
}

/** The items of a comma-separated value, trimmed, blanks left out. */
export const listItems = (raw: string): string[] => raw.split(',').map((item) => item.trim()).filter((item) => item !== '');

/** One of `choices` exactly (`mode=fk`, `view=slice`). */
export function parseChoice<T extends string>(key: string, raw: string, choices: readonly T[]): Parsed<T> {
  const value = choices.find((c) => c === raw);
  return value !== undefined ? { ok: true, value } : { ok: false, notice: notice('noticeChoice', { key, raw, choices: choices.join(', ') }) };
}

/** The value of `key` in `params`: undefined when absent, or when refused (its notice then joins `notices`). */
export function readValue<T>(params: URLSearchParams, key: string, parse: (raw: string) => Parsed<T>, notices: Notice[]): T | undefined {
  const raw = params.get(key);
  if (raw === null) return undefined;
  const parsed = parse(raw);
  if (parsed.ok) return parsed.value;
  notices.push(parsed.notice);
  return undefined;
}

export const formatSigns = (signs: readonly Sign[]): string => signs.map((s) => (s === 1 ? '+' : '-')).join('');

/** Shortest decimal that round-trips to within 1e-9 relative: keeps URLs short but states exact enough. */
export function formatQueryNumber(v: number): string {
  if (Object.is(v, -0)) return '0';
  for (let digits = 4; digits < 17; digits++) {
    const s = Number(v.toFixed(digits));
    if (Math.abs(s - v) <= 1e-10 * Math.max(1, Math.abs(v))) return String(s);
  }
  return String(v);
}

/** "x=1.5, y=1.9": the given values of `keys` as the link wrote them, for a notice (absent keys are left out). */
export function givenValues(params: URLSearchParams, keys: readonly string[]): string {
  return keys.flatMap((k) => {
    const raw = params.get(k);
    return raw === null ? [] : [`${k}=${raw}`];
  }).join(', ');
}

export const degrees = (radians: number): number => (radians * 180) / Math.PI;
export const radians = (deg: number): number => (deg * Math.PI) / 180;

/** Builds a query string leaving `+` and `-` readable (URLSearchParams would write `%2B`). */
export function buildQuery(entries: readonly (readonly [string, string])[]): string {
  return entries.map(([k, v]) => `${encodeURIComponent(k)}=${encodeURIComponent(v).replace(/%2B/g, '+')}`).join('&');
}
