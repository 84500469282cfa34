// Issue 20 §4 in the browser: the first-visit hint in p1 (per robot and mode, in the lab's language, never over a handle, never taking a touch, gone after a dismiss or a drag and still gone after a reload, in an embed only with hint=1), the fit-view button's name and icon, and the Path button's aria-expanded.
import { expect, test, type Locator, type Page } from '@playwright/test';
import { CourseServer } from './support/coursePage';
import { drag, settle, tap, usesTouch, type Point } from './support/gestures';
import { handleCentre, pressedHandle, readValue, watchConsole } from './support/lab';

let errors: string[] = [];
test.beforeEach(({ page }) => {
  errors = watchConsole(page);
});
test.afterEach(() => {
  expect(errors, 'console errors').toEqual([]);
});

const lab = '.lab:not([hidden])';
const hintOf = (page: Page): Locator => page.locator(`${lab} .first-hint`);
const WORDS = {
  fiveBarFk: 'Drag a yellow disc to turn a crank; tap P to flip the assembly.',
  fiveBarIk: 'Drag P to move the gripper; tap a crank’s disc to flip its working mode.',
  threeRRRFk: 'Drag a yellow disc to turn a crank; tap a root in the φ plane to show that solution.',
  threeRRRIk: 'Drag G to move the platform and B to turn it; tap a crank’s disc to flip its working mode.',
};

async function open(page: Page, query: string): Promise<void> {
  await page.goto(`./?${query}`);
  // A design value is always shown (an angle is not, outside the workspace).
  await expect(page.locator(`${lab} :is([data-param="b"], [data-param="Qx"])`)).toHaveAttribute('data-value', /\d/);
  await settle(page);
}

/** Opens the lab and waits until its hint part has loaded (a request for it answered), so a hint that is not there will not come. */
async function openAndLoadHint(page: Page, query: string): Promise<void> {
  const loaded = page.waitForResponse((r) => r.url().includes('/lazy/hint-'));
  await open(page, query);
  await loaded;
  await settle(page);
}

type Box = { x: number; y: number; width: number; height: number };
const box = async (l: Locator): Promise<Box> => {
  const b = await l.boundingBox();
  expect(b, 'on screen').not.toBeNull();
  return b ?? { x: 0, y: 0, width: 0, height: 0 };
};
const intersects = (a: Box, b: Box): boolean => a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
const centreOf = (b: Box): Point => ({ x: b.x + b.width / 2, y: b.y + b.height / 2 });

/** Every handle of p1 drawn inside p1: its name, its target's box and its role. */
async function p1Handles(page: Page): Promise<{ name: string; box: Box; role: string }[]> {
  const panel = await box(page.locator(`${lab} .panel-robot`));
  const out: { name: string; box: Box; role: string }[] = [];
  for (const h of await page.locator(`${lab} .panel-robot [data-handle]`).all()) {
    const b = await h.boundingBox();
    if (!b) continue;
    const c = centreOf(b);
    if (c.x < panel.x || c.y < panel.y || c.x > panel.x + panel.width || c.y > panel.y + panel.height) continue;
    out.push({ name: (await h.getAttribute('data-handle')) ?? '', box: b, role: (await h.getAttribute('data-role')) ?? '' });
  }
  return out;
}

/**
 * The hint covers no handle's target (nor comes within its reach), no button of p1, no legend and no notice; it lies
 * inside p1; at every handle's centre the handle itself is hit (not the hint); and the hint's body lets presses through.
 */
