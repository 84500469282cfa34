// Typed values through the real mathjs evaluator: numbers, expressions, angle units and radians, and every refusal.
import { describe, expect, test } from 'vitest';
import { formatNotice } from '../../src/i18n';
import { en } from '../../src/i18n/en';
import { catalogue } from '../../src/i18n';
import { evaluateTyped } from '../../src/model/mathEvaluator';
import fc from 'fast-check';
import { formatQueryNumber } from '../../src/model/queryValues';
import { decimalCommas, MAX_EXPRESSION_LENGTH, readTypedValue } from '../../src/model/typedValue';

describe('readTypedValue', () => {
  test.each([
    ['1.2', 'length', 1.2],
    ['sqrt(2)/2', 'length', Math.SQRT2 / 2],
    ['2*0.35 + 0.1', 'position', 0.8],
    ['-0.25', 'position', -0.25],
    ['1,5', 'length', 1.5],
    // Issue 20 §5: a plain number either way, signed, with an exponent or a unit.
    ['3,1416', 'length', 3.1416],
    ['3.1416', 'length', 3.1416],
    ['-0,25', 'position', -0.25],
    ['\u22120,25', 'position', -0.25],
    ['1,5e-1', 'length', 0.15],
    ['30,5°', 'angle', 30.5],
    ['0,5 rad', 'angle', (0.5 * 180) / Math.PI],
    ['30', 'angle', 30],
    ['30 deg', 'angle', 30],
    ['30°', 'angle', 30],
    ['pi/4', 'angle', 45],
    ['π/6', 'angle', 30],
    ['0.5 rad', 'angle', (0.5 * 180) / Math.PI],
    ['-3*pi/4', 'angle', -135],
    // An inverse trigonometric function answers in radians, so an angle that calls one is read in radians.
    ['atan2(1, 1)', 'angle', 45],
    ['acos(0.5)', 'angle', 60],
    ['asin(1)', 'angle', 90],
    ['2*atan(1)', 'angle', 90],
    ['acos(-1) - atan2(0, 1)', 'angle', 180],
    // Hyperbolic and forward trigonometric functions do not make the result radians: 10*sin(1) is 8.41°.
    ['asinh(1)', 'angle', Math.asinh(1)],
    ['atanh(0.5)', 'angle', Math.atanh(0.5)],
    ['10*sin(1)', 'angle', 10 * Math.sin(1)],
    // A comma inside brackets separates arguments; only one between digits outside them is a decimal comma.
    ['atan2(1,1)', 'angle', 45],
    ['max(1,2)', 'length', 2],
    ['hypot(0.6,0.8)', 'length', 1],
    ['30,5 deg', 'angle', 30.5],
    ['\u22121.5', 'position', -1.5],
    ['2×0.25', 'length', 0.5],
    ['3 ÷ 4', 'length', 0.75],
    ['pi rad to deg', 'angle', 180],
    // A lone constant or unit is the whole tree (the root has no parent).
    ['pi', 'angle', 180],
    ['tau/8', 'angle', 45],
    ['e', 'length', Math.E],
    ['deg', 'angle', 1],
  ] as const)('%s as a %s is %f', (expression, kind, expected) => {
    const r = readTypedValue(expression, kind, evaluateTyped);
    expect(r.ok).toBe(true);
    if (r.ok) expect(r.value).toBeCloseTo(expected, 12);
  });

  test.each([
    ['', 'length', 'Type a number'],
    ['1.2.3', 'length', 'not an expression'],
    ['sqrt(-1)', 'length', 'complex'],
    ['[1, 2]', 'length', 'not a real number'],
    ['2 m', 'length', 'unit'],
    ['30 deg', 'length', 'is an angle'],
    ['1/0', 'length', 'not a finite number'],
    ['import({}, {})', 'length', 'not an expression'],
    ['evaluate("1")', 'length', 'not an expression'],
    // Only whitelisted scalar functions and constants: nothing that reconfigures mathjs or builds a huge structure.
    ['config({number: "BigNumber"})', 'length', 'not an expression'],
    ['zeros(10000, 10000)', 'length', 'not an expression'],
    ['1:100000000', 'length', 'not a real number'],
    ['"1.5"', 'length', 'not a real number'],
    ['1 < 2', 'length', 'not a real number'],
    ['1 ? 2 : 3', 'length', 'not a real number'],
    ['x = 5', 'length', 'not an expression'],
    ['f(x) = x', 'length', 'not an expression'],
    ['phi', 'angle', 'not an expression'],
    ['NaN', 'length', 'not a finite number'],
    ['Infinity', 'length', 'not a finite number'],
    ['1; 2', 'length', 'not an expression'],
    ['max(1,2)[1]', 'length', 'not an expression'],
    ['pi.name', 'length', 'not an expression'],
    // In an expression "," separates arguments and "." is the decimal mark: a decimal comma there is not guessed.
    ['2*1,5', 'length', 'not an expression'],
    ['1,5 + 1', 'length', 'not an expression'],
    ['sqrt(2,5)', 'length', 'not an expression'],
  ] as const)('%s as a %s is refused (%s)', (expression, kind, message) => {
    const r = readTypedValue(expression, kind, evaluateTyped);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(formatNotice(en, r.notice)).toContain(message);
  });
});

