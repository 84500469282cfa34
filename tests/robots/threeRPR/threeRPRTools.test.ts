// The 3-RPR's tools adapters (dexterity and paths) read the lab's model as the core does: κ, leg forces in equilibrium, the map at the shown φ, and path samples that round-trip to the posture they name.
import { describe, expect, test } from 'vitest';
import {
  threeRPRConditionNumber,
  threeRPRForward,
  threeRPRInverse,
  threeRPRShape,
  OUTSIDE_WORKSPACE,
  type Pose,
  type ThreeRPRGeometry,
} from '../../../src/core';
import { computeMap } from '../../../src/view/dexterity/mapJob';
import { ThreeRPRModel } from '../../../src/robots/threeRPR/model/ThreeRPRModel';
import { THREE_RPR_LAB_PRESETS } from '../../../src/robots/threeRPR/model/threeRPRPresets';
import { threeRPRDexterity } from '../../../src/robots/threeRPR/tools/dexterityTools';
import { THREE_RPR_MAP_KERNELS } from '../../../src/robots/threeRPR/tools/mapKernels';
import { pathRobot, THREE_RPR_PATH_SPEC } from '../../../src/robots/threeRPR/tools/pathTools';
import { parsePathQuery } from '../../../src/model/pathQuery';

const model = (id: string): ThreeRPRModel => {
  const preset = THREE_RPR_LAB_PRESETS.find((p) => p.id === id);
  if (!preset) throw new Error(`no preset ${id}`);
  return new ThreeRPRModel(preset.state);
};

/** Bi of a pose (the conventions: φ the direction of B1→B2, B3 left of it at the angle β at B1). */
function vertices(g: ThreeRPRGeometry, p: Pose): [number, number][] {
  const beta = Math.acos((g.d1 * g.d1 + g.d3 * g.d3 - g.d2 * g.d2) / (2 * g.d1 * g.d3));
  return [
    [p.x, p.y],
    [p.x + g.d1 * Math.cos(p.phi), p.y + g.d1 * Math.sin(p.phi)],
    [p.x + g.d3 * Math.cos(p.phi + beta), p.y + g.d3 * Math.sin(p.phi + beta)],
  ];
}

describe('the 3-RPR dexterity adapter', () => {
  test.each(['default', 'literature', 'cusp'])('%s: κ is the core’s at the drawn posture, ℓ the platform’s circumradius', (id) => {
    const m = model(id);
    const tools = threeRPRDexterity(m, null);
    const pose = m.posture.pose;
    expect(pose).not.toBeNull();
    if (!pose) return;
    expect(tools.gripper()).toEqual(pose);
    expect(tools.kappa()).toBe(threeRPRConditionNumber(m.state.geometry, m.posture.rho, pose));
    expect(tools.characteristicLength()).toBe(threeRPRShape(m.state.geometry).circumradius);
    expect(tools.legs).toBe(true);
  });

  test('the leg forces hold the load: the legs’ forces along their lines balance the force and the moment about B1', () => {
    const m = model('default');
    const pose = m.posture.pose as Pose;
    const g = m.state.geometry;
    const A: [number, number][] = [[0, 0], [g.A2x, 0], [g.A3x, g.A3y]];
    const B = vertices(g, pose);
    const load = { Fx: 0.3, Fy: -1, M: 0.2 };
    const f = threeRPRDexterity(m, null).efforts(load);
    expect(f).not.toBeNull();
    if (!f) return;
    // Actuator force f_i pushes B_i away from A_i along the unit leg direction; with the load, the platform is in equilibrium.
    let Fx = load.Fx, Fy = load.Fy, M = load.M;
    for (let i = 0; i < 3; i++) {
      const [ax, ay] = A[i] as [number, number];
      const [bx, by] = B[i] as [number, number];
      const len = Math.hypot(bx - ax, by - ay);
      const ux = (bx - ax) / len, uy = (by - ay) / len;
      const fi = f[i] as number;
      Fx += fi * ux;
      Fy += fi * uy;
      M += (bx - pose.x) * fi * uy - (by - pose.y) * fi * ux;
    }
    expect(Math.abs(Fx)).toBeLessThan(1e-9);
    expect(Math.abs(Fy)).toBeLessThan(1e-9);
    expect(Math.abs(M)).toBeLessThan(1e-9);
  });

  test('the map is drawn at the shown φ, and its cells inside hold 1/κ of the pose there', () => {
    const m = model('default');
    const tools = threeRPRDexterity(m, null);
    const { task, joint } = tools.mapRequests(40);
    expect(joint).toBeNull();
    expect(task).toMatchObject({ kind: '3rpr-task', phi: m.posture.phi });
    const map = computeMap(THREE_RPR_MAP_KERNELS, task);
    expect(map).not.toBeNull();
    if (!map) return;
    const { grid, values } = map;
    let inside = 0;
    for (let j = 0; j < grid.rows; j += 3) {
      for (let i = 0; i < grid.columns; i += 3) {
        const v = values[j * grid.columns + i] as number;
        if (v === OUTSIDE_WORKSPACE) continue;
        inside++;
        const x = grid.xMin + ((i + 0.5) * (grid.xMax - grid.xMin)) / grid.columns;
        const y = grid.yMin + ((j + 0.5) * (grid.yMax - grid.yMin)) / grid.rows;
        const pose = { x, y, phi: m.posture.phi };
        const rho = threeRPRInverse(m.state.geometry, pose);
        expect(v).toBeCloseTo(1 / threeRPRConditionNumber(m.state.geometry, rho, pose), 5);
      }
    }
    expect(inside).toBeGreaterThan(10);
  });
});

