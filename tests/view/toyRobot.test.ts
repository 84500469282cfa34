// The shared dexterity and path code with a robot it has never heard of (issue 21): a toy 2-DOF polar arm (a turning joint θ at the origin and a prismatic one ρ, gripper P = ρ·(cos θ, sin θ), stroke ρ ∈ [0.5, 2]) supplies its adapter, kernel and spec, and the shared map job, map client, CSV, link value and plots work with it: no switch on a robot's id anywhere in them.
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, test } from 'vitest';
import { OUTSIDE_WORKSPACE, taskPathFunction, trackedPath, type PathSample, type PathSolver, type TaskPath, type Vec2 } from '../../src/core';
import { parsePathCsv, pathCsv, pathCsvColumns, pathCsvRows } from '../../src/model/pathCsv';
import { parsePathQuery, pathQueryValue, type PathDefinition } from '../../src/model/pathQuery';
import type { PathRobotSpec } from '../../src/model/pathRobot';
import { plotSeries } from '../../src/model/pathSession';
import { MapClient } from '../../src/view/dexterity/mapClient';
import { computeMap, fittedGrid, mapKernel, type MapResult } from '../../src/view/dexterity/mapJob';
import type { DexterityAdapter } from '../../src/view/dexterity/types';

const RHO_MIN = 0.5;
const RHO_MAX = 2;
const DEG = 180 / Math.PI;

/** 1/κ of the toy's Jacobian [[−ρ sin θ, cos θ], [ρ cos θ, sin θ]]: its singular values are ρ and 1 (columns orthogonal). */
const inverseKappa = (rho: number): number => Math.min(rho, 1) / Math.max(rho, 1);

// ——— Dexterity: the toy's map kernel and adapter ———

type ToyMap = { kind: 'toy-task'; rhoMin: number; rhoMax: number; size: number };
const TOY_KERNELS = {
  'toy-task': mapKernel<ToyMap>({
    grid: (r, size) => fittedGrid({ xMin: -r.rhoMax, xMax: r.rhoMax, yMin: -r.rhoMax, yMax: r.rhoMax }, size),
    fill: (r, band, out) => {
      const dx = (band.xMax - band.xMin) / band.columns, dy = (band.yMax - band.yMin) / band.rows;
      for (let j = 0; j < band.rows; j++) {
        for (let i = 0; i < band.columns; i++) {
          const rho = Math.hypot(band.xMin + (i + 0.5) * dx, band.yMin + (j + 0.5) * dy);
          out[j * band.columns + i] = rho >= r.rhoMin && rho <= r.rhoMax ? inverseKappa(rho) : OUTSIDE_WORKSPACE;
        }
      }
    },
  }),
};

/** The toy's lab model: its inputs. */
const toy = { theta: 0.4, rho: 1.5 };
const gripper = (): Vec2 => ({ x: toy.rho * Math.cos(toy.theta), y: toy.rho * Math.sin(toy.theta) });
const toyDexterity: DexterityAdapter = {
  characteristicLength: () => RHO_MAX / 2,
  gripper,
  kappa: () => 1 / inverseKappa(toy.rho),
  efforts: (load) => {
    const c = Math.cos(toy.theta), s = Math.sin(toy.theta);
    // −Jᵀ·F: a torque at the turning joint, a force along the prismatic one.
    return [-toy.rho * (-s * load.Fx + c * load.Fy), -(c * load.Fx + s * load.Fy)];
  },
  ellipses: () => ({ velocity: { major: Math.max(toy.rho, 1), minor: Math.min(toy.rho, 1), angle: 0, unbounded: false }, force: { major: 1, minor: 1, angle: 0, unbounded: false }, rotationGain: null }),
  mapRequests: (size) => ({ task: { kind: 'toy-task', rhoMin: RHO_MIN, rhoMax: RHO_MAX, size } satisfies ToyMap, joint: null }),
  mapKernels: TOY_KERNELS,
  // No worker in a unit test: the client's main-thread fallback runs the kernel.
  mapWorker: null,
  mapsFollowPosture: false,
};

