// Installable, offline-capable lab: the service worker precaches the build, the lab works offline after one visit, nothing leaves the origin.
import { readdirSync, readFileSync } from 'node:fs';
import { join, relative, sep } from 'node:path';
import { gzipSync } from 'node:zlib';
import { expect, test, type Page } from '@playwright/test';
import { drag } from './support/gestures';
import { angleGap, handleCentre, readValue, watchConsole } from './support/lab';

const DIST = 'dist';

/** Resolves once a service worker controls the page (the worker claims its first client on activate). */
async function untilControlled(page: Page): Promise<void> {
  await page.evaluate(async () => {
    await navigator.serviceWorker.ready;
    if (navigator.serviceWorker.controller) return;
    await new Promise<void>((resolve) => {
      navigator.serviceWorker.addEventListener('controllerchange', () => {
        resolve();
      }, { once: true });
    });
  });
}

function precacheList(): string[] {
  const match = /const PRECACHE = (\[.*?\]);/.exec(readFileSync(join(DIST, 'sw.js'), 'utf8'));
  expect(match, 'sw.js has a precache list').not.toBeNull();
  return JSON.parse(match?.[1] ?? '[]') as string[];
}

let errors: string[] = [];
test.beforeEach(({ page }) => {
  errors = watchConsole(page);
});
test.afterEach(() => {
  expect(errors, 'console errors').toEqual([]);
});

test('after one visit the lab loads and works with the network off', async ({ page, context }) => {
  await page.goto('./?robot=five-bar');
  await expect(page.locator('[data-param="theta1"]')).toHaveAttribute('data-value', /\d/);
  await untilControlled(page);

  await context.setOffline(true);
  // The worker's own fetches are offline too, so the reload below can only be answered from the cache.
  const [worker] = context.serviceWorkers();
  expect(worker, 'a service worker runs').toBeDefined();
  expect(await worker?.evaluate(() => fetch(`./index.html?probe=${String(Date.now())}`, { cache: 'no-store' }).then(() => 'online', () => 'offline'))).toBe('offline');

  const response = await page.reload();
  expect(response?.fromServiceWorker(), 'the page came from the service worker').toBe(true);
  await expect(page.locator('[data-param="theta1"]')).toHaveAttribute('data-value', /\d/);
  const before = await readValue(page, 'theta1');
  const at = await handleCentre(page, 'θ1');
  await drag(page, at, { x: at.x - 40, y: at.y + 30 });
  expect(angleGap(await readValue(page, 'theta1'), before)).toBeGreaterThan(5);

  // Any query string is answered by the cached page, and the state in it still applies.
  await page.goto('./?robot=five-bar&t1=100');
  await expect(page.locator('[data-param="theta1"]')).toHaveAttribute('data-value', /\d/);
  expect(await readValue(page, 'theta1')).toBeCloseTo(100, 9);
  await context.setOffline(false);
});

test('after one visit to the five-bar, the 3RRR opens offline too: its part was precached', async ({ page, context }) => {
  await page.goto('./?robot=five-bar');
  await expect(page.locator('[data-param="theta1"]')).toHaveAttribute('data-value', /\d/);
  await untilControlled(page);
  // Installed means precached: the worker activates only once every file of the build is in its cache.
  await context.setOffline(true);
  await page.getByRole('radio', { name: '3RRR' }).check();
  await expect(page.locator('.lab:not([hidden]).lab-3rrr')).toBeVisible();
  await expect(page.locator('.lab:not([hidden]) [data-param="theta3"]')).toHaveAttribute('data-value', /\d/);
  // A link to it, opened offline: the 3RRR from the cache, with the link's state.
  await page.goto('./?robot=3rrr&t1=40');
  await expect(page.locator('.lab:not([hidden]).lab-3rrr')).toBeVisible();
  await expect(page.locator('[data-param="theta1"]')).toHaveAttribute('data-value', /\d/);
  expect(await readValue(page, 'theta1')).toBeCloseTo(40, 9);
  const at = await handleCentre(page, 'θ2');
  const before = await readValue(page, 'theta2');
  await drag(page, at, { x: at.x - 20, y: at.y + 15 });
  expect(angleGap(await readValue(page, 'theta2'), before)).toBeGreaterThan(2);
  await context.setOffline(false);
});

