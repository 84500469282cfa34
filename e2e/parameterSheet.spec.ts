// The parameter sheet in a real browser: mathjs loads only when it opens; good expressions apply, bad and impossible ones change nothing.
import { expect, test } from '@playwright/test';
import { settle } from './support/gestures';
import { readValue, readValues, watchConsole } from './support/lab';

let errors: string[] = [];
test.beforeEach(async ({ page }) => {
  errors = watchConsole(page);
  await page.goto('./?robot=five-bar');
  await expect(page.locator('[data-param="theta1"]').first()).toHaveAttribute('data-value', /\d/);
});
test.afterEach(() => {
  expect(errors, 'console errors').toEqual([]);
});

async function typeValue(page: import('@playwright/test').Page, key: string, text: string): Promise<string> {
  const input = page.locator(`.parameter-sheet input[data-param="${key}"]`);
  await input.fill(text);
  await input.press('Enter');
  const message = page.locator(`#sheet-${key}-message`);
  await expect(message).not.toBeEmpty();
  await settle(page);
  return (await message.textContent()) ?? '';
}

test('mathjs is not part of the first load and arrives when the sheet first opens', async ({ page }) => {
  const scripts: string[] = [];
  page.on('request', (r) => {
    if (r.resourceType() === 'script') scripts.push(r.url());
  });
  await page.reload();
  await settle(page);
  expect(scripts.some((u) => u.includes('lazy/expression-'))).toBe(false);
  await page.getByRole('button', { name: 'Values' }).click();
  await expect(page.getByRole('region', { name: 'Exact values' })).toBeVisible();
  await expect.poll(() => scripts.some((u) => u.includes('lazy/expression-'))).toBe(true);
});

test('typed numbers and expressions apply one at a time', async ({ page }) => {
  await page.getByRole('button', { name: 'Values' }).click();
  expect(await typeValue(page, 'L1', 'sqrt(2)/2 + 0.3')).toContain('L1 set to');
  expect(await readValue(page, 'L1')).toBeCloseTo(Math.SQRT2 / 2 + 0.3, 12);
  expect(await typeValue(page, 't1', 'pi/2')).toContain('set to');
  expect(await readValue(page, 'theta1')).toBeCloseTo(90, 9);
  expect(await typeValue(page, 't2', '30 deg')).toContain('set to');
  expect(await readValue(page, 'theta2')).toBeCloseTo(30, 9);
  expect(await typeValue(page, 'b', '1.2')).toContain('set to');
  expect(await readValue(page, 'b')).toBe(1.2);
});

test('bad and impossible values show an inline message and change nothing', async ({ page }) => {
  await page.getByRole('button', { name: 'Values' }).click();
  const before = await readValues(page, ['b', 'L1', 'L2', 'L3', 'L4', 'theta1', 'theta2', 'x', 'y']);
  expect(await typeValue(page, 'L1', 'sqrt(-1)')).toContain('complex');
  expect(await typeValue(page, 'L2', '1.2.3')).toContain('not an expression');
  expect(await typeValue(page, 'L3', '-1')).toContain('Nothing changed');
  // B1P = 0.1 cannot reach from B1 to within 1.4 of B2 (they are 2 apart): the loop cannot close.
  expect(await typeValue(page, 'L2', '0.1')).toContain('Impossible');
  expect(await typeValue(page, 't1', '1e7 deg')).toContain('outside');
  await expect(page.locator('.parameter-sheet input[data-param="L2"]')).toHaveAttribute('aria-invalid', 'true');
  expect(await readValues(page, ['b', 'L1', 'L2', 'L3', 'L4', 'theta1', 'theta2', 'x', 'y'])).toEqual(before);
});

test('an impossible value is undone exactly, not through the rounded URL (near the workspace boundary)', async ({ page }) => {
  await page.getByRole('radio', { name: 'Inverse kinematics' }).check();
  await page.getByRole('button', { name: 'Values' }).click();
  expect(await typeValue(page, 'x', '2.4*cos(1.2)')).toContain('set to');
  expect(await typeValue(page, 'y', '2.4*sin(1.2)')).toContain('set to');
  const keys = ['b', 'L1', 'L2', 'L3', 'L4', 'theta1', 'theta2', 'x', 'y'] as const;
  const before = await readValues(page, keys);
  expect(await typeValue(page, 'L1', '0.05')).toContain('Impossible');
  expect(await readValues(page, keys)).toEqual(before);
});

test('in inverse mode the sheet sets the gripper position; the sheet leaves the robot visible on a phone', async ({ page }) => {
  await page.getByRole('radio', { name: 'Inverse kinematics' }).check();
  await page.getByRole('button', { name: 'Values' }).click();
  expect(await typeValue(page, 'x', '0.4')).toContain('set to');
  expect(await typeValue(page, 'y', '3/2')).toContain('set to');
  expect(await readValues(page, ['x', 'y'])).toEqual({ x: 0.4, y: 1.5 });
  const sheet = await page.locator('.parameter-sheet').boundingBox();
  const robot = await page.locator('.panel-robot').boundingBox();
  if (!sheet || !robot) throw new Error('missing boxes');
  // At least half of the robot panel stays uncovered.
  const covered = Math.max(0, robot.y + robot.height - sheet.y) * (sheet.x < robot.x + robot.width ? 1 : 0);
  expect(covered).toBeLessThan(robot.height / 2);
  await page.keyboard.press('Escape');
  await expect(page.locator('.parameter-sheet')).toBeHidden();
});

test('3-RPR: a stroke that would leave legs out is refused naming those legs; a typed ρ keeps the shown root and every number', async ({ page }) => {
  await page.goto('./?robot=3rpr');
  const lab = '.lab:not([hidden])';
  await expect(page.locator(`${lab} .branch-line`)).toHaveAttribute('data-root', '4');
  await page.getByRole('button', { name: 'Values' }).click();
  const keys = ['rmin', 'rmax', 'rho1', 'rho2', 'rho3', 'x', 'y', 'phi'] as const;
  const before = await readValues(page, keys);
  // The default's ρ2 = 0.978 and ρ3 = 0.760 are below a stroke from 1.
  const refused = await typeValue(page, 'rmin', '1');
  expect(refused).toContain('Impossible');
  expect(refused).toContain('Past the stroke 1.00…2.00: Legs 2 and 3.');
  expect(await readValues(page, keys)).toEqual(before);
  // ρ1 typed past the meeting of two real roots (1.513 → 1.6): root 4 is still shown, as a drag there shows it.
  const link = (): URLSearchParams => new URL(page.url()).searchParams;
  expect(await typeValue(page, 'r1', '1.6')).toContain('set to');
  await expect(page.locator(`${lab} .branch-line`)).toHaveAttribute('data-root', '4');
  await expect(page.locator(`${lab} .branch-line`)).toHaveAttribute('data-real-count', '2');
  expect(await readValue(page, 'phi')).toBeCloseTo(70.2, 1);
  await expect.poll(() => link().get('r1')).toBe('1.6');
});
