// Issue 12's views in the browser: the dexterity map switches from the legend and round-trips through its link key, its scale is readable on a phone, the load arrow drags by touch, and κ, 1/κ, GCI and τ are never NaN.
import { expect, test, type Page } from '@playwright/test';
import { drag, usesTouch, type Point } from './support/gestures';
import { differingShare, handleCentre, readValue, watchConsole } from './support/lab';

const lab = '.lab:not([hidden])';

let errors: string[] = [];
test.beforeEach(({ page }) => {
  errors = watchConsole(page);
});
test.afterEach(() => {
  expect(errors, 'console errors').toEqual([]);
});

/** Opens p1's legend and waits for the dexterity part to have added its switches (it loads in idle time). */
async function openLegend(page: Page): Promise<void> {
  await page.locator(`${lab} .panel-robot .legend-toggle`).click();
  await expect(page.locator(`${lab} .legend-switch[data-switch="map"]`)).toBeVisible();
}

/** The query of the page's URL once the lab has written it (a drag's or a switch's state reaches the URL shortly after). */
async function urlHas(page: Page, key: string, value: string | null): Promise<void> {
  await expect.poll(() => new URL(page.url()).searchParams.get(key)).toBe(value);
}

test('the map switches on from the legend, survives a reload through dex=map, and switches off', async ({ page }) => {
  await page.goto('./?robot=five-bar');
  await openLegend(page);
  const raster = page.locator(`${lab} .panel-robot canvas.dex-raster`);
  const jointRaster = page.locator(`${lab} .panel-joint canvas.dex-raster`);
  await expect(raster).toBeHidden();
  const mapSwitch = page.locator(`${lab} .legend-switch[data-switch="map"]`);
  await expect(mapSwitch).toHaveAttribute('aria-pressed', 'false');
  await mapSwitch.click();
  await expect(mapSwitch).toHaveAttribute('aria-pressed', 'true');
  await expect(raster).toBeVisible();
  await expect(jointRaster).toBeVisible();
  // The exact map (256 cells along its longer side), computed off the main thread, and the index in its scale.
  await expect(page.locator(`${lab} .panel-robot`)).toHaveAttribute('data-map-cells', /256/);
  await expect(page.locator(`${lab} .panel-robot`)).toHaveAttribute('data-map-worker', 'true');
  await expect(page.locator(`${lab} .dex-scale`)).toContainText(/GCI\s0\.\d\d/);
  await urlHas(page, 'dex', 'map');

  await page.reload();
  await expect(raster).toBeVisible();
  await openLegend(page);
  await expect(mapSwitch).toHaveAttribute('aria-pressed', 'true');
  await mapSwitch.click();
  await expect(raster).toBeHidden();
  await expect(page.locator(`${lab} .dex-scale`)).toBeHidden();
  await urlHas(page, 'dex', null);
});

/** Presses at `from`, moves through `path` and holds (touch through CDP on touch devices); returns the release. */
async function hold(page: Page, from: Point, path: readonly Point[]): Promise<() => Promise<void>> {
  if (usesTouch()) {
    const session = await page.context().newCDPSession(page);
    await session.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: from.x, y: from.y, id: 1 }] });
    for (const p of path) await session.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: p.x, y: p.y, id: 1 }] });
    return async () => {
      await session.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
      await session.detach();
    };
  }
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  for (const p of path) await page.mouse.move(p.x, p.y);
  return async () => {
    await page.mouse.up();
  };
}

/** As hold, with two animation frames between moves (a finger's pace), so the page draws between them. */
async function holdPaced(page: Page, from: Point, path: readonly Point[]): Promise<() => Promise<void>> {
  const frames = (): Promise<void> => page.evaluate(() => new Promise<void>((r) => { requestAnimationFrame(() => { requestAnimationFrame(() => { r(); }); }); }));
  if (usesTouch()) {
    const session = await page.context().newCDPSession(page);
    await session.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: from.x, y: from.y, id: 1 }] });
    for (const p of path) {
      await session.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: p.x, y: p.y, id: 1 }] });
      await frames();
    }
    return async () => {
      await session.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
      await session.detach();
    };
  }
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  for (const p of path) {
    await page.mouse.move(p.x, p.y);
    await frames();
  }
  return async () => {
    await page.mouse.up();
  };
}

