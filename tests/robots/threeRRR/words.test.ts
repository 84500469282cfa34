// The 3RRR's own words (its lazy part's): every one translated with the same placeholders, picked by the page's language, and the chains that cannot reach said as one sentence ("None of the three chains", never "All ... cannot").
import { describe, expect, test } from 'vitest';
import { catalogue } from '../../../src/i18n';
import { threeRRREn, threeRRREs, threeRRRText, threeRRRUnreachable } from '../../../src/robots/threeRRR/view/words';

const placeholders = (s: string): string[] => [...s.matchAll(/\{(\w+)\}/g)].map((m) => m[1] ?? '').sort();

describe('Spanish words of the 3RRR part', () => {
  test.each(Object.keys(threeRRREn) as (keyof typeof threeRRREn)[])('%s is translated with the same placeholders', (key) => {
    expect(threeRRREs[key], `threeRRREs.${key}`).toBeTypeOf('string');
    expect(placeholders(threeRRREs[key])).toEqual(placeholders(threeRRREn[key]));
  });
  test('has no keys English lacks', () => {
    expect(Object.keys(threeRRREs).filter((k) => !(k in threeRRREn))).toEqual([]);
  });
});

describe('threeRRRText', () => {
  test.each(['en', 'es'] as const)('adds the 3RRR words of the page language (%s) to its catalogue', (lang) => {
    const page = catalogue(lang);
    const text = threeRRRText(page);
    expect(text.readout).toBe(page.readout);
    expect(text.rootLine).toBe((lang === 'es' ? threeRRREs : threeRRREn).rootLine);
    // Made once per catalogue, and asked again with its own result it gives that result.
    expect(threeRRRText(page)).toBe(text);
    expect(threeRRRText(text)).toBe(text);
  });
});

describe('threeRRRUnreachable', () => {
  test.each([
    ['en', [false, false, false], 'None of the three chains can reach the platform.'],
    ['en', [false, true, false], 'Chain 1 and Chain 3 cannot reach the platform.'],
    ['en', [true, false, true], 'Chain 2 cannot reach the platform.'],
    ['es', [false, false, false], 'Ninguna de las tres cadenas alcanza la plataforma.'],
    ['es', [true, false, false], 'La plataforma queda fuera del alcance de la cadena 2 y la cadena 3.'],
  ] as const)('%s %j: %s', (lang, reaches, sentence) => {
    expect(threeRRRUnreachable(threeRRRText(catalogue(lang)), reaches)).toBe(sentence);
  });
});
