// 3-RPR paths and dexterity map: inverse paths (one solution, stroke ends as exit/entry, type-2 crossings), forward paths following one root (continuity, closure, leaving the stroke, turning complex), no type-1 events, measures and the map against the per-posture functions.
import { describe, expect, test } from 'vitest';
import {
  OUTSIDE_WORKSPACE,
  THREE_RPR_PRESETS,
  arcsBounds,
  threeRPRConditionNumber,
  threeRPRDexterityMap,
  threeRPRForward,
  threeRPRForwardPath,
  threeRPRInverse,
  threeRPRInversePath,
  threeRPRJacobians,
  threeRPRPathMeasures,
  threeRPRTaskSingularCurves,
  threeRPRWorkspace,
  type ThreeRPRPreset,
} from '../../../src/core';
import { angleDistance } from './threeRPRTestUtils';

const preset = (id: ThreeRPRPreset['id']): ThreeRPRPreset => THREE_RPR_PRESETS.find((p) => p.id === id) as ThreeRPRPreset;
const def = preset('default');
const g = def.geometry;
const start = threeRPRForward(g, def.rho).filter((r) => r.real).reduce((a, b) => (angleDistance(b.phi.re, def.phi) < angleDistance(a.phi.re, def.phi) ? b : a));

describe('threeRPRInversePath', () => {
  test('one solution per sample: the legs of the pose, reachable exactly within the stroke; stroke ends are exit and entry events', () => {
    // A long segment of B1 that leaves the workspace and comes back in.
    const path = threeRPRInversePath(g, { shape: { kind: 'segment', from: { x: start.pose.x, y: start.pose.y }, to: { x: start.pose.x - 3, y: start.pose.y + 0.5 } }, phi: [start.pose.phi, start.pose.phi] }, 400);
    for (const s of path.samples) {
      const rho = threeRPRInverse(g, { x: s.pose.x, y: s.pose.y, phi: s.pose.phi ?? 0 });
      expect(s.theta).toEqual(rho);
      expect(s.reachable).toBe(rho.every((r) => r >= g.rmin && r <= g.rmax));
      expect(s.workingModes).toBeNull();
    }
    const exits = path.events.filter((e) => e.kind === 'exit');
    expect(exits.length).toBeGreaterThanOrEqual(1);
    for (const e of path.events.filter((q) => q.kind === 'exit' || q.kind === 'entry')) {
      // At the event a leg is at a stroke end (to the bisection's 1e-10 in s over a 3-long segment).
      const gap = Math.min(...(e.sample.theta as number[]).map((r) => Math.min(Math.abs(r - g.rmin), Math.abs(r - g.rmax))));
      expect(gap).toBeLessThan(1e-8);
    }
    expect(path.events.some((e) => e.kind === 'type1')).toBe(false);
  });

  test('a path across the type-2 curve has a type2 event where det A vanishes, the leg lines concurrent', () => {
    const phi = start.pose.phi;
    const curve = threeRPRTaskSingularCurves(g, phi).find((c) => c.length > 10);
    expect(curve).toBeDefined();
    if (!curve) return;
    const mid = curve[Math.floor(curve.length / 2)] as { x: number; y: number };
    const next = curve[Math.floor(curve.length / 2) + 1] as { x: number; y: number };
    // Across the curve at its middle vertex, along its normal.
    const tx = next.x - mid.x, ty = next.y - mid.y, n = Math.hypot(tx, ty);
    const nx = -ty / n, ny = tx / n, d = 0.02;
    const path = threeRPRInversePath(g, { shape: { kind: 'segment', from: { x: mid.x - d * nx, y: mid.y - d * ny }, to: { x: mid.x + d * nx, y: mid.y + d * ny } }, phi: [phi, phi] }, 50);
    const events = path.events.filter((e) => e.kind === 'type2');
    expect(events).toHaveLength(1);
    const e = events[0];
    if (!e) return;
    const rho = e.sample.theta as [number, number, number];
    expect(Math.abs(threeRPRJacobians(g, rho, { x: e.sample.pose.x, y: e.sample.pose.y, phi }).type2)).toBeLessThan(1e-8);
  });
});

