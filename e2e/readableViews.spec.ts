// Issue 20 §2 and §5: the singularity views are big enough to read, no button covers a tick or axis label (zoomed or not), ticks adapt to the zoom, and at 1366×768 the solution line is in view.
import { expect, test, type Page } from '@playwright/test';
import { threeRRRForward } from '../src/core';
import { THREE_RRR_PRESETS } from '../src/robots/threeRRR/model/threeRRRPresets';
import { pinch, settle, usesTouch, type Point } from './support/gestures';
import { watchConsole } from './support/lab';

const lab = '.lab:not([hidden])';
type Box = { x: number; y: number; width: number; height: number };

const overlap = (a: Box, b: Box): boolean => a.x < b.x + b.width - 0.5 && b.x < a.x + a.width - 0.5 && a.y < b.y + b.height - 0.5 && b.y < a.y + a.height - 0.5;

/** A panel's buttons, and its tick and axis labels (the texts of its static layer) on screen, in page px. */
async function buttonsAndLabels(page: Page, panel: string): Promise<{ buttons: (Box & { name: string })[]; labels: (Box & { text: string; size: number })[] }> {
  return page.locator(`${lab} ${panel}`).evaluate((el) => {
    const p = el.getBoundingClientRect();
    const box = (r: DOMRect): { x: number; y: number; width: number; height: number } => ({ x: r.x, y: r.y, width: r.width, height: r.height });
    const buttons = [...el.querySelectorAll<HTMLElement>(':scope > button, :scope > .legend > button')]
      .filter((b) => b.offsetWidth > 0)
      .map((b) => ({ ...box(b.getBoundingClientRect()), name: b.getAttribute('aria-label') ?? b.textContent }));
    const labels = [...el.querySelectorAll<SVGTextElement>('.panel-grid text')]
      .map((t) => ({ ...box(t.getBoundingClientRect()), text: t.textContent, size: parseFloat(getComputedStyle(t).fontSize) }))
      .filter((t) => t.width > 0 && t.x + t.width > p.left && t.x < p.right && t.y + t.height > p.top && t.y < p.bottom);
    return { buttons, labels };
  });
}

async function expectNoButtonOnALabel(page: Page, panel: string, state: string, least: number): Promise<void> {
  const { buttons, labels } = await buttonsAndLabels(page, panel);
  expect(labels.length, `${panel} labels with ${state}`).toBeGreaterThanOrEqual(least);
  for (const label of labels) {
    for (const b of buttons) expect(overlap(label, b), `${panel} "${b.name}" over the label "${label.text}" with ${state}`).toBe(false);
  }
}

/** Zooms a panel in about a point (fractions of its box): the wheel on a desktop, a pinch on a touch screen. */
async function zoomIn(page: Page, panel: string, fx: number, fy: number, factor: number): Promise<void> {
  const box = await page.locator(`${lab} ${panel}`).boundingBox();
  if (!box) throw new Error(`no ${panel}`);
  const at: Point = { x: box.x + fx * box.width, y: box.y + fy * box.height };
  if (usesTouch()) {
    const gap = Math.min(box.width, box.height) / 5;
    for (let done = 1; done < factor; done *= 2) await pinch(page, at, gap, 2 * gap);
  } else {
    await page.mouse.move(at.x, at.y);
    for (let i = 0; i < Math.round(Math.log(factor) / 0.3); i++) await page.mouse.wheel(0, -200);
  }
  await settle(page);
  await settle(page);
}

/** The x tick values (degrees) along a plot's x labels' row, left to right. */
async function xTicks(page: Page, panel: string): Promise<number[]> {
  const { labels } = await buttonsAndLabels(page, panel);
  const ticks = labels.filter((l) => /^[−-]?[\d.]+°$/.test(l.text));
  const row = Math.max(...ticks.map((l) => l.y));
  return ticks
    .filter((l) => Math.abs(l.y - row) < 2)
    .sort((a, b) => a.x - b.x)
    .map((l) => Number(l.text.replace('−', '-').replace('°', '')));
}

const panelsOf = (robot: string): string[] =>
  robot === 'five-bar' ? ['.panel-robot', '.panel-joint'] : robot === 'slice' ? ['.panel-robot', '.panel-complex:not(.panel-slice)', '.panel-slice'] : ['.panel-robot', '.panel-complex'];

