// Locale-aware fixed-digit number formatting for readouts (never shows "-0.0").

const formatters = new Map<string, Intl.NumberFormat>();

export function formatFixed(locale: string, value: number, digits: number): string {
  const key = `${locale}:${digits}`;
  let f = formatters.get(key);
  if (!f) {
    f = new Intl.NumberFormat(locale, { minimumFractionDigits: digits, maximumFractionDigits: digits });
    formatters.set(key, f);
  }
  const rounded = Math.abs(value) < 0.5 * 10 ** -digits ? 0 : value;
  return f.format(rounded);
}
