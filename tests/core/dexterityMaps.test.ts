// Dexterity maps and the global conditioning index: every cell against the per-posture κ and kinematics, the outside marker, the index against a 1024² reference, bounds and bad input.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import {
  FIVE_BAR_WORKING_MODES,
  OUTSIDE_WORKSPACE,
  THREE_RRR_WORKING_MODES,
  arcsBounds,
  dexterityMapArray,
  fiveBarConditionNumber,
  fiveBarDexterityMap,
  fiveBarForwardBranch,
  fiveBarInverseBranch,
  fiveBarJointDexterityMap,
  fiveBarWorkspace,
  globalConditioningIndex,
  threeRRRConditionNumber,
  threeRRRDexterityMap,
  threeRRRInverseBranch,
  threeRRRWorkspace,
  type Arc,
  type DexterityGrid,
  type FiveBarGeometry,
  type ThreeRRRGeometry,
  type ThreeRRRWorkingModes,
  type WorkingModes,
} from '../../src/core';
import { geometryArb, namedGeometries } from './fiveBar/fiveBarArbitraries';
import { threeRRRCases } from './conditionTestUtils';
import { reachableGeometryAndPose } from './threeRRR/threeRRRTestUtils';

// Property runs and reference grids take seconds, and more on a shared machine under load: well past the 5 s default.
const SLOW = { timeout: 60_000 };

/** Cell centres of a grid, in storage order (row 0 at yMin). */
function* cells(grid: DexterityGrid): Generator<{ k: number; x: number; y: number }> {
  const dx = (grid.xMax - grid.xMin) / grid.columns;
  const dy = (grid.yMax - grid.yMin) / grid.rows;
  for (let j = 0; j < grid.rows; j++) {
    for (let i = 0; i < grid.columns; i++) yield { k: j * grid.columns + i, x: grid.xMin + (i + 0.5) * dx, y: grid.yMin + (j + 0.5) * dy };
  }
}

/** A grid over the workspace's bounding box, a little larger so the outside is sampled too. */
function gridAround(arcs: readonly Arc[], columns: number, rows: number): DexterityGrid {
  const b = arcsBounds(arcs);
  if (!b) throw new Error('an empty workspace');
  const mx = 0.05 * (b.xMax - b.xMin), my = 0.05 * (b.yMax - b.yMin);
  return { xMin: b.xMin - mx, xMax: b.xMax + mx, yMin: b.yMin - my, yMax: b.yMax + my, columns, rows };
}

/** The map value a posture's κ should give, stored as float32. */
const expectedValue = (kappa: number): number => Math.fround(1 / kappa);

/** Global index computed directly from the per-posture functions on a fine grid (independent of the map loops). */
function referenceIndex(grid: DexterityGrid, inverseKappa: (x: number, y: number) => number | null): number {
  let sum = 0, inside = 0;
  for (const { x, y } of cells(grid)) {
    const v = inverseKappa(x, y);
    if (v === null) continue;
    sum += v;
    inside++;
  }
  return sum / inside;
}

