// Issue 20 §5 in the browser, on phone and desktop: the PNG holds p1 and p2 side by side (decoded and measured), CSV files of both separators import (and a one-row file is refused), Spanish writes every decimal with a comma while an expression keeps '.', the path plots' text is at least 12 CSS px with s ticks, and a missing value reads "—" without its unit.
import { readFileSync } from 'node:fs';
import { expect, test, type Locator, type Page } from '@playwright/test';
import { palette } from '../src/view/palette';
import { ROOT_COLOURS } from '../src/view/legsTriangle/rootColours';
import { settle } from './support/gestures';
import { readValue, watchConsole } from './support/lab';

const lab = '.lab:not([hidden])';
const bar = `${lab} .path-bar`;

let errors: string[] = [];
test.beforeEach(({ page }) => {
  errors = watchConsole(page);
});
test.afterEach(() => {
  expect(errors, 'console errors').toEqual([]);
});

async function open(page: Page, query: string): Promise<void> {
  await page.goto(`./?${query}`);
  await expect(page.locator(`${lab} [data-param="L1"], ${lab} [data-param="a1"]`).first()).toHaveAttribute('data-value', /\d/);
  await settle(page);
}

async function openPathTool(page: Page, name = 'Path'): Promise<void> {
  await page.getByRole('button', { name, exact: true }).click();
  await expect(page.locator(bar)).toBeVisible();
}

/** A panel's size as the lab measures it (CanvasPanel rounds its CSS box). */
async function panelSize(panel: Locator): Promise<{ w: number; h: number }> {
  const box = await panel.boundingBox();
  if (!box) throw new Error('panel not on screen');
  return { w: Math.round(box.width), h: Math.round(box.height) };
}

/** A rectangle of the PNG, in its own pixels. */
type Rect = { x: number; y: number; w: number; h: number };
/** Per rectangle: how many pixels lie within `tolerance` of each colour in every channel (colours as #rrggbb). */
type PngStats = { width: number; height: number; counts: number[][] };

/** Decodes a PNG in the page (no image library here) and counts pixels of each colour in each rectangle. */
async function pngStats(page: Page, png: Buffer, rects: readonly Rect[], colours: readonly string[], tolerance = 40): Promise<PngStats> {
  return page.evaluate(
    async ({ b64, rects, colours, tolerance }) => {
      const img = new Image();
      img.src = `data:image/png;base64,${b64}`;
      await img.decode();
      const canvas = document.createElement('canvas');
      canvas.width = img.width;
      canvas.height = img.height;
      const ctx = canvas.getContext('2d');
      if (!ctx) throw new Error('no 2D context');
      ctx.drawImage(img, 0, 0);
      const rgb = colours.map((c) => [1, 3, 5].map((k) => parseInt(c.slice(k, k + 2), 16)));
      const counts = rects.map((r) => {
        const data = ctx.getImageData(r.x, r.y, r.w, r.h).data;
        return rgb.map((c) => {
          let n = 0;
          for (let i = 0; i < data.length; i += 4) {
            if ([0, 1, 2].every((k) => Math.abs((data[i + k] ?? 0) - (c[k] ?? 0)) < tolerance)) n++;
          }
          return n;
        });
      });
      return { width: img.width, height: img.height, counts };
    },
    { b64: png.toString('base64'), rects, colours, tolerance },
  );
}

/** Exports the panels as PNG from the path bar's File menu, and returns the file. */
async function exportPng(page: Page): Promise<Buffer> {
  await page.locator(`${bar} .path-files > summary`).click();
  const download = page.waitForEvent('download');
  await page.locator(`${bar} .path-export-png`).click();
  const file = await download;
  expect(file.suggestedFilename()).toMatch(/^m-parola-(five-bar|3rrr)-path\.png$/);
  return readFileSync(await file.path());
}