test.describe('no button covers a tick or axis label', () => {
  for (const [robot, query] of [['five-bar', 'robot=five-bar'], ['3rrr', 'robot=3rrr'], ['slice', 'robot=3rrr&preset=cusp&view=slice'], ['slice', 'robot=3rrr&preset=six-real&view=slice&lang=es']] as const) {
    test(`${query}: p1 and p2's views, at home and zoomed in at their middle and near a corner`, async ({ page }) => {
      const errors = watchConsole(page);
      for (const [fx, fy, factor] of [[0, 0, 1], [0.5, 0.5, 4], [0.2, 0.8, 3], [0.85, 0.2, 6]] as const) {
        await page.goto(`./?${query}`);
        if (robot === 'slice') await expect(page.locator(`${lab} .panel-slice`)).toHaveAttribute('data-slice', /^ready/);
        await settle(page);
        for (const panel of panelsOf(robot)) {
          const zoomable = panel !== '.panel-joint';
          if (!(await page.locator(`${lab} ${panel}`).isVisible())) continue;
          if (factor > 1 && zoomable) await zoomIn(page, panel, fx, fy, factor);
          await expectNoButtonOnALabel(page, panel, `${query}, zoomed ${String(factor)}× at (${String(fx)}, ${String(fy)})`, panel === '.panel-robot' ? 2 : 4);
        }
      }
      expect(errors).toEqual([]);
    });
  }
});

test('the slice’s and the φ plane’s ticks follow the zoom: finer steps zoomed in, still 12 px or more, only values in view', async ({ page }) => {
  await page.goto('./?robot=3rrr&preset=cusp&view=slice');
  await expect(page.locator(`${lab} .panel-slice`)).toHaveAttribute('data-slice', /^ready/);
  await settle(page);
  for (const panel of ['.panel-slice', '.panel-complex:not(.panel-slice)']) {
    if (!(await page.locator(`${lab} ${panel}`).isVisible())) continue;
    const home = await xTicks(page, panel);
    expect(home[0], `${panel} starts at −180°`).toBe(-180);
    expect(home.at(-1), `${panel} ends at 180°`).toBe(180);
    const homeStep = (home[1] ?? 0) - (home[0] ?? 0);
    await zoomIn(page, panel, 0.5, 0.5, 8);
    const zoomed = await xTicks(page, panel);
    expect(zoomed.length, `${panel} zoomed: ticks ${zoomed.join(', ')}`).toBeGreaterThanOrEqual(2);
    const step = (zoomed[1] ?? 0) - (zoomed[0] ?? 0);
    expect(step, `${panel}: step zoomed in ${String(step)}° against ${String(homeStep)}°`).toBeLessThan(homeStep);
    // Evenly spaced values, all within what the panel shows of [−180°, 180°].
    for (let i = 1; i < zoomed.length; i++) expect((zoomed[i] ?? 0) - (zoomed[i - 1] ?? 0)).toBeCloseTo(step, 6);
    expect(Math.max(...zoomed) - Math.min(...zoomed)).toBeLessThan(180);
    const { labels } = await buttonsAndLabels(page, panel);
    for (const l of labels) expect(l.size, `${l.text} in ${panel}`).toBeGreaterThanOrEqual(12);
  }
});

/** Sizes of p2's views: the φ plane's panel, and the slice's drawn square (its count raster covers exactly [−π, π]²). */
async function viewSizes(page: Page): Promise<{ complex: Box | null; square: Box | null; viewport: { width: number; height: number } }> {
  const complex = await page.locator(`${lab} .panel-complex:not(.panel-slice)`).boundingBox();
  const raster = page.locator(`${lab} .panel-slice .slice-raster`);
  const square = (await raster.count()) > 0 ? await raster.boundingBox() : null;
  const viewport = page.viewportSize();
  if (!viewport) throw new Error('no viewport');
  return { complex, square, viewport };
}

for (const viewport of [{ width: 390, height: 844 }, { width: 412, height: 915 }]) {
  test.describe(`a ${String(viewport.width)}×${String(viewport.height)} phone`, () => {
    test.use({ viewport, hasTouch: true, isMobile: true });
    test('the φ plane and the slice take the full width; the slice’s square is over 300 px @once', async ({ page }) => {
      await page.goto('./?robot=3rrr');
      await settle(page);
      const { complex } = await viewSizes(page);
      expect(complex?.width ?? 0).toBeGreaterThanOrEqual(viewport.width - 16);
      await page.goto('./?robot=3rrr&preset=cusp&view=slice');
      await expect(page.locator(`${lab} .panel-slice`)).toHaveAttribute('data-slice', /^ready/);
      await settle(page);
      const slice = await page.locator(`${lab} .panel-slice`).boundingBox();
      expect(slice?.width ?? 0).toBeGreaterThanOrEqual(viewport.width - 16);
      const { square } = await viewSizes(page);
      expect(Math.min(square?.width ?? 0, square?.height ?? 0)).toBeGreaterThanOrEqual(300);
    });
  });
}

