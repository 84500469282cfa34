// The slice part's computing (issue 11 §2): what the worker sends is the core's count grid, curves and cusps of the slice, and a grid built a few rows at a time gives the same curves.
import { describe, expect, test } from 'vitest';
import { threeRRRCusps, threeRRRJointSingularCurves, threeRRRRealCountGrid, type ThreeRRRGeometry } from '../../src/core';
import { realCountGridDone, realCountGridRows } from '../../src/core/threeRRRRealCount';
import { computeSlice, regionLabels, SLICE_SIDE } from '../../src/lazy/slicePart';

const SIX_REAL: ThreeRRRGeometry = { Qx: 1, Rx: 0.5, Ry: 0.866025, h: 0.38, a1: 0.36, b1: 0.59, a2: 0.36, b2: 0.59, a3: 0.36, b3: 0.59 };
const THETA3 = (130.67 * Math.PI) / 180;

describe('computeSlice', () => {
  test('is the core’s 128² count grid, joint singular curves and cusps of the slice', () => {
    const slice = computeSlice(SIX_REAL, THETA3);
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

describe('regionLabels', () => {
  test('one number per connected region of equal count, at the cell nearest its centroid; regions under 1/400 of the square get none', () => {
    const n = 40;
    const counts = new Uint8Array(n * n);
    // Left half 2, right half 4, a 2-cell island of 6 (too small for a number) in the right half.
    for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) counts[j * n + i] = i < 20 ? 2 : 4;
    counts[10 * n + 30] = 6;
    counts[10 * n + 31] = 6;
    const labels = regionLabels({ n, counts });
    expect(labels.map((l) => l.count).sort()).toEqual([2, 4]);
    const left = labels.find((l) => l.count === 2);
    expect(left && Math.abs(left.i - 9.5) <= 0.5 && Math.abs(left.j - 19.5) <= 0.5).toBe(true);
    for (const l of labels) expect(counts[l.j * n + l.i]).toBe(l.count);
  });
});