/** The PNG's pixels per CSS px, and the gap between its columns (pathFiles.ts). */
const SCALE = 2;
const GAP = 8;

test.describe('the PNG holds p1 and p2 side by side', () => {
  test('five-bar: p1 on the left, its (θ1, θ2) plane on the right, each with what it draws', async ({ page }) => {
    await open(page, 'robot=five-bar');
    await openPathTool(page);
    const p1 = await panelSize(page.locator(`${lab} .panel-robot`));
    const p2 = await panelSize(page.locator(`${lab} .panel-joint`));
    const png = await exportPng(page);
    const left: Rect = { x: 0, y: 0, w: p1.w * SCALE, h: p1.h * SCALE };
    const right: Rect = { x: (p1.w + GAP) * SCALE, y: 0, w: p2.w * SCALE, h: p2.h * SCALE };
    const gap: Rect = { x: p1.w * SCALE + 2, y: 0, w: GAP * SCALE - 4, h: Math.max(p1.h, p2.h) * SCALE };
    const stats = await pngStats(page, png, [left, right, gap], [palette.input, palette.workspace, palette.singular, '#ffffff']);
    expect(stats.width).toBe((p1.w + GAP + p2.w) * SCALE);
    expect(stats.height).toBe(Math.max(p1.h, p2.h) * SCALE);
    const [l, r, g] = stats.counts as [number[], number[], number[]];
    // p1: the yellow input handles (three discs) and the blue workspace boundary.
    expect(l[0]).toBeGreaterThan(600);
    expect(l[1]).toBeGreaterThan(600);
    // p2: the yellow point of (θ1, θ2) and the red singular curves; no workspace blue there.
    expect(r[0]).toBeGreaterThan(300);
    expect(r[2]).toBeGreaterThan(100);
    expect(r[1]).toBeLessThan(20);
    // Between them, only the white gap.
    expect(g[3]).toBe(gap.w * gap.h);
  });

  test('3RRR: p1, and p2 its complex φ plane with all six root discs; then its slice, with its region raster', async ({ page }) => {
    await open(page, 'robot=3rrr');
    await openPathTool(page);
    const p1 = await panelSize(page.locator(`${lab} .panel-robot`));
    const complex = await panelSize(page.locator(`${lab} .panel-complex:not(.panel-slice)`));
    const png = await exportPng(page);
    const right: Rect = { x: (p1.w + GAP) * SCALE, y: 0, w: complex.w * SCALE, h: complex.h * SCALE };
    // A tight tolerance: the first root's orange is near the cranks' yellow.
    const stats = await pngStats(page, png, [{ x: 0, y: 0, w: p1.w * SCALE, h: p1.h * SCALE }, right], [...ROOT_COLOURS, palette.input, '#000000'], 12);
    expect(stats.width).toBe((p1.w + GAP + complex.w) * SCALE);
    expect(stats.height).toBe(Math.max(p1.h, complex.h) * SCALE);
    const [l, r] = stats.counts as [number[], number[]];
    // Every root's disc (each about 2·π·8.5² px² at this scale, less its number) is in p2, none in p1.
    for (let slot = 0; slot < 6; slot++) {
      expect(r[slot], `root ${slot + 1}'s colour in p2`).toBeGreaterThan(300);
      expect(l[slot], `root ${slot + 1}'s colour in p1`).toBeLessThan(200);
    }
    // The chosen root's black square, and p1's cranks.
    expect(r[7]).toBeGreaterThan(150);
    expect(l[6]).toBeGreaterThan(600);

    // The slice: where the screen has room it stands under the complex plane, and the file shows both in p2's column.
    await page.locator(`${lab} .p2-switch`).click();
    const slice = page.locator(`${lab} .panel-slice`);
    await expect(slice).toHaveAttribute('data-slice', /^ready/, { timeout: 30_000 });
    await settle(page);
    const withComplex = await page.locator(`${lab} .panel-complex:not(.panel-slice)`).isVisible();
    const top = withComplex ? await panelSize(page.locator(`${lab} .panel-complex:not(.panel-slice)`)) : null;
    const s = await panelSize(slice);
    // p1 as it stands now: where p2's two views take a column of their own, p1 is narrower than beside the φ plane alone.
    const p1Now = await panelSize(page.locator(`${lab} .panel-robot`));
    // The raster's colours as the page shows them: each shade covering at least a twentieth of it must be in the file.
    const shades = await slice.evaluate((panel) => {
      const raster = panel.querySelector('canvas');
      if (!raster) return [];
      const c = document.createElement('canvas');
      c.width = raster.width;
      c.height = raster.height;
      const ctx = c.getContext('2d');
      if (!ctx) return [];
      ctx.drawImage(raster, 0, 0);
      const data = ctx.getImageData(0, 0, c.width, c.height).data;
      const count = new Map<string, number>();
      for (let i = 0; i < data.length; i += 4) {
        const hex = `#${[0, 1, 2].map((k) => (data[i + k] ?? 0).toString(16).padStart(2, '0')).join('')}`;
        count.set(hex, (count.get(hex) ?? 0) + 1);
      }
      const total = data.length / 4;
      const box = raster.getBoundingClientRect(), frame = panel.getBoundingClientRect();
      // The part of the raster inside the panel, as a share of the panel.
      const visible = (Math.max(0, Math.min(box.right, frame.right) - Math.max(box.left, frame.left)) * Math.max(0, Math.min(box.bottom, frame.bottom) - Math.max(box.top, frame.top))) / (frame.width * frame.height);
      return [...count].filter(([, n]) => n / total >= 0.05).map(([hex, n]) => ({ hex, share: (n / total) * visible }));
    });
    expect(shades.length, 'the slice shows a raster of region counts').toBeGreaterThan(0);
    const file = await exportPng(page);
    const column = (p1Now.w + GAP) * SCALE;
    const sliceRect: Rect = { x: column, y: (top ? top.h + GAP : 0) * SCALE, w: s.w * SCALE, h: s.h * SCALE };
    const sliced = await pngStats(page, file, [sliceRect], [...shades.map((x) => x.hex), palette.input]);
    expect(sliced.width).toBe((p1Now.w + GAP + Math.max(s.w, top?.w ?? 0)) * SCALE);
    expect(sliced.height).toBe(Math.max(p1Now.h, (top ? top.h + GAP : 0) + s.h) * SCALE);
    const [counts] = sliced.counts as [number[]];
    shades.forEach((shade, k) => {
      expect(counts[k], `shade ${shade.hex} in the file's slice`).toBeGreaterThan(0.3 * shade.share * sliceRect.w * sliceRect.h);
    });
    // The slice's yellow point (θ1, θ2).
    expect(counts[shades.length]).toBeGreaterThan(300);
  });
});

