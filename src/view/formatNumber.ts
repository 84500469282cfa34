// Locale-aware fixed-digit number formatting for readouts (never shows "-0.0"), fast enough to run every frame.

type LocaleFormat = { intl: Map<number, Intl.NumberFormat>; decimal: string; minus: string };

const locales = new Map<string, LocaleFormat>();

function localeFormat(locale: string): LocaleFormat {
  let f = locales.get(locale);
  if (!f) {
    const parts = new Intl.NumberFormat(locale, { minimumFractionDigits: 1 }).formatToParts(-1.5);
    f = {
      intl: new Map(),
      decimal: parts.find((p) => p.type === 'decimal')?.value ?? '.',
      minus: parts.find((p) => p.type === 'minusSign')?.value ?? '-',
    };
    locales.set(locale, f);
  }
  return f;
}

function intlFormat(f: LocaleFormat, locale: string, value: number, digits: number): string {
  let intl = f.intl.get(digits);
  if (!intl) {
    intl = new Intl.NumberFormat(locale, { minimumFractionDigits: digits, maximumFractionDigits: digits });
    f.intl.set(digits, intl);
  }
  return intl.format(value);
}

export function formatFixed(locale: string, value: number, digits: number): string {
  const f = localeFormat(locale);
  const rounded = Math.abs(value) < 0.5 * 10 ** -digits ? 0 : value;
  // Intl.NumberFormat.format costs about as much as the rest of a readout refresh; below 1000 (no grouping separator
  // in any locale) toFixed with the locale's decimal sign and minus sign gives the same text, except near a rounding
  // tie: toFixed rounds the binary value (1.0005 is 1.000499… → "1.000"), Intl its shortest decimal ("1.001"). Those
  // rare values go to Intl (tested against Intl).
  const scaled = Math.abs(rounded) * 10 ** digits;
  const tie = Math.abs(scaled - Math.floor(scaled) - 0.5) < 1e-6 * (1 + scaled);
  if (!tie && Math.abs(rounded) < 999.5 && digits <= 20) {
    const text = rounded.toFixed(digits);
    if (text.startsWith('-')) {
      // A value that rounds to zero at this precision was already mapped to 0 above, so "-0.0" cannot appear.
      return f.minus + (f.decimal === '.' ? text.slice(1) : text.slice(1).replace('.', f.decimal));
    }
    return f.decimal === '.' ? text : text.replace('.', f.decimal);
  }
  return intlFormat(f, locale, rounded, digits);
}