async function expectHintClear(page: Page): Promise<void> {
  const hint = hintOf(page);
  const h = await box(hint);
  const panel = await box(page.locator(`${lab} .panel-robot`));
  expect(h.x >= panel.x && h.y >= panel.y && h.x + h.width <= panel.x + panel.width + 0.5 && h.y + h.height <= panel.y + panel.height + 0.5, 'inside p1').toBe(true);
  for (const handle of await p1Handles(page)) {
    expect(intersects(h, handle.box), `hint over ${handle.name}'s target`).toBe(false);
    // A handle that takes no input (the 3RRR's G and B in forward mode) lets presses through by design.
    if (handle.role === 'inactive') continue;
    const c = centreOf(handle.box);
    const hit = await page.evaluate(({ x, y }) => document.elementFromPoint(x, y)?.closest('[data-handle], .first-hint')?.getAttribute('data-handle') ?? 'not a handle', c);
    expect(hit, `elementFromPoint at ${handle.name}'s centre`).not.toBe('not a handle');
    // Another handle's target on top (a small robot's close handles): a press there still takes this one (nearest centre).
    if (hit !== handle.name) expect(await pressedHandle(page, c), `a press at ${handle.name}'s centre (under ${hit})`).toBe(handle.name);
  }
  for (const other of await page.locator(`${lab} .panel-robot > button, ${lab} .panel-robot > .legend, ${lab} .notice:not([hidden])`).all()) {
    const b = await other.boundingBox();
    if (b) expect(intersects(h, b), `hint over ${(await other.getAttribute('class')) ?? '?'}`).toBe(false);
  }
  // Its body takes no press: a point of its text hits what lies under it; only the close button is the hint's.
  const text = await box(hint.locator('p'));
  const under = await page.evaluate(({ x, y }) => document.elementFromPoint(x, y)?.closest('.first-hint') !== null, { x: text.x + 4, y: text.y + text.height / 2 });
  expect(under, 'the hint text takes the press').toBe(false);
  const close = await box(hint.getByRole('button'));
  const onClose = await page.evaluate(({ x, y }) => document.elementFromPoint(x, y)?.closest('.first-hint-close') !== null, centreOf(close));
  expect(onClose).toBe(true);
}

/** The drag handle of p1 nearest to the hint (its target's centre to the hint's box). */
async function handleNearestHint(page: Page): Promise<{ name: string; at: Point }> {
  const h = await box(hintOf(page));
  let best = { name: '', at: { x: 0, y: 0 }, distance: Infinity };
  for (const handle of await p1Handles(page)) {
    if (handle.role !== 'drag') continue;
    const c = centreOf(handle.box);
    const d = Math.hypot(Math.max(h.x - c.x, 0, c.x - h.x - h.width), Math.max(h.y - c.y, 0, c.y - h.y - h.height));
    if (d < best.distance) best = { name: handle.name, at: c, distance: d };
  }
  expect(best.name, 'a drag handle in p1').not.toBe('');
  return best;
}

/** The robot's design and posture as the readout shows them (not κ or the GCI, which arrive from idle-time work), and its branches. */
const readoutTexts = async (page: Page): Promise<string[]> => [
  ...(await page.locator(`${lab} :is(${['b', 'L1', 'L2', 'L3', 'L4', 'theta1', 'theta2', 'x', 'y'].map((p) => `[data-param="${p}"]`).join(', ')})`).allTextContents()),
  (await page.locator(`${lab} .branch-line`).textContent()) ?? '',
];

