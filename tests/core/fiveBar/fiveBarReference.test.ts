// Five-bar FK and IK against the independent reference solutions in tests/fixtures (exact elimination, 60 digits).
import { readFileSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import { fiveBarForward, fiveBarInverse, type FiveBarGeometry } from '../../../src/core';
import { sameAngles, samePoint } from './fiveBarArbitraries';

type ForwardCase = { geometry: FiveBarGeometry; theta: [number, number]; P: [number, number][] };
type InverseCase = { geometry: FiveBarGeometry; P: [number, number]; theta: [number, number][] };
type Fixture = { fiveBar: { forward: ForwardCase[]; inverse: InverseCase[] } };

const fixture = JSON.parse(readFileSync(new URL('../../fixtures/kinematics-cases.json', import.meta.url), 'utf8')) as Fixture;
const TOL = 1e-9;

/** Every expected element is matched by a distinct actual one, and the counts agree. */
function matchesAsSets<T, U>(actual: T[], expected: U[], same: (a: T, e: U) => boolean): boolean {
  if (actual.length !== expected.length) return false;
  const used = new Set<number>();
  return expected.every((e) => {
    const i = actual.findIndex((a, k) => !used.has(k) && same(a, e));
    if (i < 0) return false;
    used.add(i);
    return true;
  });
}

describe('fiveBarForward against the reference', () => {
  test('the fixture has both reachable and unreachable cases', () => {
    expect(fixture.fiveBar.forward.some((c) => c.P.length === 0)).toBe(true);
    expect(fixture.fiveBar.forward.some((c) => c.P.length === 2)).toBe(true);
  });
  test.each(fixture.fiveBar.forward.map((c, i) => [i, c] as const))('case %i', (_, c) => {
    const actual = fiveBarForward(c.geometry, c.theta[0], c.theta[1]);
    expect(matchesAsSets(actual, c.P, (a, [x, y]) => samePoint(a, { x, y }, TOL))).toBe(true);
  });
});

describe('fiveBarInverse against the reference', () => {
  test('the fixture has both reachable and unreachable cases', () => {
    expect(fixture.fiveBar.inverse.some((c) => c.theta.length === 0)).toBe(true);
    expect(fixture.fiveBar.inverse.some((c) => c.theta.length === 4)).toBe(true);
  });
  test.each(fixture.fiveBar.inverse.map((c, i) => [i, c] as const))('case %i', (_, c) => {
    const actual = fiveBarInverse(c.geometry, { x: c.P[0], y: c.P[1] });
    expect(matchesAsSets(actual, c.theta, (a, e) => sameAngles(a, e, TOL))).toBe(true);
  });
});