/** Imports `content` as a CSV file through the path bar's file input. */
async function importCsv(page: Page, name: string, content: string): Promise<void> {
  await page.locator(`${bar} .path-file`).setInputFiles({ name, mimeType: 'text/csv', buffer: Buffer.from(content) });
}

test.describe('CSV in both separators', () => {
  test('a comma file and a semicolon file with decimal commas play the same poses; a one-row file is refused', async ({ page }) => {
    await open(page, 'robot=five-bar&mode=ik');
    await openPathTool(page);
    for (const [name, content] of [
      ['lab.csv', 's,x,y\n0,0.5,1.8\n1,0.7,1.6\n'],
      // As LibreOffice or Excel save it in a comma-decimal locale: ';' separators, ',' decimals, quoted text, CRLF.
      ['hoja.csv', '\uFEFF"s";"x";"y"\r\n0;0,5;1,8\r\n1;0,7;1,6\r\n'],
    ] as const) {
      await importCsv(page, name, content);
      await expect(page.locator(`${bar} .path-status`)).toContainText('imported 2 rows');
      await expect(page.locator(bar)).toHaveAttribute('data-samples', '2');
      await page.locator(`${bar} .path-scrub`).fill('1000');
      await expect.poll(() => readValue(page, 'x'), { message: name }).toBeCloseTo(0.7, 9);
      expect(await readValue(page, 'y')).toBeCloseTo(1.6, 9);
      await page.locator(`${bar} .path-scrub`).fill('0');
      await expect.poll(() => readValue(page, 'x'), { message: name }).toBeCloseTo(0.5, 9);
    }
    const x = await readValue(page, 'x');
    await importCsv(page, 'one.csv', 's;x;y\n0;0,6;1,7\n');
    await expect(page.locator(`${bar} .path-status`)).toContainText('line 2: the file has one row of values, and a path needs at least two rows');
    await expect(page.locator(bar)).toHaveAttribute('data-samples', '2');
    await importCsv(page, 'mixed.csv', 's;x,y\n0;0,6;1,7\n1;0,7;1,6\n');
    await expect(page.locator(`${bar} .path-status`)).toContainText('line 1: the header has two separators');
    expect(await readValue(page, 'x')).toBe(x);
  });

  test('in Spanish: a semicolon file imports, and a one-row file is refused in Spanish', async ({ page }) => {
    await open(page, 'robot=3rrr&mode=ik&lang=es');
    await openPathTool(page, 'Trayectoria');
    await importCsv(page, 'hoja.csv', 'x;y;phi_deg\n1;0,6;10\n1,1;0,65;12,5\n');
    await expect(page.locator(`${bar} .path-status`)).toContainText('2 filas importadas');
    await page.locator(`${bar} .path-scrub`).fill('1000');
    await expect.poll(() => readValue(page, 'x')).toBeCloseTo(1.1, 9);
    expect(await readValue(page, 'phi')).toBeCloseTo(12.5, 9);
    await importCsv(page, 'una.csv', 'x;y;phi_deg\n1;0,6;10\n');
    await expect(page.locator(`${bar} .path-status`)).toContainText('una trayectoria necesita al menos dos filas');
  });
});