test.describe('the first-visit hint', () => {
  test('five-bar forward: one hint in p1 says what to drag and tap, covers no handle, button or notice, and the handle nearest it drags on the first try; then it is gone, also after a reload', async ({ page }) => {
    await openAndLoadHint(page, 'robot=five-bar');
    const hint = hintOf(page);
    await expect(hint).toBeVisible();
    await expect(page.locator('.first-hint')).toHaveCount(1);
    await expect(hint).toHaveAttribute('data-hint', 'five-bar:fk');
    await expect(hint).toContainText(WORDS.fiveBarFk);
    await expect(hint).toContainText('The Legend explains every mark.');
    await expect(hint.getByRole('button', { name: 'Dismiss the hint' })).toBeVisible();
    await expectHintClear(page);

    // A drag from the handle nearest the hint, through the hint's middle: the handle follows from the first press.
    const nearest = await handleNearestHint(page);
    const before = await readoutTexts(page);
    const through = centreOf(await box(hint));
    await drag(page, nearest.at, { x: (nearest.at.x + through.x) / 2, y: (nearest.at.y + through.y) / 2 }, 12);
    expect(await readoutTexts(page), `a drag of ${nearest.name} changed the readout`).not.toEqual(before);
    const moved = await handleCentre(page, nearest.name);
    expect(Math.hypot(moved.x - nearest.at.x, moved.y - nearest.at.y), `${nearest.name} followed the pointer`).toBeGreaterThan(5);
    await expect(page.locator('.first-hint')).toBeHidden();

    // The drag finished the forward hint for good (storage); the inverse one is still to come.
    await openAndLoadHint(page, 'robot=five-bar');
    await expect(page.locator('.first-hint')).toHaveCount(0);
    await page.getByRole('radio', { name: 'Inverse kinematics' }).check();
    await expect(hint).toBeVisible();
    await expect(hint).toHaveAttribute('data-hint', 'five-bar:ik');
    await expect(hint).toContainText(WORDS.fiveBarIk);
    await expectHintClear(page);
  });

  test('dismissed, it goes without changing the robot, stays gone after a reload, and the other mode and robot still get theirs, one at a time', async ({ page }) => {
    await openAndLoadHint(page, 'robot=five-bar');
    const hint = hintOf(page);
    await expect(hint).toBeVisible();
    const before = await readoutTexts(page);
    await tap(page, centreOf(await box(hint.getByRole('button', { name: 'Dismiss the hint' }))));
    await expect(page.locator('.first-hint')).toBeHidden();
    expect(await readoutTexts(page)).toEqual(before);

    await openAndLoadHint(page, 'robot=five-bar');
    await expect(page.locator('.first-hint')).toHaveCount(0);
    // Per robot and mode: the inverse hint, then (after a switch) the 3RRR's, never two at once.
    await page.getByRole('radio', { name: 'Inverse kinematics' }).check();
    await expect(hint).toContainText(WORDS.fiveBarIk);
    await page.getByRole('radio', { name: '3RRR' }).check();
    await expect(hint).toHaveAttribute('data-hint', '3rrr:fk');
    await expect(hint).toContainText(WORDS.threeRRRFk);
    // On a desktop there is room for it; on a phone the 3RRR's forward p1 may have no free place (its handles fill
    // it), and then the hint waits, hidden, rather than cover one.
    if (!usesTouch()) await expect(hint).toBeVisible();
    if (await hint.isVisible()) await expectHintClear(page);
    expect(await page.locator('.first-hint:not([hidden])').count()).toBeLessThanOrEqual(1);
    await page.getByRole('radio', { name: 'Inverse kinematics' }).check();
    await expect(hint).toHaveAttribute('data-hint', '3rrr:ik');
    await expect(hint).toBeVisible();
    await expect(hint).toContainText(WORDS.threeRRRIk);
    await expect(page.locator('.first-hint:not([hidden])')).toHaveCount(1);
    await expectHintClear(page);
    // Back to the five-bar, whose forward hint was dismissed: none there.
    await page.getByRole('radio', { name: 'Five-bar' }).check();
    await page.getByRole('radio', { name: 'Forward kinematics' }).check();
    await settle(page);
    await expect(page.locator('.first-hint:not([hidden])')).toHaveCount(0);
  });

  test('a tap on P beside the hint flips the assembly on the first try, and the hint moves clear of P where it went', async ({ page }) => {
    await openAndLoadHint(page, 'robot=five-bar');
    await expect(hintOf(page)).toBeVisible();
    const branch = page.locator(`${lab} .branch-line`);
    await expect(branch).toHaveAttribute('data-assembly-mode', '+');
    await tap(page, await handleCentre(page, 'P'));
    await expect(branch).toHaveAttribute('data-assembly-mode', '-');
    // A tap is not a drag: the hint stays, placed again for the new posture.
    await expect(hintOf(page)).toBeVisible();
    await expectHintClear(page);
    await tap(page, await handleCentre(page, 'P'));
    await expect(branch).toHaveAttribute('data-assembly-mode', '+');
    await expectHintClear(page);
  });

  test('panning and zooming p1 move the handles about: the hint never ends over one', async ({ page }) => {
    await openAndLoadHint(page, 'robot=five-bar&mode=ik');
    const hint = hintOf(page);
    await expect(hint).toBeVisible();
    const panel = await box(page.locator(`${lab} .panel-robot`));
    // Background points low in p1 (below the base) and pans that sweep the robot across the panel.
    const from = { x: panel.x + panel.width * 0.5, y: panel.y + panel.height - 20 };
    for (const [dx, dy] of [[0, -120], [-90, 0], [160, 60], [-70, 60], [0, -160]] as const) {
      await drag(page, from, { x: from.x + dx, y: from.y + dy }, 8);
      // A pan is not a drag of the robot: the hint stays unless no free place is left.
      if (await hint.isVisible()) await expectHintClear(page);
      await drag(page, { x: from.x + dx, y: from.y + dy }, from, 4);
    }
    await page.getByRole('button', { name: 'Fit the view' }).click();
    await settle(page);
    await expect(hint).toBeVisible();
    await expectHintClear(page);
  });

  test('where p1 has no free place (the 3RRR forward on a phone), p1 makes room: the hint shows at once, clear of every handle, and the robot gets the room back once it is dismissed', async ({ page }) => {
    await openAndLoadHint(page, 'robot=3rrr');
    const hint = hintOf(page);
    await expect(hint).toHaveAttribute('data-hint', '3rrr:fk');
    await expect(hint).toBeVisible();
    await expectHintClear(page);
    const span = async (): Promise<number> => {
      const [q, r] = [await handleCentre(page, 'Q'), await handleCentre(page, 'R')];
      return Math.hypot(q.x - r.x, q.y - r.y);
    };
    const made = (await hint.getAttribute('data-room')) === 'made';
    // A phone's p1 has no place clear of the 3RRR's handles; a desktop's has.
    expect(made).toBe(test.info().project.name !== 'desktop');
    const before = await span();
    await hint.getByRole('button').click();
    await expect(hint).toBeHidden();
    await settle(page);
    const after = await span();
    if (made) expect(after, 'the home view fits the whole of p1 again').toBeGreaterThan(before * 1.05);
    else expect(Math.abs(after - before)).toBeLessThan(0.5);
  });

  test('a drag that finishes the hint leaves the robot where the student sees it: the room made for the hint goes without a refit', async ({ page }) => {
    await openAndLoadHint(page, 'robot=3rrr');
    const hint = hintOf(page);
    await expect(hint).toBeVisible();
    const q = await handleCentre(page, 'Q');
    const r = await handleCentre(page, 'R');
    await drag(page, q, { x: q.x + 30, y: q.y - 20 });
    await expect(hint).toBeHidden();
    await settle(page);
    const q2 = await handleCentre(page, 'Q');
    const r2 = await handleCentre(page, 'R');
    // Q slides along the x axis under the finger; R did not move in the model, so it stays put on screen.
    expect(q2.y).toBeCloseTo(q.y, 0);
    expect(r2.x).toBeCloseTo(r.x, 0);
    expect(r2.y).toBeCloseTo(r.y, 0);
  });

  test('beside the notice (a posture outside the workspace), neither covers the other, also after the notice goes', async ({ page }) => {
    await openAndLoadHint(page, 'robot=five-bar&mode=ik&x=2.6&y=1.2');
    const notice = page.locator(`${lab} .notice`);
    await expect(notice).toBeVisible();
    await expect(notice).toContainText('Outside the workspace');
    await expect(hintOf(page)).toBeVisible();
    await expectHintClear(page);
    // Back inside by the Values sheet (not a drag, so the hint stays): the notice goes, the hint stays clear.
    await page.getByRole('button', { name: 'Values' }).click();
    const x = page.locator('.parameter-sheet input[data-param="x"]');
    await x.fill('0.5');
    await x.press('Enter');
    await expect(notice).toBeHidden();
    await page.getByRole('button', { name: 'Values' }).click();
    await expect(hintOf(page)).toBeVisible();
    await expectHintClear(page);
  });

  test('in Spanish, in the lab’s words', async ({ page }) => {
    await openAndLoadHint(page, 'robot=five-bar&mode=ik&lang=es');
    const hint = hintOf(page);
    await expect(hint).toBeVisible();
    await expect(hint).toContainText('Arrastre P para mover el efector; toque el disco de una manivela para cambiar su modo de trabajo.');
    await expect(hint).toContainText('La Leyenda explica cada marca.');
    await expect(hint.getByRole('button', { name: 'Cerrar la pista' })).toBeVisible();
    await expectHintClear(page);
    await expect(page.getByRole('button', { name: 'Ajustar la vista' }).first()).toBeVisible();
  });

  test('in an embed, only when the host asks with hint=1', async ({ page }) => {
    const requested: string[] = [];
    page.on('request', (r) => {
      if (r.url().includes('/lazy/')) requested.push(r.url());
    });
    await open(page, 'robot=five-bar&embed=1');
    // The idle-time parts have loaded (κ comes with one), and some more idle time has passed: still no hint part.
    await expect(page.locator(`${lab} [data-param="kappa"]`)).toHaveAttribute('data-value', /\d/);
    await page.waitForTimeout(800);
    expect(requested.some((u) => u.includes('/lazy/hint-'))).toBe(false);
    await expect(page.locator('.first-hint')).toHaveCount(0);

    await openAndLoadHint(page, 'robot=five-bar&embed=1&hint=1');
    await expect(hintOf(page)).toBeVisible();
    await expect(hintOf(page)).toContainText(WORDS.fiveBarFk);
    await expectHintClear(page);
    // The option is a page option: no notice about it.
    await expect(page.locator('.app-notices')).toBeHidden();
  });
});

