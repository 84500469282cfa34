// The shared slice part on the 3-RPR's adapter (issue 22 S6): what its worker sends is the core's count grid, curves and cusps of the (ρ1, ρ2) slice at ρ3 over the stroke, and a zoomed window's raster counts what the forward solver finds at its cells' centres.
import { describe, expect, test } from 'vitest';
import { THREE_RPR_PRESETS, threeRPRCusps, threeRPRForward, threeRPRJointSingularCurves, threeRPRRealCountGrid } from '../../../src/core';
import { boxWindow, computeSlice, countWindowNodes, SLICE_SIDE, sliceWindow } from '../../../src/lazy/legsTriangleSlice';
import { THREE_RPR_SLICE } from '../../../src/robots/threeRPR/lazy/threeRPRSliceRobot';
import { ViewTransform } from '../../../src/view/ViewTransform';

const literature = THREE_RPR_PRESETS.find((p) => p.id === 'literature');
if (!literature) throw new Error('no literature preset');
const G = literature.geometry;
const RHO3 = literature.rho[2];

describe('computeSlice on the 3-RPR', () => {
  test('is the core’s 128² count grid, joint singular curves and cusps of the ρ3 slice, in leg lengths within the stroke', () => {
    const slice = computeSlice(THREE_RPR_SLICE, G, RHO3);
    expect(slice.n).toBe(SLICE_SIDE);
    expect([...slice.counts]).toEqual([...threeRPRRealCountGrid(G, RHO3, SLICE_SIDE)]);
    expect(slice.curves).toEqual(threeRPRJointSingularCurves(G, RHO3));
    expect(slice.cusps).toEqual(threeRPRCusps(G, RHO3));
    // The literature's figure: regions of 2, 4 and 6 real solutions and all six cusps inside the stroke.
    expect(slice.cusps).toHaveLength(6);
    expect(new Set(slice.counts).has(6)).toBe(true);
    for (const c of new Set(slice.counts)) expect([0, 2, 4, 6]).toContain(c);
    const box = THREE_RPR_SLICE.box(G);
    for (const c of slice.cusps) {
      const [a, b] = THREE_RPR_SLICE.cuspAt(c);
      expect(a).toBeGreaterThanOrEqual(box.xMin);
      expect(a).toBeLessThanOrEqual(box.xMax);
      expect(b).toBeGreaterThanOrEqual(box.yMin);
      expect(b).toBeLessThanOrEqual(box.yMax);
    }
  });

  test('the resumable task (the no-worker route) gives the same slice, run a few steps at a time', () => {
    const task = THREE_RPR_SLICE.sliceTask(G, RHO3 + 0.01);
    let runs = 0;
    let done = null;
    while (!done && runs < 100_000) {
      let steps = 0;
      done = task.run(() => ++steps > 50);
      runs++;
    }
    expect(runs).toBeGreaterThan(1);
    const once = computeSlice(THREE_RPR_SLICE, G, RHO3 + 0.01);
    expect(done?.curves).toEqual(once.curves);
    expect(done?.cusps).toEqual(once.cusps);
    expect([...(done?.counts ?? [])]).toEqual([...once.counts]);
  });
});

describe('the window raster of a zoomed 3-RPR slice', () => {
  test('each cell counts the real roots threeRPRForward finds at its centre (ρ1, ρ2, ρ3)', () => {
    // About the cusp of the cusp preset, where regions of 2 and 4 meet.
    const w = { x0: 0.6, x1: 0.8, y0: 1.38, y1: 1.52, nx: 24, ny: 18 };
    const counts = new Uint8Array(w.nx * w.ny);
    countWindowNodes(THREE_RPR_SLICE, G, RHO3, w, counts, 0, 200);
    countWindowNodes(THREE_RPR_SLICE, G, RHO3, w, counts, 200, w.nx * w.ny);
    const seen = new Set<number>();
    for (let j = 0; j < w.ny; j++) {
      for (let i = 0; i < w.nx; i++) {
        const r1 = w.x0 + ((i + 0.5) * (w.x1 - w.x0)) / w.nx;
        const r2 = w.y0 + ((j + 0.5) * (w.y1 - w.y0)) / w.ny;
        const real = threeRPRForward(G, [r1, r2, RHO3]).filter((r) => r.real).length;
        expect(counts[j * w.nx + i], `cell ${String(i)}, ${String(j)}`).toBe(real);
        seen.add(real);
      }
    }
    expect(seen.size).toBeGreaterThan(1);
  });

  test('the whole box’s coarse grid agrees with the core’s grid of the same side wherever the cell centres agree', () => {
    const n = 32;
    const counts = new Uint8Array(n * n);
    countWindowNodes(THREE_RPR_SLICE, G, RHO3, boxWindow(THREE_RPR_SLICE.box(G), n), counts, 0, n * n);
    const core = threeRPRRealCountGrid(G, RHO3, n);
    // The two grids place their centres by different roundings of the same lengths: a cell may differ only on a curve.
    let differ = 0;
    for (let k = 0; k < n * n; k++) if (counts[k] !== core[k]) differ++;
    expect(differ).toBeLessThanOrEqual(2);
  });

  test('a window is asked for over the visible part of the stroke’s box only when zoomed in', () => {
    const box = THREE_RPR_SLICE.box(G);
    const t = new ViewTransform();
    t.fit(box, { x0: 0, y0: 0, x1: 300, y1: 300 }, 0);
    expect(sliceWindow(t, 300, 300, box)).toBeNull();
    t.zoomAt(150, 150, 8);
    const w = sliceWindow(t, 300, 300, box);
    expect(w).not.toBeNull();
    if (!w) return;
    expect(w.x0).toBeGreaterThanOrEqual(box.xMin);
    expect(w.x1).toBeLessThanOrEqual(box.xMax);
    expect(w.y0).toBeGreaterThanOrEqual(box.yMin);
    expect(w.y1).toBeLessThanOrEqual(box.yMax);
    expect(w.nx * w.ny).toBeLessThanOrEqual(200 * 200);
  });
});
