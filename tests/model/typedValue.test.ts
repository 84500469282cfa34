// Typed values through the real mathjs evaluator: numbers, expressions, angle units and radians, and every refusal.
import { describe, expect, test } from 'vitest';
import { formatNotice } from '../../src/i18n';
import { en } from '../../src/i18n/en';
import { evaluateTyped } from '../../src/model/mathEvaluator';
import { readTypedValue } from '../../src/model/typedValue';

describe('readTypedValue', () => {
  test.each([
    ['1.2', 'length', 1.2],
    ['sqrt(2)/2', 'length', Math.SQRT2 / 2],
    ['2*0.35 + 0.1', 'position', 0.8],
    ['-0.25', 'position', -0.25],
    ['1,5', 'length', 1.5],
    ['30', 'angle', 30],
    ['30 deg', 'angle', 30],
    ['30°', 'angle', 30],
    ['pi/4', 'angle', 45],
    ['π/6', 'angle', 30],
    ['0.5 rad', 'angle', (0.5 * 180) / Math.PI],
    ['-3*pi/4', 'angle', -135],
    ['atan2(1, 1)', 'angle', Math.atan2(1, 1)],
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
  ] as const)('%s as a %s is refused (%s)', (expression, kind, message) => {
    const r = readTypedValue(expression, kind, evaluateTyped);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(formatNotice(en, r.notice)).toContain(message);
  });
});
