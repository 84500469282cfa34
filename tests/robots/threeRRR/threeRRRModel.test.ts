// The 3RRR lab model: defaults, root tracking by continuity, inverse-mode actions, rubber drags that keep the pose, refused moves.
import { describe, expect, test } from 'vitest';
import {
  distance,
  threeRRRForward,
  threeRRRInverse,
  threeRRRLoopResidual,
  THREE_RRR_WORKING_MODES,
  wrapAngle,
  type Vec2,
} from '../../../src/core';
import type { KinematicsMode } from '../../../src/model/labTypes';
import { THREE_RRR_DEFAULT, ThreeRRRModel } from '../../../src/robots/threeRRR/model/ThreeRRRModel';
import { phiDistance } from '../../../src/model/legsTriangleRoots';

const DEG = Math.PI / 180;

function model(mode: KinematicsMode = 'fk'): ThreeRRRModel {
  const m = new ThreeRRRModel();
  m.setMode(mode);
  return m;
}

/** The pose the model shows (throws if the loops are open). */
function pose(m: ThreeRRRModel): { x: number; y: number; phi: number } {
  const p = m.posture.pose;
  if (!p) throw new Error(`loops open: ${m.posture.reason}`);
  return p;
}

describe('defaults', () => {
  test('the default design shows a real assembly, has at least two, and the pose closes every loop', () => {
    const m = model();
    expect(m.roots).toHaveLength(6);
    expect(m.roots.filter((r) => r.real).length).toBeGreaterThanOrEqual(2);
    expect(m.chosenRoot?.real).toBe(true);
    expect(threeRRRLoopResidual(m.state.geometry, m.posture.theta, pose(m))).toBeLessThan(1e-9);
    expect(pose(m).x).toBeCloseTo(THREE_RRR_DEFAULT.target.x, 9);
    expect(pose(m).phi).toBeCloseTo(THREE_RRR_DEFAULT.target.phi, 9);
    expect(m.workspace.length).toBeGreaterThanOrEqual(3);
  });
});

describe('root tracking by continuity', () => {
  /** Turns θ1 by `steps` × `step` one step at a time, returning the chosen root after each. */
  const sweep = (m: ThreeRRRModel, steps: number, step: number): { real: boolean; phi: { re: number; im: number } }[] => {
    const out = [];
    for (let k = 0; k < steps; k++) {
      const t = m.state.theta;
      m.setTheta([t[0] + step, t[1], t[2]]);
      const r = m.chosenRoot;
      if (!r) throw new Error('no root');
      out.push({ real: r.real, phi: r.phi });
    }
    return out;
  };

  test('turning θ1 far enough takes the chosen real root through a merge into the complex plane; it is followed, not swapped for another real root', () => {
    const m = model();
    const path = sweep(m, 120, 1 * DEG);
    const firstComplex = path.findIndex((r) => !r.real);
    expect(firstComplex).toBeGreaterThan(0);
    // While it is complex, other real roots may exist: the lab still shows the followed (complex) one.
    const followed = path[firstComplex];
    expect(followed?.real).toBe(false);
    expect(m.posture.reason === 'fk-complex' || m.posture.closed).toBe(true);
  });

  test('going there and back along the same path returns to exactly the starting assembly', () => {
    const m = model();
    const start = pose(m);
    sweep(m, 120, 1 * DEG);
    sweep(m, 120, -1 * DEG);
    const back = pose(m);
    expect(back.x).toBeCloseTo(start.x, 9);
    expect(back.y).toBeCloseTo(start.y, 9);
    expect(wrapAngle(back.phi - start.phi)).toBeCloseTo(0, 9);
  });

  test('one large change of θ lands on the same root as many small ones (it is taken in small steps inside)', () => {
    const small = model();
    sweep(small, 90, 1 * DEG);
    const big = model();
    const t = big.state.theta;
    big.setTheta([t[0] + 90 * DEG, t[1], t[2]]);
    const a = big.chosenRoot?.phi ?? { re: 9, im: 9 };
    const b = small.chosenRoot?.phi ?? { re: 0, im: 0 };
    // Past a merge the pair is conjugate: which of the two the real root turned into is a tie, either is continuous.
    expect(Math.min(phiDistance(a, b), phiDistance(a, { re: b.re, im: -b.im }))).toBeLessThan(1e-6);
  });

  test('every root keeps its slot through a small step: each slot moves less than to any other root', () => {
    const m = model();
    const before = m.roots.map((r) => r.phi);
    const t = m.state.theta;
    m.setTheta([t[0] + 0.2 * DEG, t[1], t[2]]);
    m.roots.forEach((r, slot) => {
      const own = phiDistance(r.phi, before[slot] ?? r.phi);
      expect(own).toBeLessThan(0.05);
    });
  });

  test('tapping a root shows it; then θ changes follow that one', () => {
    const m = model();
    const other = m.roots.find((r) => r.real && r.slot !== m.chosenSlot);
    if (!other) throw new Error('default design needs two real roots');
    m.chooseRoot(other.slot);
    expect(m.chosenSlot).toBe(other.slot);
    expect(pose(m).phi).toBeCloseTo(other.pose.phi, 12);
    const t = m.state.theta;
    m.setTheta([t[0] + 0.5 * DEG, t[1], t[2]]);
    expect(m.chosenSlot).toBe(other.slot);
    const roots = threeRRRForward(m.state.geometry, m.state.theta);
    const nearest = Math.min(...roots.map((r) => phiDistance(r.phi, m.chosenRoot?.phi ?? { re: 0, im: 0 })));
    expect(nearest).toBeLessThan(1e-9);
  });

  test('switching to inverse mode and back keeps the chosen assembly', () => {
    const m = model();
    const other = m.roots.find((r) => r.real && r.slot !== m.chosenSlot);
    if (other) m.chooseRoot(other.slot);
    const before = pose(m);
    m.setMode('ik');
    expect(pose(m)).toEqual(before);
    m.setMode('fk');
    expect(pose(m).x).toBeCloseTo(before.x, 9);
    expect(pose(m).phi).toBeCloseTo(before.phi, 9);
  });
});

