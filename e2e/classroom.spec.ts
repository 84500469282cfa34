// Classroom features in a real browser: copy link round trip, reset and presets, every embed option, postMessage trust, Spanish.
import { expect, test, type Page } from '@playwright/test';
import { CourseServer } from './support/coursePage';
import { drag, settle } from './support/gestures';
import { handleCentre, readValue, readValues, watchConsole } from './support/lab';

let errors: string[] = [];
test.beforeEach(({ page }) => {
  errors = watchConsole(page);
});
test.afterEach(() => {
  expect(errors, 'console errors').toEqual([]);
});

async function open(page: Page, query: string): Promise<void> {
  await page.goto(`./?${query}`);
  await expect(page.locator('.lab:not([hidden]) [data-param="theta1"]')).toHaveAttribute('data-value', /\d/);
  await settle(page);
}

test('Copy link copies the URL of the current state, and opening it restores that state', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await open(page, 'robot=five-bar');
  const at = await handleCentre(page, 'B2');
  await drag(page, at, { x: at.x + 25, y: at.y - 15 });
  const before = await readValues(page, ['L3', 'L4', 'theta1', 'theta2', 'x', 'y']);
  await page.getByRole('button', { name: 'Copy link' }).click();
  await expect(page.locator('[data-testid="announcer"]')).toHaveText('Link copied to the clipboard.');
  const link = await page.evaluate(() => navigator.clipboard.readText());
  expect(link).toContain('robot=five-bar');
  const other = await context.newPage();
  await other.goto(link);
  await settle(other);
  const after = await readValues(other, ['L3', 'L4', 'theta1', 'theta2', 'x', 'y']);
  for (const key of Object.keys(before) as (keyof typeof before)[]) expect(after[key]).toBeCloseTo(before[key], 6);
});

test('Reset goes back to the default design, and presets load by menu and by URL', async ({ page }) => {
  await open(page, 'robot=five-bar&L1=1.3&t1=100');
  expect(await readValue(page, 'L1')).toBe(1.3);
  await page.getByRole('button', { name: 'Reset', exact: true }).click();
  await settle(page);
  expect(await readValues(page, ['b', 'L1', 'L2'])).toEqual({ b: 1, L1: 1, L2: 1.4 });
  expect(await readValue(page, 'theta1')).toBeCloseTo(120, 9);
  await page.getByRole('combobox', { name: 'Design' }).selectOption('wide-workspace');
  await settle(page);
  expect(await readValue(page, 'b')).toBe(0.2);
  await open(page, 'robot=five-bar&preset=asymmetric&L4=1.1');
  expect(await readValues(page, ['b', 'L1', 'L4'])).toEqual({ b: 1.2, L1: 0.8, L4: 1.1 });
  await open(page, 'robot=five-bar&preset=nope');
  await expect(page.locator('.app-notices')).toContainText('preset=nope');
});

test('embed=1 shows the lab alone and fits a 320×480 frame without scrolling', async ({ page }) => {
  await page.setViewportSize({ width: 320, height: 480 });
  await open(page, 'robot=five-bar&embed=1');
  await expect(page.locator('.app-header')).toBeHidden();
  await expect(page.locator('.app-tools')).toBeHidden();
  const overflow = await page.evaluate(() => ({
    x: document.documentElement.scrollWidth - window.innerWidth,
  }));
  expect(overflow.x).toBeLessThanOrEqual(0);
  const robot = await page.locator('.panel-robot').boundingBox();
  expect(robot?.width).toBeGreaterThan(250);
  expect(robot?.height).toBeGreaterThan(150);
  expect((robot?.y ?? 1000) + (robot?.height ?? 0)).toBeLessThanOrEqual(480);
});

test('lock=geometry turns the magenta handles off', async ({ page }) => {
  await open(page, 'robot=five-bar&lock=geometry');
  for (const name of ['A2', 'B1', 'B2']) await expect(page.locator(`[data-handle="${name}"]`)).toHaveAttribute('data-role', 'inactive');
  const before = await readValues(page, ['L1', 'L2']);
  const at = await handleCentre(page, 'B1');
  await drag(page, { x: at.x + 2, y: at.y + 2 }, { x: at.x - 30, y: at.y - 30 });
  expect(await readValues(page, ['L1', 'L2'])).toEqual(before);
});

test.describe('modes= fixes the mode and hides the selector', () => {
  for (const [modes, label] of [['fk', 'Forward kinematics'], ['ik', 'Inverse kinematics']] as const) {
    test(modes, async ({ page }) => {
      await open(page, `robot=five-bar&modes=${modes}&mode=${modes === 'fk' ? 'ik' : 'fk'}`);
      await expect(page.getByRole('radio', { name: label })).toBeHidden();
      await expect(page.locator('.lab:not([hidden])')).toHaveAttribute('data-mode', modes);
      await expect(page.locator('.app-notices')).toContainText('not available here');
    });
  }
});

test('panels= chooses the panels shown', async ({ page }) => {
  await open(page, 'robot=five-bar&panels=p2');
  await expect(page.locator('.panel-joint')).toBeVisible();
  await expect(page.locator('.lab:not([hidden]) .readout')).toBeHidden();
  await expect(page.locator('.lab:not([hidden]) .mode-selector')).toBeHidden();
  await open(page, 'robot=five-bar&panels=p4');
  await expect(page.locator('.panel-joint')).toBeHidden();
  await expect(page.locator('.lab:not([hidden]) .readout')).toBeVisible();
});

