// Five-bar lab driven by real pointer input (mouse on desktop, CDP touch on phone and tablet): every handle, URL state, keyboard, robustness.
import { expect, test, type Page } from '@playwright/test';
import { fiveBarForward, fiveBarInverse, type FiveBarGeometry } from '../src/core';
import { drag, insideAny, pinch, settle, tap, usesTouch } from './support/gestures';
import { angleGap, deg, expectStillTheLab, FUZZ_ACTIONS, fuzzSeed, handleCentre, labDocument, rad, readoutTexts, readValue, readValues, watchConsole } from './support/lab';

const GEOMETRY_KEYS = ['b', 'L1', 'L2', 'L3', 'L4'] as const;

async function geometry(page: Page): Promise<FiveBarGeometry> {
  return readValues(page, GEOMETRY_KEYS);
}

async function setMode(page: Page, mode: 'Forward kinematics' | 'Inverse kinematics'): Promise<void> {
  await page.getByRole('radio', { name: mode }).check();
  await settle(page);
}

/** The lab's P equals one of the forward solutions of its own readout (to the readout's exactness). */
async function expectPOnForward(page: Page): Promise<void> {
  const g = await geometry(page);
  const { theta1, theta2, x, y } = await readValues(page, ['theta1', 'theta2', 'x', 'y']);
  const solutions = fiveBarForward(g, rad(theta1), rad(theta2));
  expect(solutions.length).toBe(2);
  const gap = Math.min(...solutions.map((p) => Math.hypot(p.x - x, p.y - y)));
  expect(gap).toBeLessThan(1e-9);
}

let errors: string[] = [];
test.beforeEach(async ({ page }) => {
  errors = watchConsole(page);
  await page.goto('./?robot=five-bar');
  await expect(page.locator('[data-param="theta1"]')).toHaveAttribute('data-value', /\d/);
});
test.afterEach(() => {
  expect(errors, 'console errors').toEqual([]);
});

test('dragging the θ1 handle in forward mode turns the crank and P follows fiveBarForward', async ({ page }) => {
  const before = await readValue(page, 'theta1');
  const at = await handleCentre(page, 'θ1');
  await drag(page, at, { x: at.x - 40, y: at.y + 30 });
  const after = await readValue(page, 'theta1');
  expect(angleGap(after, before)).toBeGreaterThan(5);
  expect(await readValue(page, 'theta2')).toBeCloseTo(60, 9);
  await expectPOnForward(page);
});

test('dragging the point in the θ1θ2 plane changes both angles', async ({ page }) => {
  const before = await readValues(page, ['theta1', 'theta2']);
  const at = await handleCentre(page, 'θ1θ2');
  await drag(page, at, { x: at.x - 25, y: at.y + 20 });
  const after = await readValues(page, ['theta1', 'theta2']);
  expect(after.theta1).toBeLessThan(before.theta1 - 3);
  expect(after.theta2).toBeLessThan(before.theta2 - 3);
  await expectPOnForward(page);
});

test('tapping P in forward mode flips the assembly mode to the other forward solution', async ({ page }) => {
  const line = page.locator('.lab:not([hidden]) .branch-line');
  await expect(line).toHaveAttribute('data-assembly-mode', '+');
  const before = await readValues(page, ['x', 'y']);
  await tap(page, await handleCentre(page, 'P'));
  await expect(line).toHaveAttribute('data-assembly-mode', '-');
  const after = await readValues(page, ['x', 'y']);
  expect(Math.hypot(after.x - before.x, after.y - before.y)).toBeGreaterThan(0.5);
  await expectPOnForward(page);
});

test('in inverse mode dragging P moves it and the angles match fiveBarInverse for the chosen working modes', async ({ page }) => {
  await setMode(page, 'Inverse kinematics');
  const before = await readValues(page, ['x', 'y']);
  const at = await handleCentre(page, 'P');
  await drag(page, at, { x: at.x + 30, y: at.y + 25 });
  const after = await readValues(page, ['x', 'y', 'theta1', 'theta2']);
  expect(after.x).toBeGreaterThan(before.x + 0.05);
  expect(after.y).toBeLessThan(before.y - 0.05);
  const wm = await page.locator('.lab:not([hidden]) .branch-line').getAttribute('data-working-modes');
  const index = ['++', '+-', '-+', '--'].indexOf(wm ?? '');
  expect(index).toBeGreaterThanOrEqual(0);
  const solutions = fiveBarInverse(await geometry(page), { x: after.x, y: after.y });
  const expected = solutions[index];
  expect(expected).toBeDefined();
  if (!expected) return;
  expect(angleGap(after.theta1, deg(expected[0]))).toBeLessThan(1e-7);
  expect(angleGap(after.theta2, deg(expected[1]))).toBeLessThan(1e-7);
});