/** Texts with a '.' between digits: a number written with the English decimal mark. */
const pointDecimals = (texts: readonly string[]): string[] => texts.filter((t) => /\d\.\d/.test(t));

/** Records every text a canvas 2D context draws, its font's CSS px (through the context's scale) and its canvas's plot. */
async function recordCanvasText(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const drawn: { text: string; px: number; plot: string }[] = [];
    (window as unknown as { drawnTexts: typeof drawn }).drawnTexts = drawn;
    type FillText = (this: CanvasRenderingContext2D, text: string, x: number, y: number, maxWidth?: number) => void;
    const fillText = Object.getOwnPropertyDescriptor(CanvasRenderingContext2D.prototype, 'fillText')?.value as FillText;
    CanvasRenderingContext2D.prototype.fillText = function (this: CanvasRenderingContext2D, text: string, x: number, y: number, maxWidth?: number) {
      const size = /(\d+(?:\.\d+)?)px/.exec(this.font);
      const m = this.getTransform();
      // CSS px: the font's px times the context's scale, over the canvas's pixels per CSS px as it is laid out.
      const css = this.canvas.getBoundingClientRect().width;
      const perCss = css > 0 ? this.canvas.width / css : 1;
      drawn.push({ text, px: (Number(size?.[1] ?? 0) * Math.hypot(m.a, m.b)) / perCss, plot: this.canvas.parentElement?.dataset.plot ?? '' });
      if (maxWidth === undefined) fillText.call(this, text, x, y);
      else fillText.call(this, text, x, y, maxWidth);
    };
  });
}

const drawnTexts = (page: Page): Promise<{ text: string; px: number; plot: string }[]> =>
  page.evaluate(() => (window as unknown as { drawnTexts: { text: string; px: number; plot: string }[] }).drawnTexts.slice());

