// Five-bar model: rubber drags keep the gripper, branches are kept by sign, mode switches keep the posture, presets close.
import { describe, expect, test } from 'vitest';
import { distance, fiveBarForward, fiveBarInverse } from '../../../src/core';
import { FiveBarModel } from '../../../src/robots/fiveBar/model/FiveBarModel';
import { FIVE_BAR_PRESETS } from '../../../src/robots/fiveBar/model/fiveBarPresets';

const closedP = (m: FiveBarModel): { x: number; y: number } => {
  const p = m.posture.P;
  if (!p) throw new Error('posture is open');
  return p;
};

describe('FiveBarModel', () => {
  test.each([
    ['B1', (m: FiveBarModel) => m.moveB1({ x: -0.7, y: 1.1 })],
    ['B2', (m: FiveBarModel) => m.moveB2({ x: 1.8, y: 0.6 })],
    ['A2', (m: FiveBarModel) => m.moveA2(1.3)],
  ] as const)('dragging %s stretches the bars and leaves P where it was', (_name, move) => {
    const m = new FiveBarModel();
    const before = closedP(m);
    expect(move(m)).toBe(true);
    const after = closedP(m);
    expect(distance(before, after)).toBeLessThan(1e-12);
    // The stretched posture is a genuine forward solution of the new geometry.
    const g = m.state.geometry;
    const solutions = fiveBarForward(g, m.posture.theta[0], m.posture.theta[1]);
    expect(Math.min(...solutions.map((p) => distance(p, after)))).toBeLessThan(1e-9);
  });

  test('a stretch that would make a bar shorter than the minimum is refused and changes nothing', () => {
    const m = new FiveBarModel();
    const before = m.state.geometry;
    expect(m.moveB1({ x: 0.001, y: 0.001 })).toBe(false);
    expect(m.state.geometry).toBe(before);
  });

  test('the assembly mode is kept by its sign while θ changes, and the loop opens instead of jumping branch', () => {
    const m = new FiveBarModel();
    // With θ2 = 0 the elbows are 2.65 apart at θ1 = 120° and 3 apart at 180°, beyond L2 + L3 = 2.8.
    for (let t = 120; t <= 180; t += 2) {
      m.setTheta((t * Math.PI) / 180, 0);
      if (m.posture.closed) expect(m.posture.assemblyMode).toBe(1);
    }
    expect(m.posture.closed).toBe(false);
    expect(m.posture.reason).toBe('fk-unreachable');
    for (const v of [...m.posture.ends, m.posture.B1, m.posture.B2]) expect(Number.isFinite(v.x + v.y)).toBe(true);
  });

  test('switching to inverse mode and back keeps the posture and its branches', () => {
    const m = new FiveBarModel();
    const p = closedP(m);
    const theta = m.posture.theta;
    m.setMode('ik');
    expect(distance(closedP(m), p)).toBeLessThan(1e-12);
    expect(m.posture.theta[0]).toBeCloseTo(theta[0], 12);
    expect(m.posture.theta[1]).toBeCloseTo(theta[1], 12);
    m.setTarget({ x: 0.4, y: 1.6 });
    m.setMode('fk');
    expect(distance(closedP(m), { x: 0.4, y: 1.6 })).toBeLessThan(1e-9);
  });

  test('in inverse mode flipping a working mode moves only that chain', () => {
    const m = new FiveBarModel();
    m.setMode('ik');
    const [t1, t2] = m.posture.theta;
    m.flipWorkingMode(0);
    expect(m.posture.theta[1]).toBeCloseTo(t2, 12);
    expect(Math.abs(m.posture.theta[0] - t1)).toBeGreaterThan(0.1);
    const all = fiveBarInverse(m.state.geometry, closedP(m));
    expect(all.some(([a, b]) => Math.abs(a - m.posture.theta[0]) < 1e-12 && Math.abs(b - m.posture.theta[1]) < 1e-12)).toBe(true);
  });

  test('outside the workspace the chains that cannot reach keep their angles and nothing is NaN', () => {
    const m = new FiveBarModel();
    m.setMode('ik');
    const [t1, t2] = m.posture.theta;
    m.setTarget({ x: 0.5, y: 10 });
    expect(m.posture.closed).toBe(false);
    expect(m.posture.theta).toEqual([t1, t2]);
    expect(m.posture.chainReaches).toEqual([false, false]);
  });

  test.each(FIVE_BAR_PRESETS.map((p) => [p.id, p] as const))('preset %s closes at its stored gripper position', (_id, preset) => {
    const m = new FiveBarModel(preset.state);
    expect(m.posture.closed).toBe(true);
    expect(distance(closedP(m), preset.state.target)).toBeLessThan(1e-12);
  });
});