test('during a design drag the map is a 64-cell draft that follows the design; when the finger lifts it is exact (256)', async ({ page }) => {
  await page.goto('./?robot=five-bar&dex=map');
  const panel = page.locator(`${lab} .panel-robot`);
  await expect(panel).toHaveAttribute('data-map-cells', /256/);
  const gciBefore = await readValue(page, 'gci');
  const b1 = await handleCentre(page, 'B1');
  const path = Array.from({ length: 8 }, (_, i) => ({ x: b1.x - 4 * (i + 1), y: b1.y - 3 * (i + 1) }));
  const release = await hold(page, b1, path);
  await expect(panel).toHaveAttribute('data-map-cells', /^\d+x64$|^64x\d+$/);
  await release();
  await expect(panel).toHaveAttribute('data-map-cells', /256/);
  // The stretched design has another index, and the readout has it.
  await expect.poll(async () => readValue(page, 'gci')).not.toBeCloseTo(gciBefore, 4);
});

test('with the map hidden the GCI comes from a 64-cell map, within 1 % of the 256-cell one the shown map gives', async ({ page }) => {
  await page.goto('./?robot=five-bar');
  const panel = page.locator(`${lab} .panel-robot`);
  await expect(panel).toHaveAttribute('data-gci-cells', /^\d+x64$|^64x\d+$/);
  const hidden = await readValue(page, 'gci');
  expect(hidden).toBeGreaterThan(0);
  await openLegend(page);
  await page.locator(`${lab} .legend-switch[data-switch="map"]`).click();
  await expect(panel).toHaveAttribute('data-gci-cells', /256/);
  await expect.poll(async () => Math.abs((await readValue(page, 'gci')) / hidden - 1)).toBeLessThan(0.01);
});

test('the map is seen: with it, p1 and the five-bar’s p2 differ from the same panels without it over much of their area', async ({ page }) => {
  for (const robot of ['five-bar', '3rrr'] as const) {
    await page.goto(`./?robot=${robot}`);
    const panels = robot === 'five-bar' ? ['.panel-robot', '.panel-joint'] : ['.panel-robot'];
    const without = await Promise.all(panels.map((p) => page.locator(`${lab} ${p}`).screenshot()));
    await page.goto(`./?robot=${robot}&dex=map`);
    await expect(page.locator(`${lab} .panel-robot`)).toHaveAttribute('data-map-cells', /256/);
    for (const [i, p] of panels.entries()) {
      // Over the grid and under the robot: a map hidden under the grid's background would leave the panel as it was.
      await expect.poll(async () => differingShare(page, without[i] as Buffer, await page.locator(`${lab} ${p}`).screenshot()), { message: `${robot} ${p}` }).toBeGreaterThan(0.2);
    }
  }
});