test.describe('Spanish decimals', () => {
  test('the Values sheet shows commas and reads a plain number either way; an expression keeps "." and "," between arguments', async ({ page }) => {
    await open(page, 'robot=five-bar&lang=es');
    await page.getByRole('button', { name: 'Valores', exact: true }).click();
    await expect(page.locator('.sheet-status')).toHaveText('');
    await expect(page.locator('.sheet-hint')).toContainText('con coma o con punto (1,2 o 3.1416)');
    await expect(page.locator('.sheet-hint')).toContainText('en una expresión el punto es el separador decimal y la coma separa argumentos');
    await expect(page.locator('.parameter-sheet input[data-param="L2"]')).toHaveValue('1,4');
    const type = async (key: string, text: string): Promise<string> => {
      const input = page.locator(`.parameter-sheet input[data-param="${key}"]`);
      await input.fill(text);
      await input.press('Enter');
      const message = page.locator(`#sheet-${key}-message`);
      await expect(message).not.toBeEmpty();
      await settle(page);
      return (await message.textContent()) ?? '';
    };
    expect(await type('t1', '100,5')).toBe('θ1 vale ahora 100,50°.');
    expect(await readValue(page, 'theta1')).toBeCloseTo(100.5, 9);
    await expect(page.locator(`${lab} [data-param="theta1"]`)).toHaveText('100,5');
    expect(await type('t1', '100.25')).toBe('θ1 vale ahora 100,25°.');
    expect(await readValue(page, 'theta1')).toBeCloseTo(100.25, 9);
    // The announcer says the new posture with commas.
    await expect(page.locator('[data-testid="announcer"]')).toContainText('θ1 100,3°');
    expect(pointDecimals([(await page.locator('[data-testid="announcer"]').textContent()) ?? ''])).toEqual([]);
    expect(await type('t2', 'atan2(1, 1)')).toContain('45,00°');
    expect(await readValue(page, 'theta2')).toBeCloseTo(45, 9);
    expect(await type('t2', '2*30.5')).toContain('61,00°');
    // A decimal comma inside an expression is not guessed at: the value is refused and nothing changes.
    expect(await type('t2', '2*30,5')).toContain('no es una expresión');
    expect(await readValue(page, 'theta2')).toBeCloseTo(61, 9);
    // A refusal quotes what was typed, and the range in Spanish.
    expect(await type('L1', '0,01')).toContain('L1=0,01 está fuera de 0,05…10');
  });

  test("every number Spanish shows has a comma: readout, p1's ticks, the path bar, the plots, a link's notice", async ({ page }) => {
    await recordCanvasText(page);
    await open(page, 'robot=five-bar&mode=ik&lang=es&L1=0.01');
    // The link's own text is quoted as written; the lab's range is in Spanish.
    await expect(page.locator('.app-notices')).toContainText('L1=0.01 está fuera de 0,05…10');
    const readout = await page.locator(`${lab} .readout .value`).allTextContents();
    expect(readout.some((t) => /\d,\d/.test(t))).toBe(true);
    expect(pointDecimals(readout)).toEqual([]);
    // Zoomed in (by keyboard, on every device) until p1's grid steps are fractions.
    const p1 = page.locator(`${lab} .panel-robot`);
    await p1.focus();
    for (let i = 0; i < 6; i++) await page.keyboard.press('+');
    await settle(page);
    const ticks = await p1.locator('.panel-grid text').allTextContents();
    expect(ticks.some((t) => /\d,\d/.test(t))).toBe(true);
    expect(pointDecimals(ticks)).toEqual([]);
    await openPathTool(page, 'Trayectoria');
    await page.locator(`${bar} .path-shape`).selectOption('segment');
    await expect(page.locator(bar)).toHaveAttribute('data-samples', '1001');
    await page.locator(`${bar} .path-scrub`).fill('250');
    await expect(page.locator(`${bar} .path-status`)).toHaveText('s = 0,250');
    expect(await page.locator(`${bar} .path-speed option`).allTextContents()).toEqual(['0,25×', '1×', '4×']);
    await page.locator(`${bar} .path-plots-toggle`).click();
    await expect(page.locator(`${lab} .path-plot`).first()).toBeVisible();
    await settle(page);
    const plotTexts = (await drawnTexts(page)).filter((d) => d.plot !== '').map((d) => d.text);
    expect(plotTexts).toContain('0,5');
    expect(pointDecimals(plotTexts)).toEqual([]);
  });
});