test.describe('in a frame sandboxed without storage', () => {
  const course = new CourseServer();
  test.beforeAll(async () => {
    await course.start();
  });
  test.afterAll(() => {
    course.stop();
  });

  test('the hint shows with hint=1 and its close button dismisses it, and no storage error reaches the console', async ({ page, baseURL }) => {
    const parts: string[] = [];
    page.on('requestfinished', (r) => {
      if (r.url().includes('/lazy/')) parts.push(r.url());
    });
    await course.open(page, `${baseURL ?? ''}?robot=five-bar&embed=1&hint=1`, 'sandbox="allow-scripts"');
    const frame = page.frameLocator('#lab');
    const hint = frame.locator('.lab:not([hidden]) .first-hint');
    // The frame loads its lab first, then the hint in idle time (a loaded machine can take a while for both).
    await expect(frame.locator('[data-param="theta1"]')).toHaveText('120.0', { timeout: 15_000 });
    // Idle time is what the hint waits for: CI once saw none for 15 s in this frame while the other worker ran (the lab
    // itself had loaded), so the wait is the test's half.
    await expect.poll(() => parts.some((u) => u.includes('/lazy/hint-')), { message: `the hint part loads (${parts.join(', ')})`, timeout: 30_000 }).toBe(true);
    await expect(hint).toBeVisible();
    await expect(hint).toContainText(WORDS.fiveBarFk);
    await hint.getByRole('button', { name: 'Dismiss the hint' }).click();
    await expect(hint).toBeHidden();
    // The press went to the button alone: the robot is as it was.
    await expect(frame.locator('[data-param="theta1"]')).toHaveText('120.0');
  });
});