test.describe('tapping a chain handle in inverse mode flips that chain only', () => {
  for (const [handle, flipped, kept] of [['θ1', 'theta1', 'theta2'], ['θ2', 'theta2', 'theta1']] as const) {
    test(handle, async ({ page }) => {
      await setMode(page, 'Inverse kinematics');
      const line = page.locator('.lab:not([hidden]) .branch-line');
      const wmBefore = (await line.getAttribute('data-working-modes')) ?? '';
      const before = await readValues(page, ['theta1', 'theta2', 'x', 'y']);
      await tap(page, await handleCentre(page, handle));
      const wmAfter = (await line.getAttribute('data-working-modes')) ?? '';
      const chain = handle === 'θ1' ? 0 : 1;
      expect(wmAfter[chain]).not.toBe(wmBefore[chain]);
      expect(wmAfter[1 - chain]).toBe(wmBefore[1 - chain]);
      const after = await readValues(page, ['theta1', 'theta2', 'x', 'y']);
      expect(angleGap(after[flipped], before[flipped])).toBeGreaterThan(1);
      expect(after[kept]).toBeCloseTo(before[kept], 9);
      expect(after.x).toBeCloseTo(before.x, 12);
      expect(after.y).toBeCloseTo(before.y, 12);
    });
  }
});

test('dragging B1 stretches L1 and L2 and leaves P where it was', async ({ page }) => {
  const before = await readValues(page, ['L1', 'L2', 'L3', 'L4', 'b', 'x', 'y']);
  const at = await handleCentre(page, 'B1');
  await drag(page, at, { x: at.x - 30, y: at.y - 20 });
  const after = await readValues(page, ['L1', 'L2', 'L3', 'L4', 'b', 'x', 'y']);
  expect(Math.abs(after.L1 - before.L1)).toBeGreaterThan(0.02);
  expect(Math.abs(after.L2 - before.L2)).toBeGreaterThan(0.02);
  expect(after.L3).toBe(before.L3);
  expect(after.L4).toBe(before.L4);
  expect(after.b).toBe(before.b);
  expect(after.x).toBeCloseTo(before.x, 9);
  expect(after.y).toBeCloseTo(before.y, 9);
  await expectPOnForward(page);
});

test('dragging A2 keeps it on the x axis and changes b and L4', async ({ page }) => {
  const before = await readValues(page, ['b', 'L4', 'x', 'y']);
  const at = await handleCentre(page, 'A2');
  await drag(page, at, { x: at.x + 30, y: at.y - 25 });
  const after = await readValues(page, ['b', 'L4', 'x', 'y']);
  expect(after.b).toBeGreaterThan(before.b + 0.05);
  expect(after.L4).not.toBeCloseTo(before.L4, 3);
  expect(after.x).toBeCloseTo(before.x, 9);
  expect(after.y).toBeCloseTo(before.y, 9);
  await expectPOnForward(page);
});

test('a URL restores the whole state, and the URL follows changes', async ({ page }) => {
  await page.goto('./?robot=five-bar&mode=ik&b=0.8&L1=1.1&L2=1.3&L3=1.2&L4=0.9&x=0.3&y=1.5&wm=+-');
  await settle(page);
  const v = await readValues(page, ['b', 'L1', 'L2', 'L3', 'L4', 'x', 'y', 'theta1', 'theta2']);
  expect(v).toMatchObject({ b: 0.8, L1: 1.1, L2: 1.3, L3: 1.2, L4: 0.9, x: 0.3, y: 1.5 });
  await expect(page.getByRole('radio', { name: 'Inverse kinematics' })).toBeChecked();
  await expect(page.locator('.lab:not([hidden]) .branch-line')).toHaveAttribute('data-working-modes', '+-');
  const expected = fiveBarInverse({ b: 0.8, L1: 1.1, L2: 1.3, L3: 1.2, L4: 0.9 }, { x: 0.3, y: 1.5 })[1];
  expect(expected).toBeDefined();
  if (expected) expect(angleGap(v.theta1, deg(expected[0]))).toBeLessThan(1e-9);
  // Changes are written back to the URL, and reloading restores them.
  const at = await handleCentre(page, 'P');
  await drag(page, at, { x: at.x + 20, y: at.y });
  const moved = await readValues(page, ['x', 'y']);
  await expect.poll(() => Math.abs(Number(new URL(page.url()).searchParams.get('x')) - moved.x)).toBeLessThan(1e-6);
  await page.reload();
  await settle(page);
  const restored = await readValues(page, ['x', 'y']);
  expect(restored.x).toBeCloseTo(moved.x, 6);
  expect(restored.y).toBeCloseTo(moved.y, 6);
});

