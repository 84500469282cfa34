// What a typed parameter means: a length or position is a plain number; an angle is degrees, or radians when the expression mentions pi or tau, calls an inverse trigonometric function, or says rad.
import type { Evaluated } from './mathEvaluator';
import { notice, type Notice } from './notice';

export type ParameterKind = 'length' | 'angle' | 'position';

export type TypedResult = { ok: true; value: number } | { ok: false; notice: Notice };

/** Longer input is refused unparsed, for its length: no parameter needs it, and the parser is recursive. */
export const MAX_EXPRESSION_LENGTH = 200;
/** The longest text the parser is handed: the typed limit after "°" became " deg", the widest replacement below. */
export const MAX_PARSED_LENGTH = 4 * MAX_EXPRESSION_LENGTH;

/** Snaps values within 1e-12 of a 9-decimal number, so "30 deg" or "pi/4" land on 30 and 45 despite the degree↔radian round trip. */
function snap(v: number): number {
  const r = Math.round(v * 1e9) / 1e9;
  return Math.abs(r - v) <= 1e-12 * Math.max(1, Math.abs(v)) ? r : v;
}

/** A plain number with a decimal comma, optionally signed, with an exponent and an angle unit: "3,1416", "-0,5 deg". */
const PLAIN_DECIMAL_COMMA = /^([+-]?\d*),(\d+(?:e[+-]?\d+)?\s*(?:deg|rad)?)$/i;

/**
 * A plain number may be written with a decimal comma (3,1416 as well as 3.1416), in every language. In an expression
 * '.' is the decimal mark and ',' separates arguments, so atan2(1, 1) and max(1,5) keep their meaning and 2*1,5 is
 * refused rather than guessed (the sheet's hint says so).
 */
export function decimalCommas(text: string): string {
  return text.replace(PLAIN_DECIMAL_COMMA, '$1.$2');
}

/**
 * Mentions of pi or tau (as whole words) mean the student is writing radians, and so does a call of asin, acos, atan
 * or atan2, which answer in radians: acos(0.5) is 60°, not 1.047°. (asinh, acosh, atanh do not give angles.)
 */
const speaksRadians = (expression: string): boolean => /\b(pi|tau)\b|π|\ba(sin|cos|tan|tan2)\s*\(/i.test(expression);

/**
 * Turns an evaluated expression into the number the lab stores (degrees for angles, model units otherwise).
 * `evaluate` is injected so the caller decides when mathjs is loaded.
 */
export function readTypedValue(typed: string, kind: ParameterKind, evaluate: (expression: string) => Evaluated): TypedResult {
  const text = decimalCommas(typed.trim().replace(/π/g, 'pi').replace(/°/g, ' deg').replace(/\u2212/g, '-').replace(/×/g, '*').replace(/÷/g, '/'));
  if (text === '') return { ok: false, notice: notice('noticeTypeSomething') };
  const expression = typed.trim();
  if (expression.length > MAX_EXPRESSION_LENGTH) {
    return { ok: false, notice: notice('noticeTooLong', { expression, length: String(expression.length), max: String(MAX_EXPRESSION_LENGTH) }) };
  }
  let result: Evaluated;
  try {
    result = evaluate(text);
  } catch {
    return { ok: false, notice: notice('noticeNotExpression', { expression }) };
  }
  if (result.kind === 'other') {
    const id = result.type === 'complex' ? 'noticeComplex' : result.type === 'unit' ? 'noticeWithUnit' : 'noticeNotReal';
    return { ok: false, notice: notice(id, { expression }) };
  }
  if (result.kind === 'angle') {
    if (kind !== 'angle') return { ok: false, notice: notice('noticeAngleForLength', { expression }) };
    return finite(expression, snap(result.degrees));
  }
  if (kind === 'angle') return finite(expression, speaksRadians(text) ? snap((result.value * 180) / Math.PI) : result.value);
  return finite(expression, result.value);
}

function finite(expression: string, value: number): TypedResult {
  return Number.isFinite(value) ? { ok: true, value } : { ok: false, notice: notice('noticeNotFinite', { expression }) };
}