describe('FiveBarModel.checkpoint', () => {
  test('restores the state exactly, unrounded, after a change the lab refuses', () => {
    const m = new FiveBarModel();
    m.setMode('ik');
    // Near the workspace boundary, where a rounded target would move the angles visibly.
    m.setTarget({ x: 2.4 * Math.cos(1.2), y: 2.4 * Math.sin(1.2) });
    const state = m.state;
    const theta = [...m.posture.theta];
    const restore = m.checkpoint();
    m.apply({ geometry: { ...m.state.geometry, L1: 0.05 } });
    expect(m.posture.closed).toBe(false);
    restore();
    expect(m.state).toEqual(state);
    expect([...m.posture.theta]).toEqual(theta);
  });
});

describe('FiveBarModel inputs stay inside what a link restores', () => {
  test('crank angles are kept in (−180°, 180°]: 520° is 160°', () => {
    const m = new FiveBarModel();
    const other = new FiveBarModel();
    m.setTheta((520 * Math.PI) / 180, (-200 * Math.PI) / 180);
    other.setTheta((160 * Math.PI) / 180, (160 * Math.PI) / 180);
    expect(m.state.theta[0]).toBeCloseTo((160 * Math.PI) / 180, 12);
    expect(m.state.theta[1]).toBeCloseTo((160 * Math.PI) / 180, 12);
    expect(m.posture.P?.x).toBeCloseTo(other.posture.P?.x ?? Number.NaN, 12);
    expect(m.posture.P?.y).toBeCloseTo(other.posture.P?.y ?? Number.NaN, 12);
  });

  test('a gripper target beyond ±50 is not taken', () => {
    const m = new FiveBarModel();
    m.setMode('ik');
    m.setTarget({ x: 0.5, y: 49.9 });
    m.setTarget({ x: 0.5, y: 50.1 });
    expect(m.state.target).toEqual({ x: 0.5, y: 49.9 });
  });
});

describe('FiveBarModel says only what is true of a broken robot', () => {
  const deg = Math.PI / 180;
  const broken = (geometry?: { b: number; L1: number; L2: number; L3: number; L4: number }): FiveBarModel => {
    const m = new FiveBarModel();
    if (geometry) m.apply({ geometry });
    // Default design: the elbows are 3 apart at (180°, 0°), beyond L2 + L3 = 2.8.
    m.setTheta(180 * deg, 0);
    return m;
  };

  test('with red curves in the θ1θ2 plane, unreachable angles are beyond one', () => {
    const m = broken();
    expect(m.posture.reason).toBe('fk-unreachable');
    expect(m.jointSingularCurves.length).toBeGreaterThan(0);
    expect(m.beyondSingularCurve).toBe(true);
  });

  test('a design that closes for no angles has no red curve to be beyond', () => {
    const m = broken({ b: 10, L1: 0.05, L2: 0.05, L3: 0.05, L4: 0.05 });
    expect(m.posture.reason).toBe('fk-unreachable');
    expect(m.jointSingularCurves).toEqual([]);
    expect(m.beyondSingularCurve).toBe(false);
  });

  test.each([
    ['closed, forward', (m: FiveBarModel) => m],
    ['inverse, outside the workspace', (m: FiveBarModel) => (m.setMode('ik'), m.setTarget({ x: 3, y: 3 }), m)],
  ] as const)('%s: not beyond a curve', (_name, setUp) => {
    const m = setUp(new FiveBarModel());
    expect(m.beyondSingularCurve).toBe(false);
  });

  test('with the loop open in forward mode there is no assembly mode to flip, and a tap changes nothing', () => {
    const m = broken();
    const before = m.state;
    expect(m.flipAssemblyMode()).toBe(false);
    expect(m.state).toBe(before);
    // Turned back, the robot closes in the assembly mode it had before.
    m.setTheta(120 * deg, 60 * deg);
    expect(m.posture.assemblyMode).toBe(1);
  });

  test('with the loop closed a tap flips the assembly mode', () => {
    const m = new FiveBarModel();
    expect(m.flipAssemblyMode()).toBe(true);
    expect(m.posture.assemblyMode).toBe(-1);
  });
});
