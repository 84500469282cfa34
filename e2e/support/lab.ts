// Reading the lab from the page: readout values (exact, from data-value), handle centres, branch labels, console errors.
import { expect, type Page } from '@playwright/test';
import { usesTouch, type Point } from './gestures';

export async function readValue(page: Page, param: string): Promise<number> {
  const raw = await page.locator(`.lab:not([hidden]) [data-param="${param}"]`).getAttribute('data-value');
  expect(raw, `readout ${param} has a value`).not.toBeNull();
  const v = Number(raw);
  expect(Number.isFinite(v), `readout ${param}=${String(raw)} is finite`).toBe(true);
  return v;
}

export async function readValues<K extends string>(page: Page, params: readonly K[]): Promise<Record<K, number>> {
  const out = {} as Record<K, number>;
  for (const p of params) out[p] = await readValue(page, p);
  return out;
}

export const rad = (deg: number): number => (deg * Math.PI) / 180;
export const deg = (r: number): number => (r * 180) / Math.PI;
/** Difference of two angles in degrees, folded to (−180, 180]. */
export const angleGap = (a: number, b: number): number => Math.abs(((((a - b) % 360) + 540) % 360) - 180);

export async function handleCentre(page: Page, name: string): Promise<Point> {
  const box = await page.locator(`.lab:not([hidden]) [data-handle="${name}"]`).boundingBox();
  expect(box, `handle ${name} is on screen`).not.toBeNull();
  if (!box) throw new Error(`no handle ${name}`);
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

/** Which page and document are on screen: the URL and the document's time origin (a new load, even of the same URL, has another). */
export type LabDocument = { url: URL; timeOrigin: number };

export async function labDocument(page: Page): Promise<LabDocument> {
  return { url: new URL(page.url()), timeOrigin: await page.evaluate(() => performance.timeOrigin) };
}

/** The page is still the lab it was (issue 20 §3): same origin, path and robot, the same document, the lab on screen with its readout. */
export async function expectStillTheLab(page: Page, before: LabDocument, what: string): Promise<void> {
  const now = new URL(page.url());
  expect(now.origin, what).toBe(before.url.origin);
  expect(now.pathname, what).toBe(before.url.pathname);
  expect(now.searchParams.get('robot'), what).toBe(before.url.searchParams.get('robot'));
  expect(await page.evaluate(() => performance.timeOrigin), `${what}: the same document`).toBe(before.timeOrigin);
  await expect(page.locator('.lab:not([hidden]) .panel-robot'), what).toBeVisible();
  await expect(page.locator('.lab:not([hidden]) [data-param="theta1"]'), what).toHaveAttribute('data-value', /\d/);
}

/** Collects console errors and uncaught exceptions for the whole test. */
export function watchConsole(page: Page): string[] {
  const errors: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(String(e)));
  return errors;
}

/** Every readout value text, for NaN / Infinity checks. */
export async function readoutTexts(page: Page): Promise<string[]> {
  return page.locator('[data-param]').allTextContents();
}

/**
 * Random gestures per fuzz test and device (E2E_FUZZ_ACTIONS, default 120, even): each project plays its own seeded
 * sequence, so a CI run covers 240 per lab on two devices; raise it locally for a longer hunt.
 */
export const FUZZ_ACTIONS = 2 * Math.round(Number(process.env.E2E_FUZZ_ACTIONS ?? 120) / 2);

/** A fixed seed per project name: the same sequence every run on one device, different ones across devices. */
export function fuzzSeed(project: string): number {
  let seed = 12345;
  for (const c of project) seed = (seed * 31 + c.charCodeAt(0)) % 2147483648;
  return seed;
}

/** What to measure in screenshots: pixels near one colour (per-channel tolerances), or the share of pixels two differ in. */
type PixelMeasure = { kind: 'colour'; rgb: readonly number[]; tolerance: readonly number[] } | { kind: 'differ' };

/** Decodes PNG screenshots in the page (no image library here) and measures them; -1 if they cannot be compared. */
async function measurePixels(page: Page, pngs: readonly Buffer[], measure: PixelMeasure): Promise<number> {
  return page.evaluate(
    async ({ b64s, m }) => {
      const images: ImageData[] = [];
      for (const b64 of b64s) {
        const img = new Image();
        img.src = `data:image/png;base64,${b64}`;
        await img.decode();
        const canvas = document.createElement('canvas');
        canvas.width = img.width;
        canvas.height = img.height;
        const ctx = canvas.getContext('2d');
        if (!ctx) return -1;
        ctx.drawImage(img, 0, 0);
        images.push(ctx.getImageData(0, 0, img.width, img.height));
      }
      const [x, y] = images;
      if (!x) return -1;
      let count = 0;
      if (m.kind === 'colour') {
        for (let i = 0; i < x.data.length; i += 4) {
          const near = [0, 1, 2].every((k) => Math.abs((x.data[i + k] ?? 0) - (m.rgb[k] ?? 0)) < (m.tolerance[k] ?? 0));
          if (near && (x.data[i + 3] ?? 0) > 200) count++;
        }
        return count;
      }
      if (!y || x.width !== y.width || x.height !== y.height) return -1;
      for (let i = 0; i < x.data.length; i += 4) {
        if (Math.max(...[0, 1, 2].map((k) => Math.abs((x.data[i + k] ?? 0) - (y.data[i + k] ?? 0)))) > 24) count++;
      }
      return count / (x.width * x.height);
    },
    { b64s: pngs.map((b) => b.toString('base64')), m: measure },
  );
}

/** Pixels of a screenshot within `tolerance` of `rgb` in each channel (and nearly opaque). */
export async function colourPixels(page: Page, png: Buffer, rgb: readonly number[], tolerance: readonly number[]): Promise<number> {
  return measurePixels(page, [png], { kind: 'colour', rgb, tolerance });
}

/** The share of pixels (0…1) that differ by more than a little between two screenshots of the same size. */
export async function differingShare(page: Page, a: Buffer, b: Buffer): Promise<number> {
  return measurePixels(page, [a, b], { kind: 'differ' });
}

/**
 * Starts every page of this test as a returning student's: each first-visit hint (issue 20 §4) already finished, in
 * the lab's storage (no URL option, so the lab behaves as for anyone who dismissed them). Only for tests about
 * something else whose assertions a note in p1 would change, such as the exact list of Tab stops.
 */
export async function withHintsDone(page: Page): Promise<void> {
  await page.addInitScript(() => {
    try {
      localStorage.setItem('m-parola-hints', 'five-bar:fk five-bar:ik 3rrr:fk 3rrr:ik 3rpr:fk 3rpr:ik');
    } catch {
      // A frame sandboxed without storage: its hint shows, as it would for a student.
    }
  });
}

/** Presses at a point and reports which handle took the press (the drawn centre nearest wins where targets overlap). */
export async function pressedHandle(page: Page, at: Point): Promise<string | null> {
  if (usesTouch()) {
    const session = await page.context().newCDPSession(page);
    await session.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: at.x, y: at.y, id: 1 }] });
    const name = await page.locator('.lab:not([hidden]) .handle.active').getAttribute('data-handle', { timeout: 2000 }).catch(() => null);
    await session.send('Input.dispatchTouchEvent', { type: 'touchCancel', touchPoints: [] });
    await session.detach();
    return name;
  }
  await page.mouse.move(at.x, at.y);
  await page.mouse.down();
  const name = await page.locator('.lab:not([hidden]) .handle.active').getAttribute('data-handle', { timeout: 2000 }).catch(() => null);
  await page.mouse.up();
  return name;
}
