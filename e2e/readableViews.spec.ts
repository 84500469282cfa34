// Issue 20 §2 and §5: the singularity views are big enough to read, no button covers a tick or axis label (zoomed or not), ticks adapt to the zoom, and at 1366×768 the solution line is in view.
import { expect, test, type Page } from '@playwright/test';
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
  const raster = page.locator(`${lab} .panel-slice .slice-raster`).first();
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
