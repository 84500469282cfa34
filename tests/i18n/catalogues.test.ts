// Every message has a Spanish translation with the same placeholders, and language choice follows lang= then the browser.
import { describe, expect, test } from 'vitest';
import { dexterityEn, en, type MessageKey } from '../../src/i18n/en';
import { dexterityEs, es } from '../../src/i18n/es';
import { pickLanguage } from '../../src/i18n';
import { shareWords } from '../../src/i18n/shareWords';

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

describe('Spanish words of the share dialog', () => {
  test.each(Object.keys(shareWords.en) as (keyof typeof shareWords.en)[])('%s is translated with the same placeholders', (key) => {
    expect(shareWords.es[key], `shareWords.es.${key}`).toBeTypeOf('string');
    expect(shareWords.es[key]).not.toBe(shareWords.en[key]);
    expect(placeholders(shareWords.es[key])).toEqual(placeholders(shareWords.en[key]));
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