describe('fiveBarDexterityMap (task space)', SLOW, () => {
  const cases = namedGeometries.flatMap(([name, g]) => FIVE_BAR_WORKING_MODES.map((modes) => [name, modes.join(''), g, modes] as const));
  test.each(cases)('%s, modes %s: each cell is 1/κ of the inverse solution in those modes, or OUTSIDE_WORKSPACE', (_n, _m, g, modes) => {
    const grid = gridAround(fiveBarWorkspace(g), 37, 29);
    const map = fiveBarDexterityMap(g, modes, grid);
    expect(map.length).toBe(37 * 29);
    let inside = 0;
    for (const { k, x, y } of cells(grid)) {
      const theta = fiveBarInverseBranch(g, { x, y }, modes);
      const v = map[k] as number;
      if (!theta) {
        expect(v).toBe(OUTSIDE_WORKSPACE);
        continue;
      }
      inside++;
      expect(v).toBeCloseTo(expectedValue(fiveBarConditionNumber(g, theta[0], theta[1], { x, y })), 6);
    }
    expect(inside).toBeGreaterThan(20);
  });

  test('values are OUTSIDE_WORKSPACE or in [0, 1], never NaN (random designs and modes)', () => {
    fc.assert(
      fc.property(geometryArb, fc.integer({ min: 0, max: 3 }), (g, m) => {
        const arcs = fiveBarWorkspace(g);
        if (arcs.length === 0) return;
        const map = fiveBarDexterityMap(g, FIVE_BAR_WORKING_MODES[m] ?? [1, 1], gridAround(arcs, 24, 24));
        for (const v of map) expect(v === OUTSIDE_WORKSPACE || (v >= 0 && v <= 1)).toBe(true);
      }),
      { numRuns: 200 },
    );
  });

  test.each(namedGeometries.slice(0, 3))('%s: the global index at 256² is within 1 percent of a 1024² reference', (_n, g) => {
    const modes: WorkingModes = [1, -1];
    const arcs = fiveBarWorkspace(g);
    const coarse = gridAround(arcs, 256, 256);
    const { index, insideCells, area } = globalConditioningIndex(fiveBarDexterityMap(g, modes, coarse), coarse);
    const fine = gridAround(arcs, 1024, 1024);
    const reference = referenceIndex(fine, (x, y) => {
      const theta = fiveBarInverseBranch(g, { x, y }, modes);
      return theta ? 1 / fiveBarConditionNumber(g, theta[0], theta[1], { x, y }) : null;
    });
    expect(insideCells).toBeGreaterThan(1000);
    expect(Math.abs(index / reference - 1)).toBeLessThan(0.01);
    expect(area).toBeCloseTo((insideCells * (coarse.xMax - coarse.xMin) * (coarse.yMax - coarse.yMin)) / (256 * 256), 12);
  });

  test('the isotropic design reaches 1/κ ≈ 1 next to P = (2, 0) in modes +−', () => {
    const g: FiveBarGeometry = { b: 4, L1: Math.SQRT2, L2: Math.SQRT2, L3: Math.SQRT2, L4: Math.SQRT2 };
    // One cell centred on (2, 0): elbows (1, −1) and (3, −1) are working modes + and − (DESIGN.md §1).
    const map = fiveBarDexterityMap(g, [1, -1], { xMin: 1.99, xMax: 2.01, yMin: -0.01, yMax: 0.01, columns: 1, rows: 1 });
    expect(map[0]).toBeCloseTo(1, 6);
  });
});

describe('fiveBarJointDexterityMap', SLOW, () => {
  const square = (n: number): DexterityGrid => ({ xMin: -Math.PI, xMax: Math.PI, yMin: -Math.PI, yMax: Math.PI, columns: n, rows: n });
  const cases = namedGeometries.flatMap(([name, g]) => ([1, -1] as const).map((mode) => [name, mode, g] as const));
  test.each(cases)('%s, assembly mode %i: each cell is 1/κ of the forward solution in that mode, or OUTSIDE_WORKSPACE', (_n, mode, g) => {
    const grid = square(31);
    const map = fiveBarJointDexterityMap(g, mode, grid);
    for (const { k, x: t1, y: t2 } of cells(grid)) {
      const p = fiveBarForwardBranch(g, t1, t2, mode);
      const v = map[k] as number;
      if (!p) expect(v).toBe(OUTSIDE_WORKSPACE);
      else expect(v).toBeCloseTo(expectedValue(fiveBarConditionNumber(g, t1, t2, p)), 6);
    }
  });
});