test('the hint’s close button is a Tab stop in p1 before the handles; Enter dismisses it and focus stays in p1 @once', async ({ page }) => {
  await openAndLoadHint(page, 'robot=five-bar');
  await expect(hintOf(page)).toBeVisible();
  await page.locator(`${lab} .panel-robot`).focus();
  await page.keyboard.press('Tab');
  await expect(hintOf(page).getByRole('button', { name: 'Dismiss the hint' })).toBeFocused();
  await page.keyboard.press('Tab');
  await expect(page.locator(`${lab} [data-handle="θ1"]`)).toBeFocused();
  await page.keyboard.press('Shift+Tab');
  await page.keyboard.press('Enter');
  await expect(page.locator('.first-hint')).toBeHidden();
  await expect(page.locator(`${lab} .panel-robot`)).toBeFocused();
});

test('the Share dialog (in the page’s language) writes hint=1 for a lab alone in a frame, and such a link shows the hint @once', async ({ page, context }) => {
  await open(page, 'robot=five-bar&lang=es');
  await page.getByRole('button', { name: 'Compartir' }).click();
  const dialog = page.getByRole('dialog', { name: 'Compartir o insertar este laboratorio' });
  await expect(dialog).toBeVisible();
  const hintBox = dialog.getByLabel('También la pista de la primera visita en el marco');
  const link = dialog.getByLabel('Enlace', { exact: true });
  // A page of its own always shows the hint: the option waits for "lab alone".
  await expect(hintBox).toBeDisabled();
  await dialog.getByLabel('Solo el laboratorio (para un iframe)').check();
  await expect(hintBox).toBeEnabled();
  expect(new URLSearchParams(new URL(await link.inputValue()).search).get('hint')).toBeNull();
  await hintBox.check();
  const url = new URL(await link.inputValue());
  expect(url.searchParams.get('embed')).toBe('1');
  expect(url.searchParams.get('hint')).toBe('1');
  await expect(dialog.getByLabel('Código para insertar')).toHaveValue(/embed=1&amp;hint=1/);
  const other = await context.newPage();
  const loaded = other.waitForResponse((r) => r.url().includes('/lazy/hint-'));
  await other.goto(url.href);
  await loaded;
  await expect(other.locator('.lab:not([hidden]) .first-hint')).toBeVisible();
  await expect(other.locator('.lab:not([hidden]) .first-hint')).toContainText('Arrastre un disco amarillo');
  await other.close();
});

