// The 3-RPR lab model: presets that close, forward ↔ inverse round trips through the model, the stroke, continuity of the chosen root, and the rubber geometry handles.
import { describe, expect, test } from 'vitest';
import { threeRPRForward, threeRPRInverse, threeRPRLoopResidual, threeRPRInStroke, wrapAngle, type Pose } from '../../../src/core';
import { THREE_RPR_DEFAULT, ThreeRPRModel } from '../../../src/robots/threeRPR/model/ThreeRPRModel';
import { THREE_RPR_LAB_PRESETS } from '../../../src/robots/threeRPR/model/threeRPRPresets';

const DEG = Math.PI / 180;
const rhoOf = (m: ThreeRPRModel): [number, number, number] => [m.posture.rho[0], m.posture.rho[1], m.posture.rho[2]];

function expectPose(a: Pose | null, b: Pose | null, digits = 9): void {
  expect(a).not.toBeNull();
  expect(b).not.toBeNull();
  if (!a || !b) return;
  expect(a.x).toBeCloseTo(b.x, digits);
  expect(a.y).toBeCloseTo(b.y, digits);
  expect(wrapAngle(a.phi - b.phi)).toBeCloseTo(0, digits);
}

describe('presets', () => {
  test.each(THREE_RPR_LAB_PRESETS.map((p) => [p.id, p] as const))('%s opens closed, in the stroke, on a real root', (_, preset) => {
    const m = new ThreeRPRModel(preset.state);
    expect(m.posture.closed).toBe(true);
    expect(threeRPRInStroke(preset.state.geometry, preset.state.rho)).toBe(true);
    const pose = m.posture.pose;
    if (!pose) throw new Error('no pose');
    expect(threeRPRLoopResidual(preset.state.geometry, preset.state.rho, pose)).toBeLessThan(1e-9);
    expect(m.chosenRoot?.real).toBe(true);
  });

  test('the literature preset has six real assembly modes, the default four', () => {
    const count = (id: string): number => {
      const s = THREE_RPR_LAB_PRESETS.find((p) => p.id === id)?.state;
      if (!s) throw new Error(id);
      return threeRPRForward(s.geometry, s.rho).filter((r) => r.real).length;
    };
    expect(count('literature')).toBe(6);
    expect(count('default')).toBe(4);
  });
});

describe('forward and inverse through the model', () => {
  test('forward lengths → pose → inverse mode gives the same lengths back', () => {
    const m = new ThreeRPRModel();
    m.setRho([1.45, 1.0, 0.8]);
    const pose = m.posture.pose;
    expect(m.posture.closed).toBe(true);
    if (!pose) throw new Error('open');
    // Independent check: the core's inverse of the drawn pose is the input.
    threeRPRInverse(m.state.geometry, pose).forEach((r, i) => { expect(r).toBeCloseTo(m.state.rho[i] ?? NaN, 9); });
    m.setMode('ik');
    expectPose(m.posture.pose, pose);
    rhoOf(m).forEach((r, i) => { expect(r).toBeCloseTo([1.45, 1.0, 0.8][i] ?? NaN, 9); });
  });

  test('an inverse pose → forward mode opens on that same assembly', () => {
    const m = new ThreeRPRModel();
    m.setMode('ik');
    const t = m.state.target;
    const target = { x: t.x + 0.05, y: t.y - 0.03, phi: t.phi + 4 * DEG };
    m.setTarget(target);
    expect(m.posture.closed).toBe(true);
    m.setMode('fk');
    expectPose(m.posture.pose, target);
    rhoOf(m).forEach((r, i) => { expect(r).toBeCloseTo(threeRPRInverse(m.state.geometry, target)[i] ?? NaN, 9); });
  });

  test('the chosen root is followed by continuity: small steps never jump to another assembly', () => {
    const m = new ThreeRPRModel();
    let last = m.posture.pose;
    for (let k = 0; k < 40; k++) {
      const r = m.state.rho;
      m.setRho([r[0] - 0.004, r[1] + 0.002, r[2]]);
      const pose = m.posture.pose;
      if (!pose || !last) break;
      expect(Math.hypot(pose.x - last.x, pose.y - last.y)).toBeLessThan(0.05);
      expect(Math.abs(wrapAngle(pose.phi - last.phi))).toBeLessThan(5 * DEG);
      last = pose;
    }
  });

  test('a leg is held within its stroke, and the model says which end stopped it', () => {
    const m = new ThreeRPRModel();
    const { rmin, rmax } = m.state.geometry;
    m.setLeg(0, rmax + 1);
    expect(m.state.rho[0]).toBe(rmax);
    expect(m.strokeStop).toEqual({ leg: 0, end: 'max', at: rmax });
    m.setLeg(2, rmin - 0.1);
    expect(m.state.rho[2]).toBe(rmin);
    expect(m.strokeStop).toEqual({ leg: 2, end: 'min', at: rmin });
    m.setLeg(2, rmin + 0.3);
    expect(m.strokeStop).toBeNull();
  });

  test('an inverse pose outside the stroke is drawn broken, the legs at their stroke ends', () => {
    const m = new ThreeRPRModel();
    m.setMode('ik');
    m.setTarget({ x: 5, y: 5, phi: 0 });
    const p = m.posture;
    expect(p.closed).toBe(false);
    expect(p.reason).toBe('ik-outside-stroke');
    expect(p.legReaches).toEqual([false, false, false]);
    p.rho.forEach((r) => { expect(r).toBe(m.state.geometry.rmax); });
    expect(p.ends.every((e) => Number.isFinite(e.x) && Number.isFinite(e.y))).toBe(true);
  });

  test('non-finite input is ignored', () => {
    const m = new ThreeRPRModel();
    const before = m.state;
    m.setRho([Number.NaN, 1, 1]);
    m.setTarget({ x: Number.POSITIVE_INFINITY, y: 0, phi: 0 });
    expect(m.state).toBe(before);
  });
});