describe('threeRRRDexterityMap', SLOW, () => {
  const cases = threeRRRCases.slice(0, 6).flatMap((c, i) =>
    [THREE_RRR_WORKING_MODES[0], THREE_RRR_WORKING_MODES[5]].map((modes) => [i, (modes ?? []).join(''), c.g, c.pose.phi, modes ?? [1, 1, 1]] as const),
  );
  test.each(cases)('case %i, modes %s: each cell is 1/κ of the inverse solution at that φ, or OUTSIDE_WORKSPACE', (_i, _m, g, phi, modes) => {
    const grid = gridAround(threeRRRWorkspace(g, phi), 33, 27);
    const map = threeRRRDexterityMap(g, phi, modes, grid);
    let inside = 0;
    for (const { k, x, y } of cells(grid)) {
      const pose = { x, y, phi };
      const theta = threeRRRInverseBranch(g, pose, modes);
      const v = map[k] as number;
      if (!theta) {
        expect(v).toBe(OUTSIDE_WORKSPACE);
        continue;
      }
      inside++;
      expect(v).toBeCloseTo(expectedValue(threeRRRConditionNumber(g, theta, pose)), 6);
    }
    expect(inside).toBeGreaterThan(10);
  });

  test('a given characteristic length is used as in threeRRRConditionNumber', () => {
    const c = threeRRRCases[0];
    if (!c) throw new Error('fixtures');
    const grid = gridAround(threeRRRWorkspace(c.g, c.pose.phi), 17, 13);
    const map = threeRRRDexterityMap(c.g, c.pose.phi, [1, 1, 1], grid, undefined, 0.7);
    for (const { k, x, y } of cells(grid)) {
      const theta = threeRRRInverseBranch(c.g, { x, y, phi: c.pose.phi }, [1, 1, 1]);
      if (theta) expect(map[k]).toBeCloseTo(expectedValue(threeRRRConditionNumber(c.g, theta, { x, y, phi: c.pose.phi }, 0.7)), 6);
    }
  });

  test('values are OUTSIDE_WORKSPACE or in [0, 1], never NaN (random designs, φ and modes)', () => {
    fc.assert(
      fc.property(reachableGeometryAndPose(), fc.integer({ min: 0, max: 7 }), ({ g, pose }, m) => {
        const map = threeRRRDexterityMap(g, pose.phi, THREE_RRR_WORKING_MODES[m] ?? [1, 1, 1], gridAround(threeRRRWorkspace(g, pose.phi), 20, 20));
        for (const v of map) expect(v === OUTSIDE_WORKSPACE || (v >= 0 && v <= 1)).toBe(true);
      }),
      { numRuns: 150 },
    );
  });

  test.each([0, 3])('reference case %i: the global index at 256² is within 1 percent of a 1024² reference', (i) => {
    const c = threeRRRCases[i];
    if (!c) throw new Error('fixtures');
    const modes: ThreeRRRWorkingModes = [1, 1, 1];
    const arcs = threeRRRWorkspace(c.g, c.pose.phi);
    const coarse = gridAround(arcs, 256, 256);
    const { index, insideCells } = globalConditioningIndex(threeRRRDexterityMap(c.g, c.pose.phi, modes, coarse), coarse);
    const reference = referenceIndex(gridAround(arcs, 1024, 1024), (x, y) => {
      const pose = { x, y, phi: c.pose.phi };
      const theta = threeRRRInverseBranch(c.g, pose, modes);
      return theta ? 1 / threeRRRConditionNumber(c.g, theta, pose) : null;
    });
    expect(insideCells).toBeGreaterThan(1000);
    expect(Math.abs(index / reference - 1)).toBeLessThan(0.01);
  });
});

