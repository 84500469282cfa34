// Issue 10 §7: a way back — undo and redo per gesture, presets and Reset keep the mode, Back and Forward between discrete states, none in embed mode.
import { expect, test, type Page } from '@playwright/test';
import { drag, settle } from './support/gestures';
import { handleCentre, readValue, watchConsole } from './support/lab';

const undo = (page: Page) => page.getByRole('button', { name: 'Undo', exact: true });
const redo = (page: Page) => page.getByRole('button', { name: 'Redo', exact: true });
const mode = (page: Page) => page.locator('.lab:not([hidden])').getAttribute('data-mode');

test('a drag is one undo step; undo and redo restore the angles exactly, by button and by keyboard', async ({ page }) => {
  const errors = watchConsole(page);
  await page.goto('./?robot=five-bar');
  await expect(undo(page)).toBeDisabled();
  const before = await readValue(page, 'theta1');
  const at = await handleCentre(page, 'θ1');
  await drag(page, at, { x: at.x + 40, y: at.y + 30 }, 12);
  const after = await readValue(page, 'theta1');
  expect(after).not.toBe(before);
  await expect(undo(page)).toBeEnabled();
  await undo(page).click();
  await settle(page);
  expect(await readValue(page, 'theta1')).toBe(before);
  await expect(undo(page)).toBeDisabled();
  await redo(page).click();
  await settle(page);
  expect(await readValue(page, 'theta1')).toBe(after);
  await page.locator('body').press('ControlOrMeta+z');
  await settle(page);
  expect(await readValue(page, 'theta1')).toBe(before);
  await page.locator('body').press('ControlOrMeta+Shift+z');
  await settle(page);
  expect(await readValue(page, 'theta1')).toBe(after);
  expect(errors).toEqual([]);
});

test('Ctrl+Z with the mode radio focused undoes the switch (a radio has no typed text to undo) @once', async ({ page }) => {
  await page.goto('./?robot=3rpr');
  await page.getByLabel('Inverse kinematics').check();
  expect(await mode(page)).toBe('ik');
  await expect(page.getByLabel('Inverse kinematics')).toBeFocused();
  await page.getByLabel('Inverse kinematics').press('ControlOrMeta+z');
  await settle(page);
  expect(await mode(page)).toBe('fk');
  await page.getByLabel('Forward kinematics').press('ControlOrMeta+Shift+z');
  await settle(page);
  expect(await mode(page)).toBe('ik');
});

test('panning is not an undo step', async ({ page }) => {
  await page.goto('./?robot=five-bar');
  const panel = page.locator('.lab:not([hidden]) .panel-robot');
  const box = await panel.boundingBox();
  if (!box) throw new Error('no panel');
  // An empty corner of p1: a drag there pans.
  await drag(page, { x: box.x + box.width - 30, y: box.y + box.height - 30 }, { x: box.x + box.width - 90, y: box.y + box.height - 60 });
  await expect(undo(page)).toBeDisabled();
});

test('a preset and Reset keep inverse mode; Back and Forward move between them; undo takes the preset back', async ({ page }) => {
  await page.goto('./?robot=five-bar');
  await page.getByRole('radio', { name: 'Inverse kinematics' }).check();
  await settle(page);
  await page.waitForFunction(() => window.location.search.includes('mode=ik'));
  const b0 = await readValue(page, 'b');
  await page.getByRole('combobox', { name: 'Design' }).selectOption('wide-workspace');
  await settle(page);
  expect(await mode(page)).toBe('ik');
  const b1 = await readValue(page, 'b');
  expect(b1).not.toBe(b0);
  await page.waitForFunction((b) => new URLSearchParams(window.location.search).get('b') !== b, String(b0));
  await page.goBack();
  await settle(page);
  expect(await readValue(page, 'b')).toBeCloseTo(b0, 9);
  expect(await mode(page)).toBe('ik');
  await page.goForward();
  await settle(page);
  expect(await readValue(page, 'b')).toBeCloseTo(b1, 9);
  await page.getByRole('button', { name: 'Reset', exact: true }).click();
  await settle(page);
  expect(await mode(page)).toBe('ik');
  expect(await readValue(page, 'b')).toBeCloseTo(b0, 9);
  await undo(page).click();
  await settle(page);
  expect(await readValue(page, 'b')).toBeCloseTo(b1, 9);
});

test('with embed=1 a mode switch adds no browser history entry', async ({ page }) => {
  await page.goto('./?robot=five-bar&embed=1');
  const length = await page.evaluate(() => window.history.length);
  await page.getByRole('radio', { name: 'Inverse kinematics' }).check();
  await page.waitForFunction(() => window.location.search.includes('mode=ik'));
  await page.getByRole('radio', { name: 'Forward kinematics' }).check();
  await page.waitForFunction(() => window.location.search.includes('mode=fk'));
  expect(await page.evaluate(() => window.history.length)).toBe(length);
});