for (const viewport of [{ width: 1280, height: 800 }, { width: 1366, height: 768 }, { width: 1920, height: 1080 }]) {
  test.describe(`a ${String(viewport.width)}×${String(viewport.height)} desktop`, () => {
    test.use({ viewport, hasTouch: false, isMobile: false });
    test('the slice’s square is at least 300 px, the φ plane above it at least 300 px wide, and the solution line in view without scrolling @once', async ({ page }) => {
      await page.goto('./?robot=3rrr&preset=cusp&view=slice');
      await expect(page.locator(`${lab} .panel-slice`)).toHaveAttribute('data-slice', /^ready/);
      await settle(page);
      const { complex, square } = await viewSizes(page);
      expect(Math.min(square?.width ?? 0, square?.height ?? 0)).toBeGreaterThanOrEqual(300);
      expect(complex?.width ?? 0).toBeGreaterThanOrEqual(300);
      // The branch line under the readout: on screen, the page not scrolled and not scrollable.
      const line = await page.locator(`${lab} .branch-line`).boundingBox();
      expect(line, 'the solution line').not.toBeNull();
      expect((line?.y ?? Infinity) + (line?.height ?? 0)).toBeLessThanOrEqual(viewport.height);
      expect(await page.evaluate(() => document.documentElement.scrollHeight)).toBeLessThanOrEqual(viewport.height);
      const side = page.locator(`${lab} .lab-side`);
      expect(await side.evaluate((el) => el.scrollTop)).toBe(0);
      // Both views and the whole solution line within the side column's visible part.
      const sideBox = await side.boundingBox();
      expect((line?.y ?? Infinity) + (line?.height ?? 0)).toBeLessThanOrEqual((sideBox?.y ?? 0) + (sideBox?.height ?? 0) + 1);
    });
  });
}

test.describe('the 320×480 embed', () => {
  test.use({ viewport: { width: 320, height: 480 } });
  test('its p2 tab names the view p2 shows, and follows when the view switches', async ({ page }) => {
    const tab = page.locator(`${lab} .side-tab[data-tab="p2"]`);
    await page.goto('./?robot=3rrr&embed=1');
    await expect(tab).toHaveText('φ plane');
    await page.locator(`${lab} .panel-complex:not(.panel-slice) .p2-switch`).click();
    await expect(page.locator(`${lab} .panel-slice`)).toBeVisible();
    await expect(tab).toHaveText('Slice θ1θ2');
    await page.locator(`${lab} .panel-slice .p2-switch:not(.cusp-go)`).click();
    await expect(page.locator(`${lab} .panel-slice`)).toBeHidden();
    await expect(tab).toHaveText('φ plane');
    // A link to the slice opens on it, named so; the five-bar's tab names its own plane.
    await page.goto('./?robot=3rrr&embed=1&view=slice');
    await expect(tab).toHaveText('Slice θ1θ2');
    await page.goto('./?robot=3rrr&embed=1&view=slice&lang=es');
    await expect(tab).toHaveText('Corte θ1θ2');
    await page.goto('./?robot=five-bar&embed=1');
    await expect(tab).toHaveText('θ1θ2 plane');
  });
});

/** The slice's raster shades (slicePart's SHADES), by real count. */
const SHADE_COUNT: Record<string, number> = { '255,255,255': 0, '222,233,247': 2, '176,204,236': 4, '120,164,222': 6 };