describe('typed values that once broke the evaluator', () => {
  test('config(...) is refused and leaves numbers working', () => {
    expect(readTypedValue('config({number: "BigNumber"})', 'length', evaluateTyped).ok).toBe(false);
    expect(readTypedValue('config({number: "Fraction"})', 'length', evaluateTyped).ok).toBe(false);
    expect(readTypedValue('1.2', 'length', evaluateTyped)).toEqual({ ok: true, value: 1.2 });
    expect(readTypedValue('pi/4', 'angle', evaluateTyped)).toEqual({ ok: true, value: 45 });
  });

  test('a very long input is refused for its length, and the message repeats only its start', () => {
    const typed = '1'.repeat(400);
    const r = readTypedValue(typed, 'length', evaluateTyped);
    expect(r.ok).toBe(false);
    if (r.ok) return;
    const message = formatNotice(en, r.notice);
    expect(message).toContain(`at most ${MAX_EXPRESSION_LENGTH} characters`);
    expect(message).toContain('400');
    expect(message).toContain(`${'1'.repeat(79)}…`);
    expect(message.length).toBeLessThan(200);
  });

  test.each([
    ['length', `${'1+'.repeat(150)}1`],
    ['angle', `${'pi/100+'.repeat(40)}0`],
  ] as const)('a long but valid %s expression is refused for its length, not as "not an expression"', (kind, typed) => {
    expect(typed.length).toBeGreaterThan(MAX_EXPRESSION_LENGTH);
    const r = readTypedValue(typed, kind, evaluateTyped);
    expect(r.ok).toBe(false);
    if (r.ok) return;
    const message = formatNotice(en, r.notice);
    expect(message).not.toContain('not an expression');
    expect(message).toContain(`at most ${MAX_EXPRESSION_LENGTH} characters`);
    expect(formatNotice(catalogue('es'), r.notice)).toContain(`${MAX_EXPRESSION_LENGTH} caracteres`);
  });

  test('an expression of exactly the limit is read', () => {
    const typed = `${'1+'.repeat(MAX_EXPRESSION_LENGTH / 2 - 1)}11`;
    expect(typed.length).toBe(MAX_EXPRESSION_LENGTH);
    expect(readTypedValue(typed, 'length', evaluateTyped)).toEqual({ ok: true, value: 99 + 11 });
    // "°" is read as " deg": the parser gets a longer text than was typed, and still reads it.
    const degrees = `${'1°+'.repeat(66)}1°`;
    expect(degrees.length).toBe(MAX_EXPRESSION_LENGTH);
    const r = readTypedValue(degrees, 'angle', evaluateTyped);
    expect(r.ok && r.value).toBeCloseTo(67, 9);
  });
});

describe('decimalCommas', () => {
  test.each([
    ['1,5', '1.5'],
    ['-0,25', '-0.25'],
    ['30,5 deg', '30.5 deg'],
    ['max(1,2)', 'max(1,2)'],
    ['max(1,5, 2)', 'max(1,5, 2)'],
    ['2*(1,5)', '2*(1,5)'],
    ['1, 5', '1, 5'],
    ['3,1415926536', '3.1415926536'],
    [',5', '.5'],
    ['+1,5e-3', '+1.5e-3'],
    ['0,5 rad', '0.5 rad'],
    // Not a plain number: left to the expression parser, where "," separates arguments.
    ['2*1,5', '2*1,5'],
    ['1,5*2', '1,5*2'],
    ['1,2,3', '1,2,3'],
    ['atan2(1,1)', 'atan2(1,1)'],
  ])('%s → %s', (typed, expected) => {
    expect(decimalCommas(typed)).toBe(expected);
  });

  test('every number as the Spanish sheet shows it (the link\'s digits, "," for ".") reads back as that number', () => {
    fc.assert(
      fc.property(fc.double({ min: -1e6, max: 1e6, noNaN: true }), (v) => {
        const shown = formatQueryNumber(v);
        const r = readTypedValue(shown.replace('.', ','), 'position', evaluateTyped);
        expect(r).toEqual({ ok: true, value: Number(shown) });
      }),
      { seed: 2020, numRuns: 300 },
    );
  });
});
