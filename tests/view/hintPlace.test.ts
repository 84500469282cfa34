// Where the first-visit hint goes: never over a handle's target, a button or the notice, inside p1's margins, kept where it is while still free, and nowhere when there is no room.
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import { HINT_HANDLE_ROOM, placeHint, type Point, type Rect } from '../../src/view/hintPlace';

/** handleWeightIn over a list of handle centres (each weighs 1). */
const weigh = (handles: readonly Point[]) => (x0: number, x1: number, y0: number, y1: number): number =>
  handles.filter((h) => h.x >= x0 && h.x <= x1 && h.y >= y0 && h.y <= y1).length;

const panel = { width: 400, height: 300 };
const hint = { width: 200, height: 60 };

/** The distance from a point to a rectangle (0 inside). */
const distance = (p: Point, r: Rect): number => Math.hypot(Math.max(r.x0 - p.x, 0, p.x - r.x1), Math.max(r.y0 - p.y, 0, p.y - r.y1));

describe('placeHint', () => {
  test('an empty panel: centred at the top margin', () => {
    expect(placeHint({ panel, hint, current: null, handleWeight: weigh([]), obstacles: [] })).toEqual({ x: 100, y: 8 });
  });

  test('a button in the top row pushes it below the button, and a handle there pushes it further down or aside', () => {
    const button: Rect = { x0: 150, y0: 8, x1: 250, y1: 44 };
    const below = placeHint({ panel, hint, current: null, handleWeight: weigh([]), obstacles: [button] });
    // Left of the button does not fit (150 − 4 − 8 < 200), so the first free height under it, centred.
    expect(below).toEqual({ x: 100, y: 48 });
    const handle = { x: 200, y: 100 };
    const aside = placeHint({ panel, hint, current: null, handleWeight: weigh([handle]), obstacles: [button] });
    expect(aside).not.toBeNull();
    if (aside) expect(distance(handle, { x0: aside.x, y0: aside.y, x1: aside.x + hint.width, y1: aside.y + hint.height })).toBeGreaterThan(HINT_HANDLE_ROOM);
  });

  test('keeps its current place while it is free, even when a higher one is free too', () => {
    const current = { x: 150, y: 200 };
    expect(placeHint({ panel, hint, current, handleWeight: weigh([]), obstacles: [] })).toEqual(current);
    // A handle moved under it: it moves.
    const moved = placeHint({ panel, hint, current, handleWeight: weigh([{ x: 250, y: 230 }]), obstacles: [] });
    expect(moved).not.toEqual(current);
  });

  test('no room anywhere: null (the hint is not shown rather than cover a handle)', () => {
    const grid: Point[] = [];
    for (let x = 20; x < 400; x += 60) for (let y = 20; y < 300; y += 60) grid.push({ x, y });
    expect(placeHint({ panel, hint, current: null, handleWeight: weigh(grid), obstacles: [] })).toBeNull();
    expect(placeHint({ panel: { width: 150, height: 300 }, hint, current: null, handleWeight: weigh([]), obstacles: [] })).toBeNull();
  });

  test('property: a place it gives is inside the margins, clear of every obstacle and of every handle target', () => {
    const point = fc.record({ x: fc.double({ min: -50, max: 450, noNaN: true }), y: fc.double({ min: -50, max: 350, noNaN: true }) });
    const rect = fc.tuple(point, fc.double({ min: 1, max: 150, noNaN: true }), fc.double({ min: 1, max: 80, noNaN: true })).map(([p, w, h]): Rect => ({ x0: p.x, y0: p.y, x1: p.x + w, y1: p.y + h }));
    fc.assert(
      fc.property(fc.array(point, { maxLength: 8 }), fc.array(rect, { maxLength: 3 }), fc.option(point, { nil: null }), (handles, obstacles, current) => {
        const at = placeHint({ panel, hint, current, handleWeight: weigh(handles), obstacles });
        if (!at) return;
        const r = { x0: at.x, y0: at.y, x1: at.x + hint.width, y1: at.y + hint.height };
        expect(r.x0).toBeGreaterThanOrEqual(7.5);
        expect(r.y0).toBeGreaterThanOrEqual(7.5);
        expect(r.x1).toBeLessThanOrEqual(panel.width - 7.5);
        expect(r.y1).toBeLessThanOrEqual(panel.height - 7.5);
        for (const h of handles) expect(distance(h, r)).toBeGreaterThan(HINT_HANDLE_ROOM - 1e-9);
        for (const o of obstacles) expect(o.x1 <= r.x0 || r.x1 <= o.x0 || o.y1 <= r.y0 || r.y1 <= o.y0).toBe(true);
      }),
      { numRuns: 500 },
    );
  });
});