for (const route of ['worker', 'frames'] as const) {
  test(`zoomed in, the slice's shading is recomputed for the visible window once the view rests (${route}): fine cells, each the forward solver's count`, async ({ page }) => {
    test.setTimeout(60_000);
    const errors = watchConsole(page);
    if (route === 'frames') {
      await page.addInitScript(() => {
        // What an opaque-origin frame does: new Worker throws.
        (window as unknown as { Worker: unknown }).Worker = function refused(): never {
          throw new DOMException('workers are not allowed here', 'SecurityError');
        };
      });
    }
    await page.goto('./?robot=3rrr&preset=cusp&view=slice');
    const slice = page.locator(`${lab} .panel-slice`);
    await expect(slice).toHaveAttribute('data-slice', /^ready/, { timeout: 20_000 });
    await expect(slice).toHaveAttribute('data-slice-route', route);
    await settle(page);
    // At home the 128² raster is fine enough: no window.
    await expect(slice).toHaveAttribute('data-slice-window', 'none');
    // Near the cusp's horn, where the regions are narrow.
    await zoomIn(page, '.panel-slice', 0.55, 0.3, 6);
    await expect(slice).toHaveAttribute('data-slice-window', /^-?[\d.]+ /, { timeout: 30_000 });
    const [x0, x1, y0, y1, nx, ny] = ((await slice.getAttribute('data-slice-window')) ?? '').split(' ').map(Number) as [number, number, number, number, number, number];
    // The window's raster: its cells at most 3 CSS px on screen, and it covers the part of the square in view.
    await expect(slice.locator('canvas.slice-raster')).toHaveCount(1);
    const windowCanvas = slice.locator('canvas.slice-window');
    await expect(windowCanvas).toHaveAttribute('width', String(nx));
    const box = await windowCanvas.boundingBox();
    const panel = await slice.boundingBox();
    if (!box || !panel) throw new Error('no window raster');
    expect(box.width / nx).toBeLessThanOrEqual(3);
    expect(box.height / ny).toBeLessThanOrEqual(3);
    expect(box.x).toBeLessThanOrEqual(panel.x + 1);
    expect(box.y).toBeLessThanOrEqual(panel.y + 1);
    expect(box.x + box.width).toBeGreaterThanOrEqual(panel.x + panel.width - 1);
    expect(box.y + box.height).toBeGreaterThanOrEqual(panel.y + panel.height - 1);
    // Its pixels, read back, against the forward solver at each sampled cell's centre.
    const pixels = await windowCanvas.evaluate((c: HTMLCanvasElement) => {
      const copy = document.createElement('canvas');
      copy.width = c.width;
      copy.height = c.height;
      const ctx = copy.getContext('2d');
      if (!ctx) return [];
      ctx.drawImage(c, 0, 0);
      return [...ctx.getImageData(0, 0, c.width, c.height).data];
    });
    expect(pixels.length).toBe(4 * nx * ny);
    const preset = THREE_RRR_PRESETS.find((p) => p.id === 'cusp');
    if (!preset) throw new Error('no cusp preset');
    const { geometry, theta } = preset.state;
    const seen = new Set<number>();
    for (let j = 0; j < ny; j += 7) {
      for (let i = 0; i < nx; i += 7) {
        // Image rows run down, θ2 up.
        const o = 4 * ((ny - 1 - j) * nx + i);
        const shown = SHADE_COUNT[`${String(pixels[o])},${String(pixels[o + 1])},${String(pixels[o + 2])}`];
        const t1 = x0 + ((i + 0.5) * (x1 - x0)) / nx;
        const t2 = y0 + ((j + 0.5) * (y1 - y0)) / ny;
        const real = threeRRRForward(geometry, [t1, t2, theta[2]]).filter((r) => r.real).length;
        expect(shown, `cell ${String(i)}, ${String(j)} at (${String(t1)}, ${String(t2)})`).toBe(real);
        seen.add(real);
      }
    }
    expect(seen.size, 'the window crosses a region boundary').toBeGreaterThan(1);
    // Back home: the window goes, the full raster shows alone.
    await slice.getByRole('button', { name: 'Fit the view' }).click();
    await expect(slice).toHaveAttribute('data-slice-window', 'none');
    await expect(windowCanvas).toBeHidden();
    expect(errors).toEqual([]);
  });
}

test('a pan or zoom of the slice asks for its window once, when it rests, not on every frame', async ({ page }) => {
  await page.goto('./?robot=3rrr&preset=cusp&view=slice');
  const slice = page.locator(`${lab} .panel-slice`);
  await expect(slice).toHaveAttribute('data-slice', /^ready/, { timeout: 20_000 });
  await settle(page);
  // Count the window requests: each one marks the panel "computing" (a mutation record even when the value stays).
  await slice.evaluate((el) => {
    const w = window as unknown as { windowAsks: number };
    w.windowAsks = 0;
    new MutationObserver((records) => {
      for (const r of records) if (el.getAttribute('data-slice-window') === 'computing' && r.attributeName === 'data-slice-window') w.windowAsks++;
    }).observe(el, { attributes: true, attributeFilter: ['data-slice-window'] });
  });
  const box = await slice.boundingBox();
  if (!box) throw new Error('no slice');
  await zoomIn(page, '.panel-slice', 0.5, 0.5, 4);
  // Twenty pan frames, then rest.
  const from = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
  if (usesTouch()) {
    const session = await page.context().newCDPSession(page);
    await session.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ ...from, id: 1 }] });
    for (let i = 1; i <= 20; i++) await session.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: from.x + 3 * i, y: from.y, id: 1 }] });
    await session.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  } else {
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    for (let i = 1; i <= 20; i++) await page.mouse.move(from.x + 3 * i, from.y);
    await page.mouse.up();
  }
  await expect(slice).toHaveAttribute('data-slice-window', /^-?[\d.]+ /, { timeout: 20_000 });
  await page.waitForTimeout(600);
  const asks = await page.evaluate(() => (window as unknown as { windowAsks: number }).windowAsks);
  // The zoom's rest and the pan's (a pinch or wheel that paused between steps may rest once more).
  expect(asks).toBeGreaterThanOrEqual(1);
  expect(asks).toBeLessThanOrEqual(4);
});