describe('inverse mode', () => {
  test('moving G translates the platform (φ kept) and the angles are threeRRRInverse for the chosen working modes', () => {
    const m = model('ik');
    const phi = m.state.target.phi;
    m.setTarget({ ...m.state.target, x: 1.05, y: 0.55 });
    expect(pose(m)).toEqual({ x: 1.05, y: 0.55, phi });
    const index = THREE_RRR_WORKING_MODES.findIndex((wm) => wm.every((s, i) => s === m.state.workingModes[i]));
    const expected = threeRRRInverse(m.state.geometry, pose(m))[index];
    expect(expected).toBeDefined();
    m.posture.theta.forEach((t, i) => { expect(t).toBeCloseTo(expected?.[i] ?? Number.NaN, 12); });
  });

  test('turning B rotates the platform about G', () => {
    const m = model('ik');
    const G = { ...m.posture.G };
    const B = m.posture.B;
    const around = (p: Vec2, a: number): Vec2 => ({
      x: G.x + (p.x - G.x) * Math.cos(a) - (p.y - G.y) * Math.sin(a),
      y: G.y + (p.x - G.x) * Math.sin(a) + (p.y - G.y) * Math.cos(a),
    });
    m.rotateTowards(around(B, 10 * DEG));
    expect(m.posture.G).toEqual(G);
    expect(wrapAngle(m.state.target.phi - THREE_RRR_DEFAULT.target.phi)).toBeCloseTo(10 * DEG, 12);
  });

  test.each([0, 1, 2] as const)('flipping chain %i changes only that chain', (chain) => {
    const m = model('ik');
    const before = [...m.posture.theta];
    const wm = [...m.state.workingModes];
    m.flipWorkingMode(chain);
    expect(m.state.workingModes[chain]).toBe(-(wm[chain] ?? 0));
    m.posture.theta.forEach((t, i) => {
      if (i === chain) expect(Math.abs(wrapAngle(t - (before[i] ?? 0)))).toBeGreaterThan(1 * DEG);
      else expect(t).toBe(before[i]);
    });
  });

  test('outside the workspace the chains that cannot reach keep their angles and the robot is drawn broken, never NaN', () => {
    const m = model('ik');
    const before = [...m.posture.theta];
    m.setTarget({ ...m.state.target, x: 5, y: 5 });
    const p = m.posture;
    expect(p.closed).toBe(false);
    expect(p.reason).toBe('ik-outside-workspace');
    p.theta.forEach((t, i) => { expect(t).toBe(before[i]); });
    for (const q of [p.D, p.E, p.F, ...p.ends]) expect(Number.isFinite(q.x + q.y)).toBe(true);
  });
});