test('during a drag with the map shown, drafts are drawn at most one per 150 ms, and most frames leave the raster alone', async ({ page }) => {
  await page.goto('./?robot=3rrr&dex=map');
  const panel = page.locator(`${lab} .panel-robot`);
  await expect(panel).toHaveAttribute('data-map-cells', /256/);
  await page.evaluate(() => {
    const w = window as unknown as { rasterDraws: number; frames: number; counting: boolean };
    w.rasterDraws = 0;
    w.frames = 0;
    w.counting = true;
    const tick = (): void => {
      if (!w.counting) return;
      w.frames++;
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
    // Wrapped and called back with its own `this` (the canvas context), so it is never called unbound.
    // eslint-disable-next-line @typescript-eslint/unbound-method
    const put = ImageBitmapRenderingContext.prototype.transferFromImageBitmap;
    ImageBitmapRenderingContext.prototype.transferFromImageBitmap = function (this: ImageBitmapRenderingContext, ...args: Parameters<typeof put>) {
      // The map's canvas is handed a whole bitmap (RasterImage): one draw.
      if (this.canvas instanceof HTMLCanvasElement && this.canvas.classList.contains('dex-raster')) w.rasterDraws++;
      put.apply(this, args);
    };
  });
  const d = await handleCentre(page, 'D');
  const moves = 30;
  const path = Array.from({ length: moves }, (_, i) => ({ x: d.x + 20 * Math.sin((2 * Math.PI * (i + 1)) / moves), y: d.y + 15 * Math.sin((4 * Math.PI * (i + 1)) / moves) }));
  const started = Date.now();
  const release = await holdPaced(page, d, path);
  await expect(panel).toHaveAttribute('data-map-cells', /^\d+x64$|^64x\d+$/);
  const { draws, frames } = await page.evaluate(() => {
    const w = window as unknown as { rasterDraws: number; frames: number; counting: boolean };
    w.counting = false;
    return { draws: w.rasterDraws, frames: w.frames };
  });
  const elapsed = Date.now() - started;
  await release();
  expect(draws).toBeGreaterThan(0);
  // DRAFT_INTERVAL_MS (dexterityView.ts) between drafts: at most one per 150 ms of the drag, plus the first.
  expect(draws).toBeLessThanOrEqual(1 + elapsed / 150);
  expect(draws).toBeLessThan(frames / 2);
  await expect(panel).toHaveAttribute('data-map-cells', /256/);
});

test('a switch is an undo step: Undo turns the map off again, Redo turns it on', async ({ page }) => {
  await page.goto('./?robot=3rrr');
  await openLegend(page);
  const raster = page.locator(`${lab} .panel-robot canvas.dex-raster`);
  await page.locator(`${lab} .legend-switch[data-switch="map"]`).click();
  await expect(raster).toBeVisible();
  await urlHas(page, 'dex', 'map');
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(raster).toBeHidden();
  await expect(page.locator(`${lab} .legend-switch[data-switch="map"]`)).toHaveAttribute('aria-pressed', 'false');
  await page.getByRole('button', { name: 'Redo' }).click();
  await expect(raster).toBeVisible();
});

test('the 3RRR map at the current φ: its GCI is a finite index in (0, 1], the same in the readout and the scale', async ({ page }) => {
  await page.goto('./?robot=3rrr&dex=map');
  await expect(page.locator(`${lab} .panel-robot canvas.dex-raster`)).toBeVisible();
  await expect(page.locator(`${lab} [data-param="gci"]`)).toHaveAttribute('data-value', /\d/);
  const gci = await readValue(page, 'gci');
  expect(gci).toBeGreaterThan(0);
  expect(gci).toBeLessThanOrEqual(1);
  await expect(page.locator(`${lab} .dex-scale-gci`)).toHaveText(`GCI\n${gci.toFixed(2)}`);
  const kappa = await readValue(page, 'kappa');
  expect(kappa).toBeGreaterThanOrEqual(1);
  expect(await readValue(page, 'inverseKappa')).toBeCloseTo(1 / kappa, 12);
});

test('bad dex and load values get a notice and change nothing', async ({ page }) => {
  await page.goto('./?robot=five-bar&dex=maps&load=1,x');
  const notices = page.locator('.app-notices');
  await expect(notices).toContainText('dex=maps');
  await expect(notices).toContainText('load=1,x');
  await expect(page.locator(`${lab} [data-param="kappa"]`)).toHaveAttribute('data-value', /\d/);
  await expect(page.locator(`${lab} .panel-robot canvas.dex-raster`)).toBeHidden();
  await expect(page.locator(`${lab} [data-param="tau1"]`)).toHaveText('—');
});

test('the legend and the colour scale are readable on the screen: 12 px text or larger, inside p1, not under the legend', async ({ page }) => {
  await page.goto('./?robot=five-bar&dex=map');
  await openLegend(page);
  const panel = await page.locator(`${lab} .panel-robot`).boundingBox();
  const scale = await page.locator(`${lab} .dex-scale`).boundingBox();
  const legend = await page.locator(`${lab} .panel-robot .legend`).boundingBox();
  expect(panel && scale && legend).toBeTruthy();
  if (!panel || !scale || !legend) return;
  expect(scale.x).toBeGreaterThanOrEqual(panel.x);
  expect(scale.x + scale.width).toBeLessThanOrEqual(panel.x + panel.width);
  expect(scale.y + scale.height).toBeLessThanOrEqual(panel.y + panel.height);
  const overlap = Math.min(scale.x + scale.width, legend.x + legend.width) - Math.max(scale.x, legend.x) > 0 &&
    Math.min(scale.y + scale.height, legend.y + legend.height) - Math.max(scale.y, legend.y) > 0;
  expect(overlap, 'the open legend covers the colour scale').toBe(false);
  for (const selector of ['.dex-scale-ticks span', '.dex-scale-gci', '.legend-switch', '.legend-list li span']) {
    const sizes = await page.locator(`${lab} ${selector}`).evaluateAll((els) => els.map((e) => parseFloat(getComputedStyle(e).fontSize)));
    expect(sizes.length, selector).toBeGreaterThan(0);
    for (const size of sizes) expect(size, `${selector} font size`).toBeGreaterThanOrEqual(12);
  }
  for (const box of await page.locator(`${lab} .legend-switch`).evaluateAll((els) => els.map((e) => e.getBoundingClientRect().height))) {
    expect(box, 'a switch is a comfortable target').toBeGreaterThanOrEqual(32);
  }
  await expect(page.locator(`${lab} .dex-scale-ticks`)).toHaveText('10.50');
});

test('the load arrow drags (by touch on a phone) and the motor torques follow, finite', async ({ page }) => {
  await page.goto('./?robot=five-bar&load=0,-1');
  await expect(page.locator(`${lab} [data-param="tau1"]`)).toHaveAttribute('data-value', /\d/);
  const before = [await readValue(page, 'tau1'), await readValue(page, 'tau2')];
  const at = await handleCentre(page, 'load F');
  await drag(page, at, { x: at.x + 60, y: at.y + 10 });
  await expect.poll(async () => readValue(page, 'tau1')).not.toBeCloseTo(before[0] ?? 0, 3);
  const after = [await readValue(page, 'tau1'), await readValue(page, 'tau2')];
  expect(after.every(Number.isFinite)).toBe(true);
  // The force moved right: its x component is now positive, and the link says so once the finger lifts.
  await expect.poll(() => Number(new URL(page.url()).searchParams.get('load')?.split(',')[0])).toBeGreaterThan(0.1);
  // Keyboard: the handle is a tab stop with the same arrows as the others.
  await page.locator(`${lab} [data-handle="load F"]`).focus();
  const load = new URL(page.url()).searchParams.get('load') ?? '';
  await page.keyboard.press('ArrowUp');
  await expect.poll(() => new URL(page.url()).searchParams.get('load')).not.toBe(load);
});

test('the 3RRR moment dial drags and τ3 follows; a stretched five-bar chain (type 1) keeps τ finite and κ huge', async ({ page }) => {
  await page.goto('./?robot=3rrr&load=0,0,0');
  await expect(page.locator(`${lab} [data-param="tau3"]`)).toHaveAttribute('data-value', /\d/);
  expect(await readValue(page, 'tau3')).toBe(0);
  const dial = await handleCentre(page, 'load M');
  await drag(page, dial, { x: dial.x - 30, y: dial.y + 20 });
  await expect.poll(async () => Math.abs(await readValue(page, 'tau3'))).toBeGreaterThan(1e-6);
  await expect.poll(() => Number(new URL(page.url()).searchParams.get('load')?.split(',')[2] ?? 'NaN')).toBeGreaterThan(0);

  // Chain 1 stretched: P at L1 + L2 = 2.4 from A1 (to 1e-11).
  await page.goto('./?robot=five-bar&mode=ik&x=1.2&y=2.07846096908&load=1,1');
  await expect(page.locator(`${lab} [data-param="tau1"]`)).toHaveAttribute('data-value', /\d/);
  const kappa = await page.locator(`${lab} [data-param="kappa"]`).getAttribute('data-value');
  expect(kappa === 'Infinity' || Number(kappa) > 1e5, `κ = ${String(kappa)}`).toBe(true);
  // The stretched chain holds the load along its line: its motor's torque goes to 0, the other's stays finite.
  const tau2 = await readValue(page, 'tau2');
  expect(Math.abs(await readValue(page, 'tau1'))).toBeLessThan(1e-3 * Math.abs(tau2));
  expect(Math.abs(tau2)).toBeGreaterThan(0.1);
  for (const text of await page.locator(`${lab} [data-param]`).allTextContents()) expect(text).not.toMatch(/NaN|Infinity|undefined/);
});

test('where no worker can start (as in a sandboxed frame), the map is computed on the main thread in slices and still arrives exact', async ({ page }) => {
  await page.addInitScript(() => {
    // What an opaque-origin frame does: new Worker throws.
    (window as unknown as { Worker: unknown }).Worker = function refused(): never {
      throw new DOMException('workers are not allowed here', 'SecurityError');
    };
  });
  await page.goto('./?robot=3rrr&dex=map');
  const panel = page.locator(`${lab} .panel-robot`);
  await expect(panel).toHaveAttribute('data-map-cells', /256/);
  await expect(panel).toHaveAttribute('data-map-worker', 'false');
  await expect(page.locator(`${lab} .panel-robot canvas.dex-raster`)).toBeVisible();
  expect(await readValue(page, 'gci')).toBeGreaterThan(0);
});