describe('the shared map job and client with a toy robot', () => {
  const request = toyDexterity.mapRequests(64).task;

  test('the job lays the toy kernel over its grid: 1/κ at every cell centre inside the stroke, outside elsewhere, and the GCI their mean', () => {
    const result = computeMap(toyDexterity.mapKernels, request);
    expect(result).not.toBeNull();
    if (!result) return;
    const { grid, values } = result;
    expect(Math.max(grid.columns, grid.rows)).toBeLessThanOrEqual(66);
    expect(grid.xMin).toBeLessThan(-RHO_MAX);
    expect(grid.yMax).toBeGreaterThan(RHO_MAX);
    const dx = (grid.xMax - grid.xMin) / grid.columns, dy = (grid.yMax - grid.yMin) / grid.rows;
    let sum = 0, inside = 0;
    for (let j = 0; j < grid.rows; j++) {
      for (let i = 0; i < grid.columns; i++) {
        const rho = Math.hypot(grid.xMin + (i + 0.5) * dx, grid.yMin + (j + 0.5) * dy);
        const v = values[j * grid.columns + i] as number;
        if (rho < RHO_MIN || rho > RHO_MAX) expect(v).toBe(OUTSIDE_WORKSPACE);
        else {
          expect(Math.abs(v - inverseKappa(rho))).toBeLessThan(1e-6);
          sum += v;
          inside++;
        }
      }
    }
    expect(inside).toBeGreaterThan(1000);
    expect(result.gci).toBeCloseTo(sum / inside, 5);
  });

  test('where no worker runs, the client computes the toy map on the main thread in bands: the same values as the whole job', async () => {
    const whole = computeMap(toyDexterity.mapKernels, request) as MapResult;
    const banded = await new Promise<MapResult | null>((resolve) => {
      new MapClient(null, toyDexterity.mapKernels, (_target, result) => {
        resolve(result);
      }).request('task', request);
    });
    expect(banded).not.toBeNull();
    expect(banded?.grid).toEqual(whole.grid);
    expect([...(banded?.values ?? [])]).toEqual([...whole.values]);
    expect(banded?.gci).toBeCloseTo(whole.gci, 12);
  });

  test('a request no kernel of the robot knows is refused with a RangeError naming its kind, never a map of another robot', () => {
    expect(() => computeMap(toyDexterity.mapKernels, { kind: 'five-bar-task', size: 32 })).toThrow(/five-bar-task/);
  });

  test('the toy adapter reads its model now: the gripper and κ follow the inputs', () => {
    toy.theta = Math.PI / 2;
    toy.rho = 0.8;
    expect(toyDexterity.gripper()?.y).toBeCloseTo(0.8, 12);
    expect(toyDexterity.kappa()).toBeCloseTo(1.25, 12);
  });
});

// ——— Paths: the toy's spec and tracked paths ———

const TOY_SPEC: PathRobotSpec = {
  joints: [
    { key: 'theta', label: 'θ', column: 'theta_deg', unit: 'deg' },
    { key: 'rho', label: 'ρ', column: 'rho', unit: 'length' },
  ],
  orientation: false,
  labels: [],
  example: 'seg_1_0_3_0 or joint_30_1_60_1.5',
  jointDelta: 0.25,
};

/** The toy's inverse kinematics along a task path: one solution, reachable within the stroke (the arm keeps its last ρ outside). */
function toySolver(path: TaskPath): PathSolver {
  const at = taskPathFunction(path);
  return (s, from) => {
    const [x = 0, y = 0] = at(s);
    const rho = Math.hypot(x, y);
    const reachable = rho >= RHO_MIN && rho <= RHO_MAX;
    const sample: PathSample = {
      s,
      pose: { x, y },
      theta: [Math.atan2(y, x), reachable ? rho : (from?.theta[1] ?? rho)],
      reachable,
      assemblyMode: null,
      workingModes: null,
      phiIm: 0,
      measures: reachable ? { type1: [], type2: rho, inverseKappa: inverseKappa(rho) } : null,
    };
    return sample;
  };
}

const parameters = Array.from({ length: 101 }, (_, k) => k / 100);
// From ρ = 1 out to ρ = 3 along the x axis, then back a little above it: it leaves the stroke at ρ = 2 (s = 1/2).
const leaving = trackedPath(toySolver({ shape: { kind: 'segment', from: { x: 1, y: 0.1 }, to: { x: 3, y: 0.1 } } }), parameters);