describe('rubber drags keep the pose', () => {
  type Move = [string, (m: ThreeRRRModel) => boolean, readonly string[]];
  const moves: Move[] = [
    ['Q along the x axis', (m) => m.moveQ(m.state.geometry.Qx + 0.1), ['Qx', 'a2']],
    ['R', (m) => m.moveR({ x: m.posture.R.x - 0.1, y: m.posture.R.y + 0.05 }), ['Rx', 'Ry', 'a3']],
    ['D', (m) => m.moveElbow(0, { x: m.posture.D.x + 0.05, y: m.posture.D.y - 0.07 }), ['a1', 'b1']],
    ['E', (m) => m.moveElbow(1, { x: m.posture.E.x - 0.06, y: m.posture.E.y + 0.04 }), ['a2', 'b2']],
    ['F', (m) => m.moveElbow(2, { x: m.posture.F.x + 0.03, y: m.posture.F.y + 0.06 }), ['a3', 'b3']],
    ['A', (m) => m.moveA({ x: m.posture.A.x - 0.05, y: m.posture.A.y - 0.03 }), ['h', 'b1', 'b2', 'b3']],
  ];
  const cases = (['fk', 'ik'] as const).flatMap((mode) => moves.map(([name, move, changed]) => [mode, name, move, changed] as const));

  test.each(cases)('%s mode, dragging %s', (mode, _name, move, changed) => {
    const m = model(mode);
    const before = pose(m);
    const g0 = { ...m.state.geometry };
    const wm0 = [...m.state.workingModes];
    const elbows0 = [m.posture.D, m.posture.E, m.posture.F];
    expect(move(m)).toBe(true);
    const after = pose(m);
    expect(after.x).toBeCloseTo(before.x, 12);
    expect(after.y).toBeCloseTo(before.y, 12);
    expect(wrapAngle(after.phi - before.phi)).toBeCloseTo(0, 12);
    for (const [key, value] of Object.entries(m.state.geometry)) {
      if (changed.includes(key)) expect(value).not.toBeCloseTo(g0[key as keyof typeof g0], 6);
      else expect(value).toBe(g0[key as keyof typeof g0]);
    }
    expect([...m.state.workingModes]).toEqual(wm0);
    expect(threeRRRLoopResidual(m.state.geometry, m.posture.theta, after)).toBeLessThan(1e-9);
    // Elbows of the chains not dragged stay put (Q and R drags keep their elbow too).
    const moved = { Q: -1, R: -1, D: 0, E: 1, F: 2, A: -1 }[_name.split(' ')[0] ?? ''] ?? -1;
    [m.posture.D, m.posture.E, m.posture.F].forEach((e, i) => {
      if (i !== moved) expect(distance(e, elbows0[i] ?? e)).toBeLessThan(1e-12);
    });
  });

  test.each([
    ['D onto P (a1 = 0)', (m: ThreeRRRModel) => m.moveElbow(0, { x: 0, y: 0 })],
    ['E onto B (b2 = 0)', (m: ThreeRRRModel) => m.moveElbow(1, m.posture.B)],
    ['A onto G (h = 0)', (m: ThreeRRRModel) => m.moveA(m.posture.G)],
    ['Q beyond the offset range', (m: ThreeRRRModel) => m.moveQ(20)],
    ['Q to NaN', (m: ThreeRRRModel) => m.moveQ(Number.NaN)],
    ['R onto F (a3 = 0)', (m: ThreeRRRModel) => m.moveR(m.posture.F)],
  ])('refuses %s and leaves the state as it was', (_name, move) => {
    const m = model();
    const before = m.state;
    expect(move(m)).toBe(false);
    expect(m.state).toBe(before);
  });
});

describe('ThreeRRRModel.checkpoint', () => {
  test('restores the state and every tracked root in its slot, after a change that renumbered them', () => {
    const m = model('fk');
    // Follow the roots a while, then pick another real one, so the slots are no longer the solver's fresh order.
    for (let k = 1; k <= 40; k++) m.setTheta([m.state.theta[0] + DEG, m.state.theta[1], m.state.theta[2]]);
    const other = m.roots.find((r) => r.real && r.slot !== m.chosenSlot);
    if (other) m.chooseRoot(other.slot);
    const state = m.state;
    const roots = m.roots.map((r) => ({ ...r }));
    const chosen = m.chosenSlot;
    const restore = m.checkpoint();
    m.apply({ geometry: { ...m.state.geometry, a1: 0.3 } });
    expect(m.roots.map((r) => ({ ...r }))).not.toEqual(roots);
    restore();
    expect(m.state).toEqual(state);
    expect(m.roots.map((r) => ({ ...r }))).toEqual(roots);
    expect(m.chosenSlot).toBe(chosen);
  });
});

describe('ThreeRRRModel inputs stay inside what a link restores', () => {
  test('crank angles and the platform orientation are kept in (−180°, 180°]', () => {
    const m = model('fk');
    const [t1, t2, t3] = m.state.theta;
    m.setTheta([t1 + 2 * Math.PI, t2 - 4 * Math.PI, t3]);
    expect(m.state.theta[0]).toBeCloseTo(wrapAngle(t1), 12);
    expect(m.state.theta[1]).toBeCloseTo(wrapAngle(t2), 12);
    const ik = model('ik');
    ik.setTarget({ ...ik.state.target, phi: (410 * Math.PI) / 180 });
    expect(ik.state.target.phi).toBeCloseTo((50 * Math.PI) / 180, 12);
  });
});

describe('inverse mode from an open forward posture', () => {
  test('from a complex root it says it starts from the last real posture, until the robot moves', () => {
    const m = new ThreeRRRModel();
    const complex = m.roots.find((r) => !r.real);
    if (!complex) throw new Error('the default has complex roots');
    m.chooseRoot(complex.slot);
    m.setMode('ik');
    expect(m.startedFromLastReal).toBe(true);
    expect(m.posture.pose).not.toBeNull();
    m.setTarget({ ...m.state.target, x: m.state.target.x + 0.01 });
    expect(m.startedFromLastReal).toBe(false);
    m.setMode('fk');
    m.setMode('ik');
    expect(m.startedFromLastReal).toBe(false);
  });
});
