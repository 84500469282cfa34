// Robots load when opened (issue 21 §3): the first load holds the five-bar only; the 3RRR is a lazy part that a link shows with no flash of the five-bar, a switch loads without a reload (undo across it still works), and a part that cannot load leaves the lab on screen with a notice.
import { expect, test, type Page } from '@playwright/test';
import { drag } from './support/gestures';
import { handleCentre, readValue, watchConsole } from './support/lab';

const PART = /\/lazy\/threeRRR-[0-9a-f]+\.js$/;
const shown = '.lab:not([hidden])';

/** Records, from the first script on, every lab element the page ever adds (its class), in order. */
async function recordLabs(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const seen: string[] = [];
    (window as unknown as { __labsSeen: string[] }).__labsSeen = seen;
    new MutationObserver((records) => {
      for (const r of records) {
        for (const node of r.addedNodes) {
          if (node instanceof HTMLElement) for (const lab of [node, ...node.querySelectorAll('.lab')]) if (lab.classList.contains('lab')) seen.push(lab.className);
        }
      }
    }).observe(document, { childList: true, subtree: true });
  });
}

const labsSeen = (page: Page): Promise<string[]> => page.evaluate(() => (window as unknown as { __labsSeen: string[] }).__labsSeen);

let errors: string[] = [];
test.beforeEach(({ page }) => {
  errors = watchConsole(page);
});

test('a link to the 3RRR shows its lab without ever building the five-bar', async ({ page }) => {
  await recordLabs(page);
  const parts: string[] = [];
  page.on('request', (r) => {
    if (PART.test(r.url())) parts.push(r.url());
  });
  await page.goto('./?robot=3rrr&t1=40');
  await expect(page.locator(`${shown}.lab-3rrr`)).toBeVisible();
  await expect(page.locator('[data-param="theta1"]')).toHaveAttribute('data-value', /\d/);
  expect(await readValue(page, 'theta1')).toBeCloseTo(40, 9);
  expect(await labsSeen(page)).toEqual([expect.stringContaining('lab-3rrr')]);
  expect(parts).toHaveLength(1);
  // The 3RRR's own words and styles came with its part: the φ plane's tab and p2's switch are there, styled.
  await expect(page.getByRole('button', { name: 'Slice θ1θ2' })).toBeVisible();
  expect(await page.locator('.p2-switch').evaluate((b) => getComputedStyle(b).position)).toBe('absolute');
  expect(errors).toEqual([]);
});

test('the five-bar loads no 3RRR code; a switch loads it once, without a reload, and undo goes back across the switch @once', async ({ page }) => {
  const parts: string[] = [];
  page.on('request', (r) => {
    if (PART.test(r.url())) parts.push(r.url());
  });
  await page.goto('./?robot=five-bar');
  await expect(page.locator('[data-param="theta1"]')).toHaveAttribute('data-value', /\d/);
  const at = await handleCentre(page, 'θ1');
  await drag(page, at, { x: at.x - 30, y: at.y + 20 });
  const dragged = await readValue(page, 'theta1');
  expect(parts).toEqual([]);
  // No reload: a value set on the window stays.
  await page.evaluate(() => {
    (window as unknown as { __samePage: boolean }).__samePage = true;
  });

  await page.getByRole('radio', { name: '3RRR' }).check();
  await expect(page.locator(`${shown}.lab-3rrr`)).toBeVisible();
  await expect.poll(() => new URL(page.url()).searchParams.get('robot')).toBe('3rrr');
  expect(parts).toHaveLength(1);
  expect(await page.evaluate(() => (window as unknown as { __samePage?: boolean }).__samePage)).toBe(true);

  // Undo returns to the five-bar as it was after the drag, redo to the 3RRR; the part is not loaded again.
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.locator(`${shown}.lab-five-bar`)).toBeVisible();
  expect(await readValue(page, 'theta1')).toBeCloseTo(dragged, 9);
  await page.getByRole('button', { name: 'Redo' }).click();
  await expect(page.locator(`${shown}.lab-3rrr`)).toBeVisible();
  await page.getByRole('radio', { name: 'Five-bar' }).check();
  await page.getByRole('radio', { name: '3RRR' }).check();
  await expect(page.locator(`${shown}.lab-3rrr`)).toBeVisible();
  expect(parts).toHaveLength(1);
  expect(errors).toEqual([]);
});

test('the 3RRR and the 3-RPR side by side: each loads its own part once, their shared p2 styles come in once, and undo goes back across the switch @once', async ({ page }) => {
  const parts: string[] = [];
  page.on('request', (r) => {
    const m = /\/lazy\/(threeRRR|threeRPR)-[0-9a-f]+\.js$/.exec(r.url());
    if (m?.[1]) parts.push(m[1]);
  });
  await page.goto('./?robot=3rrr');
  await expect(page.locator(`${shown}.lab-3rrr`)).toBeVisible();
  const t1 = await readValue(page, 'theta1');
  await page.getByRole('radio', { name: '3-RPR' }).check();
  await expect(page.locator(`${shown}.lab-3rpr`)).toBeVisible();
  await expect.poll(() => new URL(page.url()).searchParams.get('robot')).toBe('3rpr');
  await expect(page.locator('[data-param="rho1"]').first()).toHaveAttribute('data-value', /\d/);
  // Its p2: the complex φ plane with six root discs, and its own switch to the slice, styled by the shared sheet.
  await expect(page.locator(`${shown} .handle-root`)).toHaveCount(6);
  await expect(page.getByRole('button', { name: 'Slice ρ1ρ2' })).toBeVisible();
  expect(await page.locator(`${shown} .p2-switch`).evaluate((b) => getComputedStyle(b).position)).toBe('absolute');
  expect(await page.locator('style[data-sheet="legsTriangle"]').count()).toBe(1);
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.locator(`${shown}.lab-3rrr`)).toBeVisible();
  expect(await readValue(page, 'theta1')).toBeCloseTo(t1, 9);
  await page.getByRole('button', { name: 'Redo' }).click();
  await expect(page.locator(`${shown}.lab-3rpr`)).toBeVisible();
  expect(parts.sort()).toEqual(['threeRPR', 'threeRRR']);
  expect(errors).toEqual([]);
});

test('where the 3RRR part cannot load, the lab on screen stays and a notice says why @once', async ({ page, context }) => {
  // As offline before a first visit cached the part (the service worker would fail to install on it too).
  await context.route(PART, (route) => route.abort());
  await page.goto('./?robot=five-bar');
  await expect(page.locator('[data-param="theta1"]')).toHaveAttribute('data-value', /\d/);
  const before = await readValue(page, 'theta1');
  // click, not check: the radio goes back to the five-bar once the load fails.
  await page.getByRole('radio', { name: '3RRR' }).click();
  const notices = page.locator('.app-notices');
  await expect(notices).toContainText('robot=3rrr could not be loaded');
  await expect(page.locator(`${shown}.lab-five-bar`)).toBeVisible();
  await expect(page.getByRole('radio', { name: 'Five-bar' })).toBeChecked();
  expect(await readValue(page, 'theta1')).toBe(before);

  // A link to it: the five-bar with the same notice (and the link's other keys, which are not the five-bar's, named).
  await page.goto('./?robot=3rrr&t3=10');
  await expect(page.locator(`${shown}.lab-five-bar`)).toBeVisible();
  await expect(notices).toContainText('robot=3rrr could not be loaded');
  await expect(notices).toContainText('t3 is not a key of robot=five-bar');
  // The failed script loads leave network errors in the console, nothing else.
  expect(errors.filter((e) => !e.includes('Failed to load resource'))).toEqual([]);
});