describe('the shared path code with a toy robot', () => {
  test('tracking finds the toy leaving its stroke where ρ = 2', () => {
    const exit = leaving.events.find((e) => e.kind === 'exit');
    expect(exit).toBeDefined();
    expect(Math.abs(Math.hypot(exit?.sample.pose.x ?? 0, exit?.sample.pose.y ?? 0) - RHO_MAX)).toBeLessThan(1e-8);
  });

  test('the CSV names the toy columns, writes θ in degrees and ρ as a length, and reads them back to 1e-10', () => {
    const text = pathCsv(TOY_SPEC, leaving);
    const lines = text.trimEnd().split('\n');
    expect(lines[0]).toBe('s,x,y,theta_deg,rho,reachable,singular,inverse_kappa');
    expect(pathCsvColumns(TOY_SPEC)).toHaveLength(8);
    const first = (lines[1] ?? '').split(',');
    expect(Number(first[3])).toBeCloseTo(Math.atan2(0.1, 1) * DEG, 9);
    expect(Number(first[4])).toBeCloseTo(Math.hypot(1, 0.1), 9);
    const parsed = parsePathCsv(text, TOY_SPEC);
    expect(parsed.ok).toBe(true);
    if (!parsed.ok) return;
    const rows = pathCsvRows(leaving);
    expect(parsed.table.angles).toHaveLength(rows.length);
    rows.forEach(({ sample }, k) => {
      const back = parsed.table.angles?.[k] ?? [];
      expect(Math.abs((back[0] ?? NaN) - (sample.theta[0] as number))).toBeLessThan(1e-10);
      expect(Math.abs((back[1] ?? NaN) - (sample.theta[1] as number))).toBeLessThan(1e-10);
    });
  });

  test('a file without the toy columns is refused naming what the toy reads', () => {
    const parsed = parsePathCsv('s,theta1_deg,theta2_deg\n0,1,2\n1,2,3\n', TOY_SPEC);
    expect(parsed.ok).toBe(false);
    if (parsed.ok) return;
    expect(parsed.notice.values.angles).toBe('theta_deg, rho');
  });

  test('a joint path of mixed units goes into a link and back: θ in degrees, ρ as a length', () => {
    const def: PathDefinition = { mode: 'fk', path: { from: [30 / DEG, 1.2], to: [90 / DEG, 1.8] } };
    const value = pathQueryValue(def, undefined, TOY_SPEC.joints.map((j) => j.unit === 'length'));
    expect(value).toBe('joint_30_1.2_90_1.8');
    const parsed = parsePathQuery(value, TOY_SPEC);
    expect(parsed.ok).toBe(true);
    if (!parsed.ok || parsed.value.mode !== 'fk') return;
    [...parsed.value.path.from, ...parsed.value.path.to].forEach((v, i) => {
      expect(Math.abs(v - ([...def.path.from, ...def.path.to][i] as number))).toBeLessThan(1e-12);
    });
  });

  test.each([
    ['seg_1_0_3_0~phi_0_10', 'noticePath'],
    ['joint_30_1_60', 'noticePath'],
    ['joint_30_1_60_999', 'noticeOutOfRange'],
  ])('the toy refuses %s (%s), giving its own example', (raw, id) => {
    const parsed = parsePathQuery(raw, TOY_SPEC);
    expect(parsed.ok).toBe(false);
    if (parsed.ok) return;
    expect(parsed.notice.id).toBe(id);
    if (id === 'noticePath') expect(parsed.notice.values.example).toBe(TOY_SPEC.example);
  });

  test('the plots draw the toy joints with their units in inverse mode, gaps where it cannot follow', () => {
    const series = plotSeries(leaving.samples, 'ik', TOY_SPEC);
    expect(series.map((s) => [s.key, s.label, s.unit])).toEqual([['theta', 'θ', 'deg'], ['rho', 'ρ', 'length'], ['inverseKappa', '1/κ', 'ratio']]);
    const rho = series[1]?.values ?? [];
    expect(rho[0]).toBeCloseTo(Math.hypot(1, 0.1), 12);
    expect(rho.at(-1)).toBeNull();
    expect(plotSeries(leaving.samples, 'fk', TOY_SPEC).map((s) => s.key)).toEqual(['x', 'y', 'inverseKappa']);
  });
});

// ——— No robot is named in the shared features ———

describe('the shared dexterity and path code names no robot', () => {
  const root = join(import.meta.dirname, '../../src');
  const files = [
    ...readdirSync(join(root, 'view/dexterity')).map((f) => `view/dexterity/${f}`),
    ...readdirSync(join(root, 'view/paths')).map((f) => `view/paths/${f}`),
    'view/dexterityHook.ts', 'view/pathHook.ts', 'view/robotTools.ts',
    'model/pathCsv.ts', 'model/pathQuery.ts', 'model/pathSession.ts', 'model/pathRobot.ts', 'model/dexterityQuery.ts', 'model/warmUp.ts',
  ];
  test.each(files)('%s: no robot id in its code and no import of a robot folder', (file) => {
    // Comments may give a robot as an example; code may not switch on one.
    const code = readFileSync(join(root, file), 'utf8').replace(/\/\*[\s\S]*?\*\//g, '').replace(/\/\/.*$/gm, '');
    expect(code).not.toMatch(/['"`](five-bar|3rrr|3rpr)['"`]/);
    expect(code).not.toMatch(/from '[^']*robots\//);
    expect(code).not.toMatch(/\b(fiveBar|threeRRR|threeRPR)[A-Z]\w*\(/);
  });
});