test("Spanish decimals: the 3RRR's end φ field shows a comma and reads one, whatever the browser's language", async ({ page }) => {
  await open(page, 'robot=3rrr&mode=ik&lang=es');
  await openPathTool(page, 'Trayectoria');
  await page.locator(`${bar} .path-shape`).selectOption('segment');
  await expect(page.locator(bar)).toHaveAttribute('data-samples', '1001');
  const field = page.locator(`${bar} .path-end-phi`);
  await expect(field).toHaveValue('10');
  await field.fill('12,5');
  await field.press('Tab');
  await page.locator(`${bar} .path-scrub`).fill('1000');
  await expect.poll(() => readValue(page, 'phi')).toBeCloseTo(12.5, 9);
  await expect(field).toHaveValue('12,5');
  // Something that is not a number changes nothing, and the field shows the end φ again.
  await field.fill('doce');
  await field.press('Tab');
  await expect(field).toHaveValue('12,5');
  expect(await readValue(page, 'phi')).toBeCloseTo(12.5, 9);
});

test('path plots: s has tick values, 1/κ is drawn from 0, and every text is at least 12 CSS px', async ({ page }) => {
  await recordCanvasText(page);
  await open(page, 'robot=3rrr&mode=ik');
  await openPathTool(page);
  await page.locator(`${bar} .path-shape`).selectOption('circle');
  await expect(page.locator(bar)).toHaveAttribute('data-samples', '1001');
  await page.locator(`${bar} .path-plots-toggle`).click();
  // On a phone one plot shows at a time: show 1/κ.
  const choice = page.locator(`${lab} .path-plot-choice`);
  if (await choice.isVisible()) await choice.selectOption('inverseKappa');
  const kappa = page.locator(`${lab} .path-plot[data-plot="inverseKappa"]`);
  await expect(kappa).toBeVisible();
  await settle(page);
  const drawn = (await drawnTexts(page)).filter((d) => d.plot === 'inverseKappa');
  const texts = drawn.map((d) => d.text);
  for (const s of ['0', '0.5', '1']) expect(texts, `s tick ${s}`).toContain(s);
  expect(texts).toContain('s');
  expect(texts).toContain('0.0');
  for (const d of drawn) expect(d.px, `“${d.text}”`).toBeGreaterThanOrEqual(12);
  expect(drawn.length).toBeGreaterThan(6);
});

test('an unreachable value reads "—", not "—°", and its unit comes back with it', async ({ page }) => {
  await open(page, 'robot=five-bar&mode=ik&x=5&y=5');
  const row = (param: string): Locator => page.locator(`${lab} .readout-row`).filter({ has: page.locator(`[data-param="${param}"]`) }).locator('dd');
  for (const param of ['theta1', 'theta2']) await expect(row(param)).toHaveText('—', { useInnerText: true });
  await open(page, 'robot=five-bar&mode=ik&x=0.5&y=1.8');
  await expect(row('theta1')).toHaveText(/^\d+\.\d°$/, { useInnerText: true });
  await open(page, 'robot=3rrr&mode=ik&x=9&y=9');
  for (const param of ['theta1', 'theta2', 'theta3']) await expect(row(param)).toHaveText('—', { useInnerText: true });
});
