// threeRRRPathMeasures is threeRRRJacobians' type1 and type2 and 1/threeRRRConditionNumber, bit for bit, on assembled and on arbitrary postures.
import fc from 'fast-check';
import { expect, test } from 'vitest';
import { THREE_RRR_WORKING_MODES, threeRRRConditionNumber, threeRRRInverseBranch, threeRRRJacobians, threeRRRPathMeasures } from '../../../src/core';
import { reachableGeometryAndPose } from './threeRRRTestUtils';
import { uniformArb } from '../fiveBar/fiveBarArbitraries';

test('the same numbers as threeRRRJacobians (assembled postures of every working mode, and open ones)', () => {
  fc.assert(
    fc.property(reachableGeometryAndPose(), fc.integer({ min: 0, max: 7 }), uniformArb(-Math.PI, Math.PI), ({ g, pose }, m, t) => {
      const assembled = threeRRRInverseBranch(g, pose, THREE_RRR_WORKING_MODES[m] ?? [1, 1, 1]) ?? [0, 0, 0];
      for (const theta of [assembled, [t, -t, 2 * t] as [number, number, number]]) {
        const { type1, type2 } = threeRRRJacobians(g, theta, pose);
        expect(threeRRRPathMeasures(g, theta, pose)).toEqual({ type1, type2, inverseKappa: 1 / threeRRRConditionNumber(g, theta, pose) });
      }
    }),
    { seed: 1317, numRuns: 300 },
  );
});

test('bad input throws a RangeError naming the field', () => {
  const g = { Qx: 2, Rx: 1, Ry: 1.75, h: 0.7, a1: 0.8, b1: 0.8, a2: 0.8, b2: 0.8, a3: 0.8, b3: 0.8 };
  expect(() => threeRRRPathMeasures(g, [0, Number.NaN, 0], { x: 1, y: 1, phi: 0 })).toThrow('theta2');
  expect(() => threeRRRPathMeasures({ ...g, b2: 0 }, [0, 0, 0], { x: 1, y: 1, phi: 0 })).toThrow('b2');
});