test('a visit, service worker install included, requests nothing from another origin', async ({ page, context, baseURL }) => {
  const origin = new URL(baseURL ?? '').origin;
  const urls: string[] = [];
  // The context sees the page's and the service worker's requests.
  context.on('request', (request) => urls.push(request.url()));
  await page.goto('./?robot=five-bar');
  await expect(page.locator('[data-param="theta1"]')).toHaveAttribute('data-value', /\d/);
  await untilControlled(page);
  const at = await handleCentre(page, 'θ1');
  await drag(page, at, { x: at.x - 40, y: at.y + 30 });
  await page.reload();
  await expect(page.locator('[data-param="theta1"]')).toHaveAttribute('data-value', /\d/);
  expect(urls.length).toBeGreaterThan(3);
  expect(urls.filter((url) => !url.startsWith(`${origin}/`))).toEqual([]);
});

// Tagged @desktop-only: these read dist/ from disk, so once is enough (the phone and tablet projects leave them out).
test.describe('build output @desktop-only', () => {
  test('the first load (index.html with its inlined script and styles) is at most 45 KB gzip', () => {
    // The same measure as scripts/report-size.mjs (npm run build prints it): gzip level 9 of the page as served.
    // Issue 21 §3: the shell and the default robot only; every other robot is a lazy part.
    const size = gzipSync(readFileSync(join(DIST, 'index.html')), { level: 9 }).length;
    expect(size).toBeLessThanOrEqual(45 * 1024);
    expect(readdirSync(join(DIST, 'lazy')).some((name) => /^threeRRR-[0-9a-f]+\.js$/.test(name))).toBe(true);
    // Nothing else is needed to start: no script or style linked from it, other than the lazy parts loaded later.
    expect(readFileSync(join(DIST, 'index.html'), 'utf8')).not.toMatch(/<script[^>]+src=|<link[^>]+stylesheet/);
  });

  test('sw.js precaches every built file (lazy chunks, index.html, manifest, icons) and nothing else', () => {
    const list = precacheList();
    const all = readdirSync(DIST, { recursive: true, withFileTypes: true })
      .filter((entry) => entry.isFile())
      .map((entry) => relative(DIST, join(entry.parentPath, entry.name)).split(sep).join('/'))
      .filter((file) => file !== 'sw.js');
    expect([...list].sort()).toEqual([...all].sort());
    // The lazy parts (mathjs, the Share dialog …) are classic scripts in lazy/.
    const lazy = readdirSync(join(DIST, 'lazy'));
    expect(lazy.some((name) => name.startsWith('expression-'))).toBe(true);
    for (const name of lazy) expect(list).toContain(`lazy/${name}`);
    for (const file of ['index.html', 'manifest.webmanifest', 'icons/icon-192.png', 'icons/icon-512.png', 'icons/maskable-512.png']) {
      expect(list).toContain(file);
    }
    // Relative URLs only: the lab may be served from any sub-path.
    for (const url of list) expect(url).not.toMatch(/^\/|^[a-z]+:/i);
  });

  test('Chromium parses the manifest without errors and finds its icons', async ({ page }) => {
    await page.goto('./?robot=five-bar');
    const session = await page.context().newCDPSession(page);
    const manifest = await session.send('Page.getAppManifest');
    expect(manifest.errors).toEqual([]);
    expect(manifest.url).toMatch(/\/manifest\.webmanifest$/);
    const parsed = JSON.parse(manifest.data ?? '{}') as { name?: string; icons?: { src: string; sizes: string; purpose?: string }[] };
    expect(parsed.name).toBe('m-PaRoLa — planar parallel robot lab');
    for (const icon of parsed.icons ?? []) {
      const response = await page.request.get(new URL(icon.src, manifest.url).href);
      expect(response.status(), icon.src).toBe(200);
      expect(response.headers()['content-type']).toBe('image/png');
    }
    await untilControlled(page);
    const { installabilityErrors } = await session.send('Page.getInstallabilityErrors');
    // Every Playwright context is an incognito profile, where Chromium never offers installation; nothing else may be missing.
    expect(installabilityErrors.filter((e) => e.errorId !== 'in-incognito')).toEqual([]);
  });
});