describe('threeRPRForwardPath', () => {
  test('follows one root: every real sample closes its legs, φ moves continuously, and it stays reachable inside the stroke', () => {
    const to: [number, number, number] = [def.rho[0] - 0.2, def.rho[1] + 0.15, def.rho[2] + 0.1];
    const path = threeRPRForwardPath(g, { from: def.rho, to }, start.phi.re, 200);
    expect(path.samples[0]?.pose.phi).toBeCloseTo(start.phi.re, 12);
    let previous = path.samples[0];
    for (const s of path.samples) {
      if (s.reachable) {
        const rho = threeRPRInverse(g, { x: s.pose.x, y: s.pose.y, phi: s.pose.phi ?? 0 });
        rho.forEach((r, i) => { expect(Math.abs(r - (s.theta[i] as number))).toBeLessThan(1e-9); });
        expect(s.measures).not.toBeNull();
      }
      if (previous) expect(angleDistance(s.pose.phi ?? 0, previous.pose.phi ?? 0)).toBeLessThan(0.05);
      previous = s;
    }
    expect(path.samples.every((s) => s.workingModes === null && s.assemblyMode === null)).toBe(true);
  });

  test('a leg driven past its stroke end is an exit event at that end, the root still real there', () => {
    // Lengthening leg 3 alone keeps the default's root real up to rmax (and beyond, as the kinematics ignores the stroke).
    const to: [number, number, number] = [def.rho[0], def.rho[1], g.rmax + 0.3];
    const path = threeRPRForwardPath(g, { from: def.rho, to }, start.phi.re, 300);
    expect(path.events).toHaveLength(1);
    const e = path.events[0];
    expect(e?.kind).toBe('exit');
    expect(Math.abs((e?.sample.theta[2] as number) - g.rmax)).toBeLessThan(1e-8);
    expect(e?.sample.phiIm).toBe(0);
    // Past it the root is real, the posture out of the stroke.
    const after = path.samples.filter((s) => (s.theta[2] as number) > g.rmax + 0.01);
    expect(after.length).toBeGreaterThan(10);
    expect(after.every((s) => !s.reachable && s.phiIm === 0)).toBe(true);
    expect(path.events.some((q) => q.kind === 'type1')).toBe(false);
  });

  test.each([0, 1, 2])('shortening leg %i towards rmin, the followed root meets another and turns complex first: an exit at a double root', (leg) => {
    const to = [...def.rho] as [number, number, number];
    to[leg] = g.rmin + 0.05;
    const path = threeRPRForwardPath(g, { from: def.rho, to }, start.phi.re, 300);
    const exits = path.events.filter((e) => e.kind === 'exit');
    expect(exits).toHaveLength(1);
    const e = exits[0];
    if (!e) return;
    const rho = e.sample.theta as [number, number, number];
    // Inside the stroke…
    expect(rho[leg]).toBeGreaterThan(g.rmin + 0.05);
    // …at a double root: two real roots within 1e-3 of the followed one.
    const real = threeRPRForward(g, rho).filter((r) => r.real && angleDistance(r.phi.re, e.sample.pose.phi ?? 0) < 1e-3);
    expect(real.length).toBeGreaterThanOrEqual(2);
    // Just past it the followed root is complex.
    const past = path.samples.find((s) => s.s > e.s);
    expect(past?.reachable).toBe(false);
    expect(Math.abs(past?.phiIm ?? 0)).toBeGreaterThan(0);
  });

  test('RangeError naming a bad joint path', () => {
    expect(() => threeRPRForwardPath(g, { from: [1, 1], to: [1, 1, 1] }, 0, 10)).toThrow(/^path\.from /);
    expect(() => threeRPRForwardPath(g, { from: [1, 1, 1], to: [1, -1, 1] }, 0, 10)).toThrow(/^path\.to\[1\] /);
  });
});

describe('measures and the dexterity map', () => {
  test('threeRPRPathMeasures is threeRPRJacobians’ type1, type2 and 1/threeRPRConditionNumber', () => {
    const m = threeRPRPathMeasures(g, def.rho, start.pose);
    const j = threeRPRJacobians(g, def.rho, start.pose);
    expect(m.type2).toBeCloseTo(j.type2, 14);
    m.type1.forEach((v, i) => { expect(v).toBeCloseTo(j.type1[i] as number, 14); });
    expect(Math.abs(m.inverseKappa - 1 / threeRPRConditionNumber(g, def.rho, start.pose))).toBeLessThan(1e-14);
  });

  test('the map holds 1/κ at each cell centre inside the workspace (to float32), OUTSIDE_WORKSPACE out of the stroke', () => {
    const phi = start.pose.phi;
    const b = arcsBounds(threeRPRWorkspace(g, phi));
    expect(b).not.toBeNull();
    if (!b) return;
    const grid = { xMin: b.xMin - 0.2, xMax: b.xMax + 0.2, yMin: b.yMin - 0.2, yMax: b.yMax + 0.2, columns: 40, rows: 30 };
    const map = threeRPRDexterityMap(g, phi, grid);
    let inside = 0;
    for (let j = 0; j < grid.rows; j++) {
      for (let i = 0; i < grid.columns; i++) {
        const x = grid.xMin + ((i + 0.5) * (grid.xMax - grid.xMin)) / grid.columns, y = grid.yMin + ((j + 0.5) * (grid.yMax - grid.yMin)) / grid.rows;
        const pose = { x, y, phi };
        const rho = threeRPRInverse(g, pose);
        const v = map[j * grid.columns + i] as number;
        if (!rho.every((r) => r >= g.rmin && r <= g.rmax)) {
          expect(v).toBe(OUTSIDE_WORKSPACE);
          continue;
        }
        inside++;
        const exact = 1 / threeRPRConditionNumber(g, rho, pose);
        expect(Math.abs(v - exact)).toBeLessThan(1e-6 * Math.max(1, exact));
      }
    }
    expect(inside).toBeGreaterThan(100);
  });
});
