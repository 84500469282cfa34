// The 3RRR's slice part's computing (issue 11 §2, issue 20 §2): what the worker sends is the core's count grid, curves and cusps of the slice, a grid built a few rows at a time gives the same curves, and a zoomed view's window raster counts what the forward solver finds at its cells' centres.
import { describe, expect, test } from 'vitest';
import { threeRRRCusps, threeRRRForward, threeRRRJointSingularCurves, threeRRRRealCountGrid, type ThreeRRRGeometry } from '../../../src/core';
import { realCountGridDone, realCountGridRows } from '../../../src/core/threeRRR/threeRRRRealCount';
import { computeSlice, countWindowNodes, SLICE_SIDE } from '../../../src/lazy/legsTriangleSlice';
import { THREE_RRR_SLICE } from '../../../src/robots/threeRRR/lazy/threeRRRSliceRobot';

const SIX_REAL: ThreeRRRGeometry = { Qx: 1, Rx: 0.5, Ry: 0.866025, h: 0.38, a1: 0.36, b1: 0.59, a2: 0.36, b2: 0.59, a3: 0.36, b3: 0.59 };
const THETA3 = (130.67 * Math.PI) / 180;

describe('computeSlice', () => {
  test('is the core’s 128² count grid, joint singular curves and cusps of the slice', () => {
    const slice = computeSlice(THREE_RRR_SLICE, SIX_REAL, THETA3);
    expect(slice.n).toBe(SLICE_SIDE);
    expect([...slice.counts]).toEqual([...threeRRRRealCountGrid(SIX_REAL, THETA3, SLICE_SIDE)]);
    expect(slice.curves).toEqual(threeRRRJointSingularCurves(SIX_REAL, THETA3));
    expect(slice.cusps).toEqual(threeRRRCusps(SIX_REAL, THETA3));
    expect(slice.cusps.length).toBeGreaterThanOrEqual(4);
    expect(new Set(slice.counts)).toEqual(new Set([0, 2, 4, 6]));
  });

  test('a grid solved a few rows at a time and recorded gives the same curves as one solved at once', () => {
    const theta3 = THETA3 + 0.01;
    const n = SLICE_SIDE;
    const grid = { n, counts: new Uint8Array(n * n), roots: new Float64Array(12 * n * n) };
    for (let j = 0; j < n; j += 7) realCountGridRows(SIX_REAL, theta3, grid, j, Math.min(n, j + 7));
    realCountGridDone(SIX_REAL, theta3, grid);
    const fromRows = threeRRRJointSingularCurves(SIX_REAL, theta3);
    expect([...grid.counts]).toEqual([...threeRRRRealCountGrid(SIX_REAL, theta3, n)]);
    // A different slice clears the memo; coming back solves it afresh.
    threeRRRJointSingularCurves(SIX_REAL, theta3 + 0.5);
    expect(threeRRRJointSingularCurves(SIX_REAL, theta3)).toEqual(fromRows);
  });
});

describe('the window raster of a zoomed view', () => {
  test('over the whole square it is the core’s count grid, cell for cell', () => {
    const n = 40;
    const counts = new Uint8Array(n * n);
    countWindowNodes(THREE_RRR_SLICE, SIX_REAL, THETA3, { x0: -Math.PI, x1: Math.PI, y0: -Math.PI, y1: Math.PI, nx: n, ny: n }, counts, 0, n * n);
    expect([...counts]).toEqual([...threeRRRRealCountGrid(SIX_REAL, THETA3, n)]);
  });

  test('of a window, each cell counts the real roots threeRRRForward finds at its centre', () => {
    const w = { x0: -0.4, x1: 0.5, y0: -2.9, y1: -2.3, nx: 30, ny: 20 };
    const counts = new Uint8Array(w.nx * w.ny);
    // In two runs, as the frames route does it.
    countWindowNodes(THREE_RRR_SLICE, SIX_REAL, THETA3, w, counts, 0, 250);
    countWindowNodes(THREE_RRR_SLICE, SIX_REAL, THETA3, w, counts, 250, w.nx * w.ny);
    const seen = new Set<number>();
    for (let j = 0; j < w.ny; j++) {
      for (let i = 0; i < w.nx; i++) {
        const t1 = w.x0 + ((i + 0.5) * (w.x1 - w.x0)) / w.nx;
        const t2 = w.y0 + ((j + 0.5) * (w.y1 - w.y0)) / w.ny;
        const real = threeRRRForward(SIX_REAL, [t1, t2, THETA3]).filter((r) => r.real).length;
        expect(counts[j * w.nx + i], `cell ${String(i)}, ${String(j)}`).toBe(real);
        seen.add(real);
      }
    }
    // The window holds a boundary between regions (the cusp's horn is near), not one flat count.
    expect(seen.size).toBeGreaterThan(1);
  });
});
