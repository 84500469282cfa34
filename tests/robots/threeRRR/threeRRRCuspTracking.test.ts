// The lab model's root tracker around a cusp: driven along threeRRRCuspLoop's loop one small change at a time, as the "go around the cusp" control and a hand drag do, the chosen root comes back as another real solution, real and non-singular all along (issue 11 §3).
import { describe, expect, test } from 'vitest';
import { threeRRRCuspLoop, threeRRRCusps, threeRRRJacobians, wrapAngle, type ThreeRRRGeometry } from '../../../src/core';
import { ThreeRRRModel } from '../../../src/robots/threeRRR/model/ThreeRRRModel';
import { THREE_RRR_PRESETS } from '../../../src/robots/threeRRR/model/threeRRRPresets';

const DEG = Math.PI / 180;
const SIX_REAL: ThreeRRRGeometry = { Qx: 1, Rx: 0.5, Ry: 0.866025, h: 0.38, a1: 0.36, b1: 0.59, a2: 0.36, b2: 0.59, a3: 0.36, b3: 0.59 };

/** Every cusp of the slice at θ3 that has a loop, with the loop. */
function loopsOf(g: ThreeRRRGeometry, theta3: number) {
  return threeRRRCusps(g, theta3).flatMap((cusp) => {
    const loop = threeRRRCuspLoop(g, theta3, cusp);
    return loop ? [loop] : [];
  });
}

/** Drives the model along `points` (θ1, θ2) at θ3, `stride` loop vertices per change; returns what the tracked root did. */
function drive(m: ThreeRRRModel, points: readonly [number, number][], theta3: number, stride: number) {
  let allReal = true;
  let minType2 = Infinity;
  for (let k = stride; k < points.length + stride - 1; k += stride) {
    const [t1, t2] = points[Math.min(k, points.length - 1)] as [number, number];
    m.setTheta([t1, t2, theta3]);
    const p = m.posture;
    const root = m.chosenRoot;
    if (!root?.real || !p.pose) {
      allReal = false;
      continue;
    }
    minType2 = Math.min(minType2, Math.abs(threeRRRJacobians(m.state.geometry, p.theta, p.pose).type2));
  }
  return { allReal, minType2, endPhi: m.chosenRoot?.phi.re ?? NaN };
}

function startOn(g: ThreeRRRGeometry, theta3: number, start: [number, number], phi: number): ThreeRRRModel {
  const m = new ThreeRRRModel();
  m.apply({ mode: 'fk', geometry: g, theta: [start[0], start[1], theta3], rootPhi: { re: phi, im: 0 } });
  return m;
}

describe('the model follows its root around a cusp', () => {
  const theta3s = [130.67, 100, 160, -60].map((d) => d * DEG);
  const cases = theta3s.flatMap((theta3) => loopsOf(SIX_REAL, theta3).map((loop) => ({ theta3, loop })));

  test('the design has cusp loops to try', () => {
    expect(cases.length).toBeGreaterThanOrEqual(4);
  });

  test.each([1, 4, 16])('in changes of %i loop vertices (≤ 0.5° each), every loop ends on the other outer solution, real with |det A| ≥ 1e-3 all along', (stride) => {
    for (const { theta3, loop } of cases) {
      const start = loop.points[0] as [number, number];
      const m = startOn(SIX_REAL, theta3, start, loop.startPhi);
      expect(Math.abs(wrapAngle((m.chosenRoot?.phi.re ?? NaN) - loop.startPhi))).toBeLessThan(1e-6);
      const run = drive(m, loop.points, theta3, stride);
      const label = `θ3 ${(theta3 / DEG).toFixed(2)}°, cusp (${(loop.cusp.theta1 / DEG).toFixed(2)}°, ${(loop.cusp.theta2 / DEG).toFixed(2)}°)`;
      expect(run.allReal, label).toBe(true);
      expect(run.minType2, label).toBeGreaterThanOrEqual(1e-3);
      expect(Math.abs(wrapAngle(run.endPhi - loop.endPhi)), label).toBeLessThan(1e-6);
      expect(Math.abs(wrapAngle(run.endPhi - loop.startPhi)), label).toBeGreaterThan(1e-3);
      expect(m.chosenTurnedComplex).toBe(false);
    }
  });

  test('the cusp preset opens inside the horn of a cusp with an 8° loop, on the loop’s start solution', () => {
    const preset = THREE_RRR_PRESETS.find((p) => p.id === 'cusp');
    if (!preset) throw new Error('no cusp preset');
    const s = preset.state;
    const theta3 = s.theta[2];
    const cusp = threeRRRCusps(s.geometry, theta3).find((c) => Math.hypot(wrapAngle(c.theta1 - s.theta[0]), wrapAngle(c.theta2 - s.theta[1])) < 10 * DEG);
    if (!cusp) throw new Error('no cusp within 10° of the preset');
    const loop = threeRRRCuspLoop(s.geometry, theta3, cusp);
    if (!loop) throw new Error('no loop around the cusp');
    expect(loop.radius).toBeCloseTo(8 * DEG, 12);
    const [start1, start2] = loop.points[0] as [number, number];
    expect(Math.abs(wrapAngle(s.theta[0] - start1))).toBeLessThan(1e-9);
    expect(Math.abs(wrapAngle(s.theta[1] - start2))).toBeLessThan(1e-9);
    expect(Math.abs(wrapAngle(s.rootPhi.re - loop.startPhi))).toBeLessThan(1e-6);
    expect(s.rootPhi.im).toBe(0);
  });
});