describe('rubber geometry handles keep the platform where it is', () => {
  const cases = [
    ['A2', (m: ThreeRPRModel) => m.moveA2(m.posture.A2.x + 0.1)],
    ['A3', (m: ThreeRPRModel) => m.moveA3({ x: m.posture.A3.x - 0.1, y: m.posture.A3.y + 0.05 })],
    ['B2', (m: ThreeRPRModel) => m.moveB2({ x: m.posture.B2.x + 0.04, y: m.posture.B2.y - 0.03 })],
    ['B3', (m: ThreeRPRModel) => m.moveB3({ x: m.posture.B3.x + 0.03, y: m.posture.B3.y + 0.04 })],
  ] as const;
  test.each(cases)('%s, in both modes', (name, move) => {
    for (const mode of ['fk', 'ik'] as const) {
      const m = new ThreeRPRModel();
      m.setMode(mode);
      const before = m.posture;
      expect(move(m)).toBe(true);
      const after = m.posture;
      expect(after.closed).toBe(true);
      // B1 stays; B3 stays unless it was dragged, B2 unless it was dragged.
      expect(after.B1.x).toBeCloseTo(before.B1.x, 9);
      expect(after.B1.y).toBeCloseTo(before.B1.y, 9);
      if (name !== 'B3') {
        expect(after.B3.x).toBeCloseTo(before.B3.x, 9);
        expect(after.B3.y).toBeCloseTo(before.B3.y, 9);
      }
      if (name !== 'B2') {
        expect(after.B2.x).toBeCloseTo(before.B2.x, 9);
        expect(after.B2.y).toBeCloseTo(before.B2.y, 9);
      }
      const pose = after.pose;
      if (!pose) throw new Error('open');
      expect(threeRPRLoopResidual(m.state.geometry, [after.rho[0], after.rho[1], after.rho[2]], pose)).toBeLessThan(1e-9);
    }
  });

  test('refused: a platform turned inside out, a leg pushed past its stroke in forward mode, an offset out of range', () => {
    const m = new ThreeRPRModel();
    const p = m.posture;
    const before = m.state;
    // B3 across the line B1B2 would flip the triangle.
    const across = { x: 2 * ((p.B1.x + p.B2.x) / 2) - p.B3.x, y: 2 * ((p.B1.y + p.B2.y) / 2) - p.B3.y };
    expect(m.moveB3(across)).toBe(false);
    expect(m.moveA2(40)).toBe(false);
    expect(m.moveA3({ x: p.B3.x + m.state.geometry.rmax + 0.5, y: p.B3.y })).toBe(false);
    expect(m.state).toBe(before);
  });
});

test('the default state is the default preset', () => {
  expect(THREE_RPR_LAB_PRESETS[0]?.state).toEqual(THREE_RPR_DEFAULT);
});

describe('inverse mode from an open forward posture', () => {
  test('from a complex root it starts at the last real pose and says so until the robot moves; from a real one it says nothing', () => {
    const m = new ThreeRPRModel();
    const real = m.posture.pose;
    m.setMode('ik');
    expect(m.startedFromLastReal).toBe(false);
    m.setMode('fk');
    const complex = m.roots.find((r) => !r.real);
    if (!complex) throw new Error('the default has complex roots');
    m.chooseRoot(complex.slot);
    expect(m.posture.pose).toBeNull();
    m.setMode('ik');
    expect(m.startedFromLastReal).toBe(true);
    expectPose(m.posture.pose, real);
    m.setTarget({ ...m.state.target, x: m.state.target.x + 0.01 });
    expect(m.startedFromLastReal).toBe(false);
  });
});
