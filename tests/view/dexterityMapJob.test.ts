// The map job the worker and the main-thread fallback share, with the robots' kernels: its grid holds the whole workspace with square cells, bands computed apart equal the whole map, and the image is viridis, flipped, transparent outside; the 64-cell GCI shown while the map is hidden is within 1 % of the 1024-cell one.
import { describe, expect, test } from 'vitest';
import {
  arcsBounds,
  fiveBarDexterityMap,
  fiveBarWorkspace,
  OUTSIDE_WORKSPACE,
  threeRRRDexterityMap,
  type DexterityGrid,
} from '../../src/core';
import { colourise, computeMap, computeRows, mapGrid, squareImage } from '../../src/view/dexterity/mapJob';
import { FIVE_BAR_MAP_KERNELS, type FiveBarJointMap, type FiveBarTaskMap } from '../../src/robots/fiveBar/tools/mapKernels';
import { THREE_RRR_MAP_KERNELS, type ThreeRRRTaskMap } from '../../src/robots/threeRRR/tools/mapKernels';
import { VIRIDIS_STOPS, VIRIDIS_TABLE } from '../../src/view/dexterity/viridis';
import { THREE_RRR_DEFAULT } from '../../src/robots/threeRRR/model/ThreeRRRModel';
import { threeRRRCases } from '../core/conditionTestUtils';
import { namedGeometries } from '../core/fiveBar/fiveBarArbitraries';

// The shared job with both robots' kernels (issue 21: the kernels live with each robot).
const KERNELS = { ...FIVE_BAR_MAP_KERNELS, ...THREE_RRR_MAP_KERNELS };
type MapRequest = FiveBarTaskMap | FiveBarJointMap | ThreeRRRTaskMap;
const fiveBar = { b: 1, L1: 1, L2: 1.4, L3: 1.4, L4: 1 };
const threeRRR = { Qx: 2, Rx: 1, Ry: 1.75, h: 0.7, a1: 0.8, b1: 0.8, a2: 0.8, b2: 0.8, a3: 0.8, b3: 0.8 };
const requests: MapRequest[] = [
  { kind: 'five-bar-task', geometry: fiveBar, workingModes: [-1, 1], size: 64 },
  { kind: 'five-bar-joint', geometry: fiveBar, assemblyMode: 1, size: 48 },
  { kind: '3rrr-task', geometry: threeRRR, workingModes: [1, 1, 1], phi: 0.2, size: 64 },
];

describe('mapGrid', () => {
  test('the five-bar task grid holds the workspace with a margin, square cells, 64 along the longer side', () => {
    const grid = mapGrid(KERNELS, requests[0] as MapRequest) as DexterityGrid;
    const b = arcsBounds(fiveBarWorkspace(fiveBar));
    expect(b).not.toBeNull();
    if (!b) return;
    expect(grid.xMin).toBeLessThan(b.xMin);
    expect(grid.xMax).toBeGreaterThan(b.xMax);
    expect(grid.yMin).toBeLessThan(b.yMin);
    expect(grid.yMax).toBeGreaterThan(b.yMax);
    expect(Math.max(grid.columns, grid.rows)).toBeLessThanOrEqual(66);
    expect((grid.xMax - grid.xMin) / grid.columns).toBeCloseTo((grid.yMax - grid.yMin) / grid.rows, 12);
  });

  test('an empty workspace gives no grid and no map', () => {
    const far = { ...threeRRR, Qx: 20 };
    const request: MapRequest = { kind: '3rrr-task', geometry: far, workingModes: [1, 1, 1], phi: 0, size: 32 };
    expect(mapGrid(KERNELS, request)).toBeNull();
    expect(computeMap(KERNELS, request)).toBeNull();
  });
});

describe('computeRows', () => {
  test.each(requests)('$kind: bands of rows equal the map computed at once', (request) => {
    const grid = mapGrid(KERNELS, request) as DexterityGrid;
    const banded = new Float32Array(grid.columns * grid.rows);
    for (let j = 0; j < grid.rows; j += 7) computeRows(KERNELS, request, grid, banded, j, Math.min(grid.rows, j + 7));
    const whole = request.kind === '3rrr-task' ? threeRRRDexterityMap(threeRRR, 0.2, [1, 1, 1], grid) : null;
    const once = new Float32Array(grid.columns * grid.rows);
    computeRows(KERNELS, request, grid, once, 0, grid.rows);
    for (let k = 0; k < once.length; k++) expect(Math.abs((banded[k] as number) - (once[k] as number)), `cell ${String(k)}`).toBeLessThan(1e-6);
    if (whole) for (let k = 0; k < once.length; k++) expect(Math.abs((whole[k] as number) - (once[k] as number))).toBeLessThan(1e-6);
    expect(once.some((v) => v === OUTSIDE_WORKSPACE)).toBe(true);
    expect(once.some((v) => v > 0.5)).toBe(true);
  });

  test('the task map is the core map of that grid, and its GCI is the mean of the cells inside', () => {
    const result = computeMap(KERNELS, requests[0] as MapRequest);
    expect(result).not.toBeNull();
    if (!result) return;
    const core = fiveBarDexterityMap(fiveBar, [-1, 1], result.grid);
    expect([...result.values]).toEqual([...core]);
    const inside = [...core].filter((v) => v >= 0);
    expect(result.gci).toBeCloseTo(inside.reduce((a, b) => a + b, 0) / inside.length, 6);
  });
});

