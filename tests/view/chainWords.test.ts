// Which chains cannot reach, in words of both languages: "Neither chain", "None of the three chains", never "Both ... cannot".
import { describe, expect, test } from 'vitest';
import { catalogue } from '../../src/i18n';
import { fiveBarUnreachable, threeRRRUnreachable } from '../../src/view/chainWords';

describe('fiveBarUnreachable', () => {
  test.each([
    ['en', [false, false], 'Neither chain can reach P.'],
    ['en', [false, true], 'Chain 1 cannot reach P.'],
    ['en', [true, false], 'Chain 2 cannot reach P.'],
    ['es', [false, false], 'Ninguna de las dos cadenas alcanza P.'],
    ['es', [true, false], 'P queda fuera del alcance de la cadena 2.'],
  ] as const)('%s %j: %s', (lang, reaches, sentence) => {
    expect(fiveBarUnreachable(catalogue(lang), reaches)).toBe(sentence);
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
    expect(threeRRRUnreachable(catalogue(lang), reaches)).toBe(sentence);
  });
});