test('the view button is named and drawn for fitting (four corners around a dot), not expanding', async ({ page }) => {
  await open(page, 'robot=3rrr');
  for (const fit of await page.getByRole('button', { name: 'Fit the view' }).all()) {
    await expect(fit).toHaveAttribute('title', 'Fit the view');
    await expect(fit).toHaveClass(/reset-view/);
    // The corner brackets: four subpaths of two strokes each, and the dot at the centre.
    const d = (await fit.locator('svg path').getAttribute('d')) ?? '';
    expect(d.match(/[Mm]/g)?.length).toBe(5);
  }
  await expect(page.getByRole('button', { name: 'Fit the view' })).toHaveCount(2);
  await expect(page.getByRole('button', { name: /reset view|expand/i })).toHaveCount(0);
});

test.describe('the Path button', () => {
  test('says whether the bar is open (aria-expanded), opening and closing on each press', async ({ page }) => {
    await open(page, 'robot=five-bar&mode=ik');
    const path = page.getByRole('button', { name: 'Path', exact: true });
    const bar = page.locator(`${lab} .path-bar`);
    await expect(path).toHaveAttribute('aria-expanded', 'false');
    await path.click();
    await expect(bar).toBeVisible();
    await expect(path).toHaveAttribute('aria-expanded', 'true');
    await path.click();
    await expect(bar).toBeHidden();
    await expect(path).toHaveAttribute('aria-expanded', 'false');
    // Each lab has its bar: the button says the shown lab's.
    await path.click();
    await expect(path).toHaveAttribute('aria-expanded', 'true');
    await page.getByRole('radio', { name: '3RRR' }).check();
    await expect(path).toHaveAttribute('aria-expanded', 'false');
    await page.getByRole('radio', { name: 'Five-bar' }).check();
    await expect(path).toHaveAttribute('aria-expanded', 'true');
  });

  test('a bar opened by a link says so, and closes on the first press', async ({ page }) => {
    for (const query of ['robot=five-bar&mode=ik&path=circ_1_1.5_0.5_1.5_1', 'robot=3rrr&path=joint_-35_82.2_-157.2_5_42.2_-117.2&at=0.5']) {
      await open(page, query);
      const path = page.getByRole('button', { name: 'Path', exact: true });
      const bar = page.locator(`${lab} .path-bar`);
      await expect(bar).toBeVisible();
      await expect(path).toHaveAttribute('aria-expanded', 'true');
      if (usesTouch()) await tap(page, centreOf(await box(path)));
      else await path.click();
      await expect(bar).toBeHidden();
      await expect(path).toHaveAttribute('aria-expanded', 'false');
      expect(await readValue(page, 'theta1')).toBeGreaterThan(-360);
    }
  });
});
