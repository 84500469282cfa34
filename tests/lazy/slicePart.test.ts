// The shared slice part's geometry of a view (issue 11 §2, issue 20 §2): one region number per connected region of equal count, inside it, and a zoomed view's window raster asked for only where the full raster would show coarse.
import { describe, expect, test } from 'vitest';
import { regionLabels, sliceWindow } from '../../src/lazy/legsTriangleSlice';
import { ViewTransform } from '../../src/view/ViewTransform';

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

  test('region numbers of a grid wider than tall: one per region, inside it', () => {
    const n = 60;
    const rows = 30;
    const counts = new Uint8Array(n * rows);
    // Bottom half 4, top half 2.
    for (let j = 0; j < rows; j++) for (let i = 0; i < n; i++) counts[j * n + i] = j < 15 ? 4 : 2;
    const labels = regionLabels({ n, rows, counts });
    expect(labels.map((l) => l.count).sort()).toEqual([2, 4]);
    for (const l of labels) {
      expect(l.j).toBeLessThan(rows);
      expect(counts[l.j * n + l.i]).toBe(l.count);
    }
  });
});

describe('the window raster of a zoomed view', () => {
  test('is asked for only when the full raster’s cells would show coarse, over the visible part of the square, in at most 200² cells of about 2 px', () => {
    const t = new ViewTransform();
    const square = { xMin: -Math.PI, xMax: Math.PI, yMin: -Math.PI, yMax: Math.PI };
    // The square on 300 px: full cells of 2.3 px, fine enough.
    t.fit(square, { x0: 0, y0: 0, x1: 300, y1: 300 }, 0);
    expect(sliceWindow(t, 300, 300, square)).toBeNull();
    // Zoomed in 6 times about a point: a window inside the square and inside the view.
    t.zoomAt(120, 200, 6);
    const w = sliceWindow(t, 300, 300, square);
    expect(w).not.toBeNull();
    if (!w) return;
    const seen = t.visible(300, 300);
    expect(w.x0).toBeGreaterThanOrEqual(Math.max(-Math.PI, seen.xMin) - 1e-12);
    expect(w.x1).toBeLessThanOrEqual(Math.min(Math.PI, seen.xMax) + 1e-12);
    expect(w.y0).toBeGreaterThanOrEqual(Math.max(-Math.PI, seen.yMin) - 1e-12);
    expect(w.y1).toBeLessThanOrEqual(Math.min(Math.PI, seen.yMax) + 1e-12);
    expect(w.nx * w.ny).toBeLessThanOrEqual(200 * 200);
    expect(((w.x1 - w.x0) * t.scale) / w.nx).toBeLessThanOrEqual(2.5);
    // Panned off the square entirely: nothing to compute.
    t.pan(5000, 0);
    expect(sliceWindow(t, 300, 300, square)).toBeNull();
  });
});
