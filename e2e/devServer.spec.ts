// `npm run dev` in a real browser (project `dev`, the Vite dev server, not the build): every lazy part loads from its source by its name, so each robot's curves, slice, map, paths, sheet and Spanish work there as in the build.
import { fileURLToPath } from 'node:url';
import { expect, test, type Page } from '@playwright/test';
import { createServer, type ViteDevServer } from 'vite';
import { watchConsole } from './support/lab';

// The dev server lives only while these tests run (started here, not as a web server of the whole run, so its start and
// its dependency scan do not load the machine under the other projects' tests), on a free port, watching no files.
test.describe.configure({ mode: 'serial' });
let server: ViteDevServer | null = null;
let base = '';
test.beforeAll(async () => {
  server = await createServer({
    root: fileURLToPath(new URL('..', import.meta.url)),
    logLevel: 'warn',
    server: { host: '127.0.0.1', port: Number(process.env.E2E_DEV_PORT ?? 4175), strictPort: false, watch: null },
  });
  await server.listen();
  base = server.resolvedUrls?.local[0] ?? '';
  expect(base, 'the dev server listens').not.toBe('');
});
test.afterAll(async () => {
  await server?.close();
});

const lab = '.lab:not([hidden])';

let errors: string[] = [];
/** Page loads seen, and those the test asked for: the dev server must never reload the page under the student (a dependency found late makes it re-optimise and reload). */
let loads = 0;
let visits = 0;
test.beforeEach(({ page }) => {
  errors = watchConsole(page);
  loads = 0;
  visits = 0;
  page.on('load', () => loads++);
});
test.afterEach(() => {
  expect(errors, 'console errors').toEqual([]);
  expect(loads, 'page loads (a reload by the dev server is one more)').toBe(visits);
});

/** Opens `query` (the lab's own URL options) on the dev server. */
async function visit(page: Page, query: string): Promise<void> {
  visits++;
  await page.goto(new URL(query, base).href);
}

for (const [robot, slice] of [
  ['3rrr', 'preset=cusp'],
  ['3rpr', 'preset=literature'],
] as const) {
  test(`${robot}: the type-2 curves, the slice and the map come from their own parts`, async ({ page }) => {
    await visit(page, `./?robot=${robot}&mode=ik`);
    const p1 = page.locator(`${lab} .panel-robot`);
    await expect(p1).toHaveAttribute('data-task-curves', /^[1-9]/, { timeout: 30_000 });
    await visit(page, `./?robot=${robot}&${slice}&view=slice&dex=map`);
    await expect(page.locator(`${lab} .panel-slice`)).toHaveAttribute('data-slice', /^ready/, { timeout: 30_000 });
    await expect(p1).toHaveAttribute('data-gci-cells', /^\d+x\d+$/, { timeout: 30_000 });
  });
}

test('five-bar: the Values sheet evaluates an expression (mathjs), the path tool opens, Spanish loads', async ({ page }) => {
  await visit(page, './?robot=five-bar');
  await page.getByRole('button', { name: 'Values' }).click();
  const input = page.locator('.parameter-sheet input[data-param="t1"]');
  await input.fill('pi/4');
  await input.press('Enter');
  await expect(page.locator('#sheet-t1-message')).toContainText('set to', { timeout: 30_000 });
  await page.getByRole('button', { name: 'Path', exact: true }).click();
  await expect(page.locator(`${lab} .path-bar`)).toBeVisible({ timeout: 30_000 });
  await visit(page, './?robot=3rpr&lang=es');
  await expect(page.getByRole('radio', { name: 'Cinemática inversa' })).toBeVisible({ timeout: 30_000 });
});