test('invalid URL values and unknown keys are named in a notice and the rest still applies', async ({ page }) => {
  await page.goto('./?robot=five-bar&L1=-2&L2=1.5&t1=abc&mode=fk&asm=x&L3=1e9&foo=1&L2=9');
  await settle(page);
  const notices = page.locator('.app-notices');
  await expect(notices).toBeVisible();
  await expect(notices).toContainText('L1=-2');
  await expect(notices).toContainText('t1=abc');
  await expect(notices).toContainText('foo is not a key of robot=five-bar');
  await expect(notices).toContainText('L2 is given 2 times; the first (1.5) was used');
  expect(await readValue(page, 'L2')).toBe(1.5);
  expect(await readValue(page, 'L1')).toBe(1);
});

test('a link to a broken robot restores it broken, as the lab wrote it', async ({ page }) => {
  await page.goto('./?robot=five-bar&mode=ik&x=40&y=40');
  await settle(page);
  await expect(page.locator('.app-notices')).toBeHidden();
  await expect(page.locator('.lab:not([hidden]) .notice')).toContainText('Outside the workspace');
  expect(await readValue(page, 'x')).toBe(40);
  // The URL the lab writes for it loads back the same, without a notice.
  await expect.poll(() => new URL(page.url()).searchParams.get('x')).toBe('40');
  await page.reload();
  await settle(page);
  await expect(page.locator('.app-notices')).toBeHidden();
  expect(await readValue(page, 'x')).toBe(40);
});

test('keyboard: arrow keys move a drag handle (Shift for fine steps), Enter and Space toggle a tap handle', async ({ page }) => {
  const theta1 = page.getByRole('button', { name: 'θ1', exact: true });
  await theta1.focus();
  await page.keyboard.press('ArrowRight');
  await settle(page);
  expect(await readValue(page, 'theta1')).toBeCloseTo(121, 9);
  await page.keyboard.press('Shift+ArrowLeft');
  await settle(page);
  expect(await readValue(page, 'theta1')).toBeCloseTo(120.9, 9);
  const line = page.locator('.lab:not([hidden]) .branch-line');
  await page.getByRole('button', { name: 'P', exact: true }).focus();
  await page.keyboard.press('Enter');
  await expect(line).toHaveAttribute('data-assembly-mode', '-');
  await page.keyboard.press(' ');
  await expect(line).toHaveAttribute('data-assembly-mode', '+');
  await setMode(page, 'Inverse kinematics');
  await page.getByRole('button', { name: 'P', exact: true }).focus();
  const x = await readValue(page, 'x');
  await page.keyboard.press('ArrowRight');
  await settle(page);
  expect(await readValue(page, 'x')).toBeCloseTo(x + 0.02, 9);
});

test('outside the reachable set the robot is drawn broken with a plain-language notice, never NaN', async ({ page }) => {
  await setMode(page, 'Inverse kinematics');
  const at = await handleCentre(page, 'P');
  const robot = await page.locator('.panel-robot').boundingBox();
  if (!robot) throw new Error('no robot panel');
  await drag(page, at, { x: at.x, y: robot.y + 4 }, 20);
  await expect(page.locator('.lab:not([hidden]) .notice')).toContainText('Outside the workspace');
  for (const text of await readoutTexts(page)) expect(text).not.toMatch(/NaN|Infinity/);
  await expect(page.locator('[data-param="theta1"]')).toHaveText('—');
});

test('every handle has a touch target of at least 44 CSS px and p1 and p2 fit the viewport without scrolling', async ({ page }) => {
  for (const name of ['θ1', 'θ2', 'P', 'A2', 'B1', 'B2', 'θ1θ2']) {
    const box = await page.locator(`[data-handle="${name}"]`).boundingBox();
    expect(box?.width).toBeGreaterThanOrEqual(44);
    expect(box?.height).toBeGreaterThanOrEqual(44);
  }
  const viewport = page.viewportSize();
  if (!viewport) throw new Error('no viewport');
  for (const selector of ['.panel-robot', '.panel-joint']) {
    const box = await page.locator(selector).boundingBox();
    expect(box).not.toBeNull();
    if (!box) continue;
    expect(box.y + box.height).toBeLessThanOrEqual(viewport.height + 1);
    expect(box.width).toBeGreaterThan(150);
  }
});

