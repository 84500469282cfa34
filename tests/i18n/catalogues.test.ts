// Every message has a Spanish translation with the same placeholders, and language choice follows lang= then the browser.
import { describe, expect, test } from 'vitest';
import { dexterityEn, en, shareEn, sheetHintEn, type MessageKey } from '../../src/i18n/en';
import { dexterityEs, es, shareEs, sheetHintEs } from '../../src/i18n/es';
import { catalogue, formatNotice, pickLanguage } from '../../src/i18n';
import { LENGTH_RANGE } from '../../src/model/limits';
import { parseNumber } from '../../src/model/queryValues';

const placeholders = (s: string): string[] => [...s.matchAll(/\{(\w+)\}/g)].map((m) => m[1] ?? '').sort();

describe('Spanish catalogue', () => {
  test.each(Object.keys(en) as MessageKey[])('%s is translated with the same placeholders', (key) => {
    const translated = es[key];
    expect(translated, `es.${key}`).toBeTypeOf('string');
    expect(placeholders(translated ?? '')).toEqual(placeholders(en[key]));
  });
  test('has no keys English lacks', () => {
    expect(Object.keys(es).filter((k) => !(k in en))).toEqual([]);
  });
});

describe('Spanish words of the dexterity part', () => {
  test.each(Object.keys(dexterityEn) as (keyof typeof dexterityEn)[])('%s is translated with the same placeholders', (key) => {
    expect(dexterityEs[key], `dexterityEs.${key}`).toBeTypeOf('string');
    expect(dexterityEs[key]).not.toBe(dexterityEn[key]);
    expect(placeholders(dexterityEs[key])).toEqual(placeholders(dexterityEn[key]));
  });
});

describe('Spanish words of the share part', () => {
  test.each(Object.keys(shareEn) as (keyof typeof shareEn)[])('%s is translated with the same placeholders', (key) => {
    expect(shareEs[key], `shareEs.${key}`).toBeTypeOf('string');
    expect(shareEs[key]).not.toBe(shareEn[key]);
    expect(placeholders(shareEs[key])).toEqual(placeholders(shareEn[key]));
  });
  test('has no keys English lacks', () => {
    expect(Object.keys(shareEs).filter((k) => !(k in shareEn))).toEqual([]);
  });
});

describe('decimal marks (issue 20 §5)', () => {
  test('the Values sheet hint says how a plain number and an expression write decimals, in both languages', () => {
    expect(sheetHintEn).toContain('(1.2, or 1,2)');
    expect(sheetHintEn).toContain('in an expression “.” is the decimal mark and “,” separates arguments');
    expect(sheetHintEs).toContain('con coma o con punto (1,2 o 3.1416)');
    expect(sheetHintEs).toContain('en una expresión el punto es el separador decimal y la coma separa argumentos');
    // Both still say how angles are read.
    for (const hint of [sheetHintEn, sheetHintEs]) expect(hint).toContain('atan2');
  });

  test("a range's ends take the language's decimal mark; the link's own text is quoted as it was written", () => {
    const r = parseNumber('L1', '0.01', LENGTH_RANGE, '');
    if (r.ok) throw new Error('0.01 was taken');
    expect(formatNotice(catalogue('en'), r.notice)).toBe('L1=0.01 is outside 0.05…10');
    expect(formatNotice(catalogue('es'), r.notice)).toBe('L1=0.01 está fuera de 0,05…10');
  });
});

describe('pickLanguage', () => {
  test.each([
    [null, ['es-MX', 'en'], 'es'],
    [null, ['fr-FR', 'en-GB'], 'en'],
    [null, ['de'], 'en'],
    ['en', ['es-ES'], 'en'],
    ['es', [], 'es'],
  ] as const)('explicit %s with browser %j gives %s', (explicit, browser, expected) => {
    expect(pickLanguage(explicit, browser)).toBe(expected);
  });
});