describe('squareImage', () => {
  test('the image sits in the top left corner of a transparent square, its pixels unchanged', () => {
    const columns = 3, rows = 2;
    const rgba = Uint8ClampedArray.from({ length: 4 * columns * rows }, (_, i) => i + 1);
    const { rgba: out, side } = squareImage(rgba, columns, rows);
    expect(side).toBe(3);
    expect(out.length).toBe(4 * side * side);
    for (let j = 0; j < side; j++) {
      for (let i = 0; i < side; i++) {
        const pixel = Array.from(out.subarray(4 * (j * side + i), 4 * (j * side + i) + 4));
        expect(pixel).toEqual(j < rows && i < columns ? Array.from(rgba.subarray(4 * (j * columns + i), 4 * (j * columns + i) + 4)) : [0, 0, 0, 0]);
      }
    }
  });

  test('every draft of a drag has one side: the grids of a request size are squared alike (a canvas that keeps its size lays out nothing)', () => {
    // The longer side of mapGrid's grids is the size or one more; both give the same square.
    const sides = new Set<number>();
    for (let phi = -1; phi <= 1; phi += 0.05) {
      for (const Qx of [1.6, 2, 2.4]) {
        const grid = mapGrid(KERNELS, { kind: '3rrr-task', geometry: { ...threeRRR, Qx }, workingModes: [1, 1, 1], phi, size: 64 });
        if (grid) sides.add(squareImage(new Uint8ClampedArray(4 * grid.columns * grid.rows), grid.columns, grid.rows).side);
      }
    }
    for (const g of [fiveBar, { ...fiveBar, b: 1.7 }, { ...fiveBar, L2: 2 }]) {
      const grid = mapGrid(KERNELS, { kind: 'five-bar-task', geometry: g, workingModes: [1, 1], size: 64 });
      if (grid) sides.add(squareImage(new Uint8ClampedArray(4 * grid.columns * grid.rows), grid.columns, grid.rows).side);
    }
    expect([...sides]).toEqual([65]);
  });
});

describe('colourise', () => {
  test('viridis by 1/κ, row 0 of the map (yMin) at the bottom of the image, transparent outside', () => {
    const grid: DexterityGrid = { xMin: 0, xMax: 2, yMin: 0, yMax: 2, columns: 2, rows: 2 };
    const values = new Float32Array([0, 1, OUTSIDE_WORKSPACE, 0.5]);
    const rgba = new Uint8ClampedArray(16);
    colourise(values, grid, rgba);
    const hex = (i: number): string => `#${[0, 1, 2].map((c) => (rgba[4 * i + c] as number).toString(16).padStart(2, '0')).join('')}`;
    // Image row 1 (bottom) is map row 0: 1/κ = 0 and 1, the ends of the map.
    expect(hex(2)).toBe(VIRIDIS_STOPS[0]);
    expect(hex(3)).toBe(VIRIDIS_STOPS[8]);
    expect(rgba[4 * 2 + 3]).toBeGreaterThan(0);
    // Image row 0 (top) is map row 1: outside (transparent), then the middle of the map.
    expect(rgba[3]).toBe(0);
    expect([rgba[4], rgba[5], rgba[6]]).toEqual([VIRIDIS_TABLE[3 * 128], VIRIDIS_TABLE[3 * 128 + 1], VIRIDIS_TABLE[3 * 128 + 2]]);
  });
});

describe('the GCI while the map is hidden (issue 12)', () => {
  // 64 cells along the longer side (dexterityView.ts HIDDEN_SIZE) against the same job at 1024 (the core's map, checked
  // cell by cell against the per-posture κ in tests/core/dexterityMaps.test.ts). Measured: at most 0.51 % apart.
  const fiveBars = namedGeometries.slice(0, 4).flatMap(([name, g]) =>
    ([[1, -1], [-1, 1]] as const).map((modes): [string, MapRequest] => [`five-bar ${name} ${modes.join('')}`, { kind: 'five-bar-task', geometry: g, workingModes: modes, size: 0 }]),
  );
  const threeRRRs = [0, 1, 2, 3].map((i): [string, MapRequest] => {
    const c = threeRRRCases[i];
    if (!c) throw new Error('fixtures');
    return [`3RRR reference case ${String(i)}`, { kind: '3rrr-task', geometry: c.g, workingModes: [1, 1, 1], phi: c.pose.phi, size: 0 }];
  });
  const labs: [string, MapRequest][] = [
    ['five-bar lab default', { kind: 'five-bar-task', geometry: fiveBar, workingModes: [-1, 1], size: 0 }],
    ['3RRR lab default', { kind: '3rrr-task', geometry: THREE_RRR_DEFAULT.geometry, workingModes: THREE_RRR_DEFAULT.workingModes, phi: THREE_RRR_DEFAULT.rootPhi.re, size: 0 }],
  ];
  test.each([...fiveBars, ...threeRRRs, ...labs])('%s: the 64-cell index is within 1 percent of the 1024-cell one', (_name, request) => {
    const coarse = computeMap(KERNELS, { ...request, size: 64 });
    const fine = computeMap(KERNELS, { ...request, size: 1024 });
    expect(coarse && fine).toBeTruthy();
    if (!coarse || !fine) return;
    expect(Math.max(coarse.grid.columns, coarse.grid.rows)).toBeLessThanOrEqual(66);
    expect(fine.gci).toBeGreaterThan(0.05);
    expect(Math.abs(coarse.gci / fine.gci - 1)).toBeLessThan(0.01);
  }, 60_000);
});