test('a drag on the canvas pans the view instead of scrolling the page, and the fit-view button restores it', async ({ page }) => {
  const before = await handleCentre(page, 'P');
  const panel = await page.locator('.panel-robot').boundingBox();
  if (!panel) throw new Error('no panel');
  const start = { x: panel.x + 20, y: panel.y + panel.height - 30 };
  await drag(page, start, { x: start.x + 40, y: start.y - 30 });
  expect(await page.evaluate(() => window.scrollY)).toBe(0);
  const moved = await handleCentre(page, 'P');
  expect(moved.x - before.x).toBeCloseTo(40, 0);
  await page.getByRole('button', { name: 'Fit the view' }).click();
  await settle(page);
  const back = await handleCentre(page, 'P');
  expect(back.x).toBeCloseTo(before.x, 0);
});

test('pinch (touch) or wheel (mouse) zooms p1 about the gesture, and the fit-view button restores the fit', async ({ page }) => {
  const spread = async (): Promise<number> => {
    const a = await handleCentre(page, 'A2');
    const p = await handleCentre(page, 'P');
    return Math.hypot(a.x - p.x, a.y - p.y);
  };
  const before = await spread();
  const panel = await page.locator('.panel-robot').boundingBox();
  if (!panel) throw new Error('no panel');
  // Low in the panel, below the base: the fingers land on the background, not on a handle.
  const centre = { x: panel.x + panel.width / 2, y: panel.y + panel.height * 0.85 };
  if (usesTouch()) await pinch(page, centre, 80, 160);
  else {
    await page.mouse.move(centre.x, centre.y);
    await page.mouse.wheel(0, -300);
    await settle(page);
  }
  const zoomed = await spread();
  expect(zoomed / before).toBeGreaterThan(1.3);
  // Zooming changes the view only, never the robot.
  expect(await readValue(page, 'theta1')).toBeCloseTo(120, 9);
  await page.getByRole('button', { name: 'Fit the view' }).click();
  await settle(page);
  expect(await spread()).toBeCloseTo(before, 0);
});

test(`${FUZZ_ACTIONS} random drags and taps in both modes leave no console error and no NaN`, async ({ page }, testInfo) => {
  test.setTimeout(240_000);
  // Another document before this one in the history: a gesture that went Back would leave the lab (issue 20 §3).
  await page.goto('./?robot=3rrr');
  await page.goto('./?robot=five-bar');
  await expect(page.locator('.lab:not([hidden]) [data-param="theta1"]')).toHaveAttribute('data-value', /\d/);
  const before = await labDocument(page);
  // Each project (device) plays its own sequence, so one CI run covers three.
  let seed = fuzzSeed(testInfo.project.name);
  const random = (): number => {
    seed = (seed * 1103515245 + 12345) % 2147483648;
    return seed / 2147483648;
  };
  const panels = [await page.locator('.panel-robot').boundingBox(), await page.locator('.panel-joint').boundingBox()];
  const handles = ['θ1', 'θ2', 'P', 'A2', 'B1', 'B2', 'θ1θ2'];
  /** Every handle's centre in one round trip (handles move, so this is refreshed every ten gestures). */
  const readCentres = async (): Promise<{ x: number; y: number }[]> =>
    insideAny(await page.evaluate((names) => names.flatMap((name) => {
      const el = document.querySelector(`.lab:not([hidden]) [data-handle="${name}"]`);
      const r = el?.getBoundingClientRect();
      return r && r.x > 0 && r.y > 0 ? [{ x: r.x + r.width / 2, y: r.y + r.height / 2 }] : [];
    }), handles), panels);
  let centres = await readCentres();
  for (let i = 0; i < FUZZ_ACTIONS; i++) {
    if (i === FUZZ_ACTIONS / 2) await setMode(page, 'Inverse kinematics');
    if (i % 10 === 0) centres = await readCentres();
    const panel = panels[random() < 0.75 ? 0 : 1];
    if (!panel) continue;
    const onHandle = random() < 0.6;
    let from = { x: panel.x + random() * panel.width, y: panel.y + random() * panel.height };
    const centre = centres[Math.floor(random() * centres.length)];
    if (onHandle && centre) from = centre;
    // Waiting for a frame after every gesture would triple the run time; every tenth one is enough to keep it honest.
    const wait = i % 10 === 9;
    if (random() < 0.3) await tap(page, from, wait);
    else {
      const to = { x: from.x + (random() - 0.5) * 200, y: from.y + (random() - 0.5) * 200 };
      await drag(page, from, to, 3, wait);
    }
    if (i % 50 === 49) {
      for (const text of await readoutTexts(page)) expect(text).not.toMatch(/NaN|Infinity|undefined/);
    }
  }
  for (const text of await readoutTexts(page)) expect(text).not.toMatch(/NaN|Infinity|undefined/);
  await expectStillTheLab(page, before, 'after the random gestures');
});
