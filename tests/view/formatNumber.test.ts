// formatFixed's fast path must print exactly what Intl.NumberFormat prints, in every catalogue language.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { formatFixed } from '../../src/view/formatNumber';

const reference = (locale: string, value: number, digits: number): string => {
  const rounded = Math.abs(value) < 0.5 * 10 ** -digits ? 0 : value;
  return new Intl.NumberFormat(locale, { minimumFractionDigits: digits, maximumFractionDigits: digits }).format(rounded);
};

describe('formatFixed', () => {
  for (const locale of ['en', 'es']) {
    it(`matches Intl.NumberFormat for ${locale} on random values and digit counts`, () => {
      fc.assert(
        fc.property(fc.double({ min: -5000, max: 5000, noNaN: true }), fc.integer({ min: 0, max: 4 }), (v, digits) => {
          expect(formatFixed(locale, v, digits)).toBe(reference(locale, v, digits));
        }),
        { numRuns: 5000 },
      );
    });

    it(`matches Intl.NumberFormat for ${locale} at rounding ties, near zero and at the grouping edge`, () => {
      const values = [0, -0, 0.05, -0.05, 0.0004999, -0.0004999, 0.0005, -0.0005, 1.0005, 2.5, -2.5, 0.125, 999.4999, 999.5, -999.5, 999.9996, 1000, -1234.5678, 12345.6];
      for (const v of values) for (const digits of [0, 1, 2, 3, 4]) expect(formatFixed(locale, v, digits), `${String(v)} ${String(digits)}`).toBe(reference(locale, v, digits));
    });
  }

  it('never shows a negative zero', () => {
    expect(formatFixed('en', -0.04, 1)).toBe('0.0');
    expect(formatFixed('es', -0.0001, 3)).toBe('0,000');
  });

  it('uses the language decimal sign', () => {
    expect(formatFixed('es', -12.25, 2)).toBe('-12,25');
    expect(formatFixed('en', 3.14159, 3)).toBe('3.142');
  });
});