describe('the 3-RPR path adapter', () => {
  test('its joint columns are the leg lengths (lengths, not angles), with φ and no branch labels', () => {
    expect(THREE_RPR_PATH_SPEC.joints.map((j) => [j.column, j.unit])).toEqual([
      ['rho1', 'length'],
      ['rho2', 'length'],
      ['rho3', 'length'],
    ]);
    expect(THREE_RPR_PATH_SPEC.orientation).toBe(true);
    expect(THREE_RPR_PATH_SPEC.labels).toEqual([]);
  });

  test('the link example parses as the 3-RPR reads it', () => {
    for (const value of THREE_RPR_PATH_SPEC.example.split(' or ')) {
      for (const one of value.split(', ')) expect(parsePathQuery(one, THREE_RPR_PATH_SPEC).ok, one).toBe(true);
    }
  });

  test('an inverse path’s samples round-trip: each sample’s ρ is the inverse of its pose, and showing it moves the platform there', () => {
    const m = model('default');
    m.setMode('ik');
    const robot = pathRobot(m);
    const start = m.state.target;
    const parsed = parsePathQuery(`seg_${String(start.x)}_${String(start.y)}_${String(start.x + 0.1)}_${String(start.y - 0.05)}`, THREE_RPR_PATH_SPEC);
    expect(parsed.ok).toBe(true);
    if (!parsed.ok) return;
    const tracked = robot.track(parsed.value, 20, robot.phi());
    const reached = tracked.samples.filter((s) => s.reachable);
    expect(reached.length).toBeGreaterThan(10);
    for (const s of reached) {
      const rho = threeRPRInverse(m.state.geometry, { x: s.pose.x, y: s.pose.y, phi: s.pose.phi ?? 0 });
      for (let i = 0; i < 3; i++) expect(s.theta[i]).toBeCloseTo(rho[i] as number, 9);
    }
    const last = reached[reached.length - 1];
    if (!last) return;
    robot.show(last);
    expect(m.state.target.x).toBeCloseTo(last.pose.x, 12);
    expect(m.state.target.y).toBeCloseTo(last.pose.y, 12);
  });

  test('a forward path follows one assembly: showing a sample sets the legs and picks the root at the sample’s φ', () => {
    const m = model('default');
    const robot = pathRobot(m);
    const rho = robot.theta();
    const tracked = robot.track({ mode: 'fk', path: { from: rho, to: rho.map((r, i) => r + (i === 1 ? -0.05 : 0.05)) } }, 20, robot.phi());
    const last = tracked.samples[tracked.samples.length - 1];
    expect(last?.reachable).toBe(true);
    if (!last) return;
    robot.show(last);
    expect(m.posture.rho.map((r) => Number(r.toFixed(12)))).toEqual(last.theta.map((r) => Number(r.toFixed(12))));
    expect(m.chosenRoot?.real).toBe(true);
    expect(m.chosenRoot?.phi.re).toBeCloseTo(last.pose.phi ?? Number.NaN, 6);
    // The sample's pose is a root of the core's forward problem at its lengths.
    const roots = threeRPRForward(m.state.geometry, [last.theta[0] as number, last.theta[1] as number, last.theta[2] as number]);
    expect(Math.min(...roots.filter((r) => r.real).map((r) => Math.abs(r.pose.phi - (last.pose.phi ?? 0))))).toBeLessThan(1e-6);
  });
});
