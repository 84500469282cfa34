// A copied link restores what was on screen (issue 10 §2): the chosen 3RRR root (its number, φ with its imaginary part) and every root's number.
import { expect, test, type Page } from '@playwright/test';
import { settle } from './support/gestures';
import { watchConsole } from './support/lab';

const lab = '.lab:not([hidden])';
const PARAMS = ['theta1', 'theta2', 'theta3', 'x', 'y', 'phi'] as const;

/** What the page shows of the forward solution: the "Solution" line, its root number, every root's name, the readout. */
type Screen = { line: string; root: string; real: string; names: string[]; values: (string | null)[] };

async function screen(page: Page): Promise<Screen> {
  const branch = page.locator(`${lab} .branch-line`);
  const names = await page
    .locator(`${lab} .panel-complex [data-handle^="root"]`)
    .evaluateAll((els) => els.map((e) => `${e.getAttribute('data-handle') ?? ''} ${e.getAttribute('aria-label') ?? ''}`).sort());
  const values: (string | null)[] = [];
  for (const p of PARAMS) values.push(await page.locator(`${lab} [data-param="${p}"]`).getAttribute('data-value'));
  return {
    line: (await branch.textContent()) ?? '',
    root: (await branch.getAttribute('data-root')) ?? '',
    real: (await branch.getAttribute('data-root-real')) ?? '',
    names,
    values,
  };
}

/** Readout values agree to the link's precision (numbers are written to ~1e-10 relative). */
function expectSameValues(a: (string | null)[], b: (string | null)[]): void {
  expect(b.map((v) => v === null)).toEqual(a.map((v) => v === null));
  a.forEach((v, i) => {
    const w = b[i];
    if (v === null || w === null || w === undefined) return;
    expect(Math.abs(Number(v) - Number(w)), `${PARAMS[i] ?? ''}: ${v} vs ${w}`).toBeLessThan(1e-7 * Math.max(1, Math.abs(Number(v))));
  });
}

/** Shows root `k` the way a keyboard user taps it: focus its handle in p2 and press Enter. */
async function chooseRoot(page: Page, k: number): Promise<void> {
  await page.locator(`${lab} [data-handle="root${String(k)}"]`).focus();
  await page.keyboard.press('Enter');
  await settle(page);
  await expect(page.locator(`${lab} .branch-line`)).toHaveAttribute('data-root', String(k));
}

/** The URL once it has caught up with the state (it is written 200 ms after a change): the same over 400 ms. */
async function linkOf(page: Page): Promise<string> {
  await expect
    .poll(async () => {
      const first = page.url();
      await page.waitForTimeout(400);
      return first === page.url() && first.includes('t1=');
    })
    .toBe(true);
  return page.url();
}

/** Opens `url` in a new page of the same browser and returns what it shows (no console errors, no notice). */
async function reopen(page: Page, url: string): Promise<Screen> {
  const other = await page.context().newPage();
  const errors = watchConsole(other);
  await other.goto(url);
  await expect(other.locator(`${lab} [data-param="theta1"]`)).toHaveAttribute('data-value', /\d/);
  await settle(other);
  const shown = await screen(other);
  await expect(other.locator('.app-notices')).toBeHidden();
  expect(errors, 'console errors in the reopened page').toEqual([]);
  await other.close();
  return shown;
}

function expectSameScreen(before: Screen, after: Screen): void {
  expect(after.line).toBe(before.line);
  expect(after.root).toBe(before.root);
  expect(after.real).toBe(before.real);
  expect(after.names).toEqual(before.names);
  expectSameValues(before.values, after.values);
}

for (const start of ['?robot=3rrr', '?robot=3rrr&preset=six-real']) {
  test.describe(`a copied link of ${start} brings back the root on screen @once`, () => {
    for (const k of [1, 2, 3, 4, 5, 6]) {
      test(`root ${String(k)}`, async ({ page }) => {
        const errors = watchConsole(page);
        await page.goto(`./${start}`);
        await expect(page.locator(`${lab} [data-param="theta1"]`)).toHaveAttribute('data-value', /\d/);
        await chooseRoot(page, k);
        const before = await screen(page);
        expect(before.line).toContain(`Solution: root ${String(k)} of 6`);
        const url = await linkOf(page);
        expectSameScreen(before, await reopen(page, url));
        expect(errors, 'console errors').toEqual([]);
      });
    }
  });
}

test('a complex root reached by turning a crank across a singularity comes back with its number, and so do the others', async ({ page }) => {
  const errors = watchConsole(page);
  await page.goto('./?robot=3rrr');
  await expect(page.locator(`${lab} [data-param="theta1"]`)).toHaveAttribute('data-value', /\d/);
  const branch = page.locator(`${lab} .branch-line`);
  await page.getByRole('button', { name: 'θ1', exact: true }).focus();
  let steps = 0;
  while ((await branch.getAttribute('data-root-real')) === 'true' && steps < 150) {
    await page.keyboard.press('ArrowRight');
    steps++;
  }
  // A few steps more, so the pair has separated well past the singularity.
  for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowRight');
  await settle(page);
  const before = await screen(page);
  expect(before.real).toBe('false');
  // This root did meet another one at a singularity, and the notice says so.
  await expect(page.locator(`${lab} .notice`)).toContainText('met another one at a singularity');
  const url = await linkOf(page);
  expectSameScreen(before, await reopen(page, url));
  expect(errors, 'console errors').toEqual([]);
});

test.describe('the complex-root notice says only what is true (issue 10 §8)', () => {
  test('a complex root simply tapped is complex; it met nothing', async ({ page }) => {
    await page.goto('./?robot=3rrr');
    await expect(page.locator(`${lab} [data-param="theta1"]`)).toHaveAttribute('data-value', /\d/);
    const complex = page.locator(`${lab} .panel-complex [data-handle^="root"][aria-label$="complex"]`).first();
    const k = Number((await complex.getAttribute('data-handle'))?.replace('root', ''));
    await chooseRoot(page, k);
    const notice = page.locator(`${lab} .notice`);
    await expect(notice).toContainText('this root is not a real assembly');
    await expect(notice).not.toContainText('singularity');
  });

  test('angles with no real root loaded from a link say that no real assembly exists', async ({ page }) => {
    await page.goto('./?robot=3rrr&mode=fk&t1=180&t2=0&t3=-90');
    await expect(page.locator(`${lab} .branch-line`)).toHaveAttribute('data-root-real', 'false');
    const notice = page.locator(`${lab} .notice`);
    await expect(notice).toContainText('No real assembly for these angles');
    await expect(notice).not.toContainText('singularity');
  });
});
