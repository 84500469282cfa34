// Which of the five-bar's chains cannot reach, in words of both languages: "Neither chain", never "Both ... cannot".
import { describe, expect, test } from 'vitest';
import { catalogue } from '../../src/i18n';
import { fiveBarUnreachable } from '../../src/view/chainWords';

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
