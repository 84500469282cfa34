// Link values in plain words: branch signs say what they must be (no "sign(s)"), in both languages.
import { describe, expect, test } from 'vitest';
import { catalogue, formatNotice } from '../../src/i18n';
import { parseSigns } from '../../src/model/queryValues';

const refusal = (key: string, raw: string, count: number, lang: 'en' | 'es'): string => {
  const r = parseSigns(key, raw, count);
  if (r.ok) throw new Error(`${key}=${raw} was taken`);
  return formatNotice(catalogue(lang), r.notice);
};

describe('parseSigns', () => {
  test.each([
    ['asm', 'x', 1, 'asm=x must be + or -'],
    ['asm', '+-', 1, 'asm=+- must be + or -'],
    ['wm', '+', 2, 'wm=+ must be 2 signs, each + or - (such as +-)'],
    ['wm', '+-+-', 3, 'wm=+-+- must be 3 signs, each + or - (such as +-+)'],
  ] as const)('%s=%s (%i) is refused as "%s"', (key, raw, count, message) => {
    expect(refusal(key, raw, count, 'en')).toBe(message);
  });

  test.each([
    ['asm', 'x', 1, 'asm=x debe ser + o -'],
    ['wm', '+', 2, 'wm=+ debe tener 2 signos, cada uno + o - (por ejemplo +-)'],
  ] as const)('in Spanish, %s=%s (%i) is refused as "%s"', (key, raw, count, message) => {
    expect(refusal(key, raw, count, 'es')).toBe(message);
  });

  test.each([
    ['+', 1, [1]],
    [' -', 2, [1, -1]],
    ['-+-', 3, [-1, 1, -1]],
  ] as const)('%j with %i signs is read', (raw, count, signs) => {
    expect(parseSigns('wm', raw, count)).toEqual({ ok: true, value: signs });
  });
});