describe('globalConditioningIndex, arcsBounds and the grid checks', SLOW, () => {
  test('the index is the mean over inside cells; 0 with no inside cell', () => {
    const grid = { xMin: 0, xMax: 2, yMin: 0, yMax: 1, columns: 2, rows: 2 };
    expect(globalConditioningIndex(Float32Array.from([0.5, OUTSIDE_WORKSPACE, 0.25, 0]), grid)).toEqual({ index: 0.25, insideCells: 3, area: 1.5 });
    expect(globalConditioningIndex(new Float32Array(4).fill(OUTSIDE_WORKSPACE), grid)).toEqual({ index: 0, insideCells: 0, area: 0 });
  });

  test('arcsBounds is the tight box of the arcs (every sampled point inside, every side touched)', () => {
    for (const [, g] of namedGeometries) {
      const arcs = fiveBarWorkspace(g);
      const b = arcsBounds(arcs);
      if (!b) continue;
      const points = arcs.flatMap((arc) =>
        Array.from({ length: 2001 }, (_, k) => {
          const a = arc.start + ((arc.end - arc.start) * k) / 2000;
          return { x: arc.center.x + arc.radius * Math.cos(a), y: arc.center.y + arc.radius * Math.sin(a) };
        }),
      );
      const xs = points.map((p) => p.x), ys = points.map((p) => p.y);
      const extremes = { xMin: Math.min(...xs), xMax: Math.max(...xs), yMin: Math.min(...ys), yMax: Math.max(...ys) };
      const tol = 1e-12 * (1 + b.xMax - b.xMin);
      // Inside the box, and (sampled every 1/2000 of an arc) within the sagitta of each of its sides.
      const near = 1e-5 * (b.xMax - b.xMin + b.yMax - b.yMin);
      expect(extremes.xMin - b.xMin).toBeGreaterThanOrEqual(-tol);
      expect(extremes.xMin - b.xMin).toBeLessThan(near);
      expect(b.xMax - extremes.xMax).toBeGreaterThanOrEqual(-tol);
      expect(b.xMax - extremes.xMax).toBeLessThan(near);
      expect(extremes.yMin - b.yMin).toBeGreaterThanOrEqual(-tol);
      expect(extremes.yMin - b.yMin).toBeLessThan(near);
      expect(b.yMax - extremes.yMax).toBeGreaterThanOrEqual(-tol);
      expect(b.yMax - extremes.yMax).toBeLessThan(near);
    }
    expect(arcsBounds([])).toBeNull();
  });

  const good: DexterityGrid = { xMin: 0, xMax: 1, yMin: 0, yMax: 1, columns: 4, rows: 4 };
  const badGrids: [string, DexterityGrid][] = [
    ['xMin', { ...good, xMin: Number.NaN }],
    ['yMax', { ...good, yMax: Infinity }],
    ['xMax', { ...good, xMax: 0 }],
    ['yMax', { ...good, yMax: -1 }],
    ['columns', { ...good, columns: 0 }],
    ['rows', { ...good, rows: 2.5 }],
    ['columns', { ...good, columns: 1 << 13, rows: 1 << 13 }],
  ];
  test.each(badGrids)('bad grid %s → RangeError naming it, from every map', (field, grid) => {
    const g5 = namedGeometries[0]?.[1] as FiveBarGeometry;
    const g3 = threeRRRCases[0]?.g as ThreeRRRGeometry;
    for (const call of [
      () => dexterityMapArray(grid),
      () => fiveBarDexterityMap(g5, [1, 1], grid),
      () => fiveBarJointDexterityMap(g5, 1, grid),
      () => threeRRRDexterityMap(g3, 0, [1, 1, 1], grid),
    ]) {
      expect(call).toThrow(RangeError);
      expect(call).toThrow(field);
    }
  });

  test('bad geometry, φ, length or output array → RangeError naming it', () => {
    const g5 = namedGeometries[0]?.[1] as FiveBarGeometry;
    const g3 = threeRRRCases[0]?.g as ThreeRRRGeometry;
    expect(() => fiveBarDexterityMap({ ...g5, L4: -1 }, [1, 1], good)).toThrow('L4');
    expect(() => fiveBarJointDexterityMap({ ...g5, b: Number.NaN }, 1, good)).toThrow('b');
    expect(() => threeRRRDexterityMap({ ...g3, a2: 0 }, 0, [1, 1, 1], good)).toThrow('a2');
    expect(() => threeRRRDexterityMap(g3, Number.NaN, [1, 1, 1], good)).toThrow('phi');
    expect(() => threeRRRDexterityMap(g3, 0, [1, 1, 1], good, undefined, -2)).toThrow('length');
    expect(() => fiveBarDexterityMap(g5, [1, 1], good, new Float32Array(15))).toThrow('out');
    // A large enough array is filled in place and returned.
    const out = new Float32Array(20).fill(7);
    expect(fiveBarDexterityMap(g5, [1, 1], good, out)).toBe(out);
    expect(out[16]).toBe(7);
  });
});
