// What a panel's buttons leave free (issue 20 §2–3): the free parts never hold a button, the biggest comes first, and a point moved clear of the buttons is outside all of them and as near as it can be.
import { describe, expect, test } from 'vitest';
import { BUTTON_GAP, clearOfButtons, freeAreas, overlaps, underButton, type Box } from '../../src/view/panelFit';
import { ViewTransform } from '../../src/view/ViewTransform';

// A 400 × 300 panel: Legend top left, reset view top right, a wide button bottom right.
const W = 400;
const H = 300;
const LEGEND: Box = { x0: 8, y0: 8, x1: 84, y1: 40 };
const RESET: Box = { x0: 348, y0: 8, x1: 392, y1: 52 };
const WIDE: Box = { x0: 230, y0: 258, x1: 394, y1: 294 };
const BUTTONS = [LEGEND, RESET, WIDE];

describe('freeAreas', () => {
  test('every free part lies in the panel and overlaps no button, even by the gap', () => {
    const areas = freeAreas(W, H, BUTTONS);
    expect(areas.length).toBeGreaterThan(1);
    for (const a of areas) {
      expect(a.x0).toBeGreaterThanOrEqual(0);
      expect(a.y0).toBeGreaterThanOrEqual(0);
      expect(a.x1).toBeLessThanOrEqual(W);
      expect(a.y1).toBeLessThanOrEqual(H);
      for (const b of BUTTONS) {
        const grown = { x0: b.x0 - BUTTON_GAP + 0.01, y0: b.y0 - BUTTON_GAP + 0.01, x1: b.x1 + BUTTON_GAP - 0.01, y1: b.y1 + BUTTON_GAP - 0.01 };
        expect(overlaps(a, grown), `${JSON.stringify(a)} against ${JSON.stringify(b)}`).toBe(false);
      }
    }
  });

  test('holds each way of cutting around the buttons: beside the top ones and above the bottom one, or between the top and bottom bands', () => {
    const areas = freeAreas(W, H, BUTTONS);
    expect(areas).toContainEqual({ x0: LEGEND.x1 + BUTTON_GAP, y0: 0, x1: RESET.x0 - BUTTON_GAP, y1: WIDE.y0 - BUTTON_GAP });
    expect(areas).toContainEqual({ x0: 0, y0: RESET.y1 + BUTTON_GAP, x1: W, y1: WIDE.y0 - BUTTON_GAP });
    // Every combination of cuts once, the empty ones left out.
    expect(areas.length).toBeLessThanOrEqual(2 ** BUTTONS.length);
    expect(new Set(areas.map((a) => JSON.stringify(a))).size).toBeGreaterThan(3);
  });

  test('without buttons the free part is the whole panel', () => {
    expect(freeAreas(W, H, [])).toEqual([{ x0: 0, y0: 0, x1: W, y1: H }]);
  });

  test('a plot fitted into a free part, its label room included, stays clear of every button', () => {
    const t = new ViewTransform();
    const room = { left: 40, right: 10, top: 4, bottom: 20 };
    const square = { xMin: -Math.PI, xMax: Math.PI, yMin: -Math.PI, yMax: Math.PI };
    for (const area of freeAreas(W, H, BUTTONS)) {
      t.fit(square, area, 8, room);
      const a = t.toView({ x: square.xMin, y: square.yMax });
      const b = t.toView({ x: square.xMax, y: square.yMin });
      // Square (as wide as it is tall) and inside the area with its room and margin.
      expect(b.x - a.x).toBeCloseTo(b.y - a.y, 9);
      expect(a.x - room.left).toBeGreaterThanOrEqual(area.x0 + 8 - 1e-9);
      expect(b.x + room.right).toBeLessThanOrEqual(area.x1 - 8 + 1e-9);
      expect(a.y - room.top).toBeGreaterThanOrEqual(area.y0 + 8 - 1e-9);
      expect(b.y + room.bottom).toBeLessThanOrEqual(area.y1 - 8 + 1e-9);
      const plot = { x0: a.x - room.left, y0: a.y - room.top, x1: b.x + room.right, y1: b.y + room.bottom };
      for (const button of BUTTONS) expect(overlaps(plot, button)).toBe(false);
    }
  });
});

describe('clearOfButtons', () => {
  test('a point under a button at the top goes just below it, under one at the bottom just above it, at the same x', () => {
    const p = clearOfButtons({ x: 355, y: 40 }, BUTTONS, 12, H);
    expect(p).toEqual({ x: 355, y: RESET.y1 + 12 });
    expect(underButton(p, BUTTONS, 12)).toBe(false);
    expect(clearOfButtons({ x: 300, y: 280 }, BUTTONS, 12, H)).toEqual({ x: 300, y: WIDE.y0 - 12 });
  });

  test('a point clear of every button is returned as it is (the same object)', () => {
    const p = { x: 200, y: 150 };
    expect(clearOfButtons(p, BUTTONS, 12, H)).toBe(p);
  });

  test('on a grid of points over the whole panel, every result is clear of all buttons and inside the panel', () => {
    for (let x = 12; x <= W - 12; x += 7) {
      for (let y = 12; y <= H - 12; y += 7) {
        const p = clearOfButtons({ x, y }, BUTTONS, 12, H);
        expect(underButton(p, BUTTONS, 12), `${String(x)}, ${String(y)} → ${JSON.stringify(p)}`).toBe(false);
        expect(p.y).toBeGreaterThanOrEqual(12);
        expect(p.y).toBeLessThanOrEqual(H - 12);
        if (!underButton({ x, y }, BUTTONS, 12)) expect(p).toEqual({ x, y });
      }
    }
  });
});