test('the share dialog builds the link and the iframe snippet from its controls', async ({ page }) => {
  await open(page, 'robot=five-bar');
  await page.getByRole('button', { name: 'Share' }).click();
  const dialog = page.getByRole('dialog', { name: 'Share or embed this lab' });
  await expect(dialog).toBeVisible();
  await dialog.getByLabel('Lab alone (for an iframe)').check();
  await dialog.getByLabel('Lock the geometry (no magenta handles)').check();
  await dialog.getByLabel('Modes').selectOption('ik');
  await dialog.getByLabel('p4 (values)').uncheck();
  await dialog.getByLabel('Trusted parent origins (for postMessage), comma-separated').fill('https://lms.example.edu');
  const link = await dialog.getByLabel('Link', { exact: true }).inputValue();
  const url = new URL(link);
  expect(url.searchParams.get('embed')).toBe('1');
  expect(url.searchParams.get('lock')).toBe('geometry');
  expect(url.searchParams.get('modes')).toBe('ik');
  expect(url.searchParams.get('panels')).toBe('p1,p2,p3');
  expect(url.searchParams.get('parent')).toBe('https://lms.example.edu');
  expect(url.searchParams.get('L1')).toBe('1');
  const snippet = await dialog.getByLabel('Embed code').inputValue();
  expect(snippet).toMatch(/^<iframe src="[^"]+embed=1[^"]*" title="m-PaRoLa"/);
  await dialog.getByRole('button', { name: 'Close' }).click();
  await expect(dialog).toBeHidden();
});

/** A course page on another origin (e2e/support/coursePage.ts). */
const course = new CourseServer();
test.beforeAll(async () => {
  await course.start();
});
test.afterAll(() => {
  course.stop();
});

test.describe('postMessage @once', () => {
  test('a trusted parent receives the state and can set it; the reply carries refusals', async ({ page, baseURL }) => {
    await course.open(page, `${baseURL ?? ''}?robot=five-bar&embed=1&parent=${course.origin}`);
    await expect.poll(() => page.evaluate(() => (window as unknown as { received: { type: string }[] }).received.map((m) => m.type))).toContain('ready');
    await page.evaluate(() => {
      const frame = document.getElementById('lab') as HTMLIFrameElement;
      frame.contentWindow?.postMessage({ source: 'm-parola', version: 1, type: 'set-state', state: { t1: 100, L1: -3 } }, '*');
    });
    const lab = page.frameLocator('#lab');
    await expect(lab.locator('[data-param="theta1"]')).toHaveText('100.0');
    await expect
      .poll(() =>
        page.evaluate(() => (window as unknown as { received: { type: string; notices?: string[]; query?: string }[] }).received.find((m) => m.type === 'set-state-result')?.notices?.join(' ') ?? ''),
      )
      .toContain('L1=-3');
    await expect
      .poll(() => page.evaluate(() => (window as unknown as { received: { type: string; query?: string }[] }).received.filter((m) => m.type === 'state').pop()?.query ?? ''))
      .toContain('t1=100');
  });

  test('a parent that is not listed cannot change the lab', async ({ page, baseURL }) => {
    await course.open(page, `${baseURL ?? ''}?robot=five-bar&embed=1&parent=https://someone-else.test`);
    const lab = page.frameLocator('#lab');
    await expect(lab.locator('[data-param="theta1"]')).toHaveText('120.0');
    await page.evaluate(() => {
      const frame = document.getElementById('lab') as HTMLIFrameElement;
      frame.contentWindow?.postMessage({ source: 'm-parola', version: 1, type: 'set-state', state: { t1: 100 } }, '*');
    });
    await page.waitForTimeout(500);
    await expect(lab.locator('[data-param="theta1"]')).toHaveText('120.0');
    expect(await page.evaluate(() => (window as unknown as { received: unknown[] }).received)).toEqual([]);
  });

  test('the lab works in a sandboxed iframe without storage', async ({ page, baseURL }) => {
    await course.open(page, `${baseURL ?? ''}?robot=five-bar&embed=1`, 'sandbox="allow-scripts"');
    const lab = page.frameLocator('#lab');
    await expect(lab.locator('[data-param="theta1"]')).toHaveText('120.0');
  });
});

test('lang=es shows the Spanish catalogue with Spanish number formatting, and the switcher changes language keeping the state', async ({ page }) => {
  await open(page, 'robot=five-bar&lang=es&L2=1.25');
  await expect(page.getByRole('radio', { name: 'Cinemática directa' })).toBeVisible();
  await expect(page.locator('[data-param="L2"]')).toHaveText('1,250');
  await expect(page.locator('html')).toHaveAttribute('lang', 'es');
  await page.getByRole('combobox', { name: 'Idioma' }).selectOption('en');
  await expect(page.getByRole('radio', { name: 'Forward kinematics' })).toBeVisible();
  await expect(page.locator('[data-param="L2"]')).toHaveText('1.250');
});
