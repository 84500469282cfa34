// Issue 10 §1: the thing under the finger is the thing picked — the drawn centre nearest the press, inputs winning near ties; p2 zooms like p1.
import { expect, test, type Page } from '@playwright/test';
import { drag, settle, tap, usesTouch, type Point } from './support/gestures';
import { handleCentre, readValue, watchConsole, withHintsDone } from './support/lab';

const lab = '.lab:not([hidden])';

/** Presses (touch or mouse) at a point and reports which handle took the press, then lets go. */
async function pressedHandle(page: Page, at: Point): Promise<string | null> {
  if (usesTouch()) {
    const session = await page.context().newCDPSession(page);
    await session.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: at.x, y: at.y, id: 1 }] });
    const name = await page.locator(`${lab} .handle.active`).getAttribute('data-handle', { timeout: 2000 }).catch(() => null);
    await session.send('Input.dispatchTouchEvent', { type: 'touchCancel', touchPoints: [] });
    await session.detach();
    return name;
  }
  await page.mouse.move(at.x, at.y);
  await page.mouse.down();
  const name = await page.locator(`${lab} .handle.active`).getAttribute('data-handle', { timeout: 2000 }).catch(() => null);
  await page.mouse.up();
  return name;
}

const root = async (page: Page): Promise<string | null> => page.locator(`${lab} .branch-line`).getAttribute('data-root');

for (const url of ['./?robot=3rrr', './?robot=3rrr&preset=six-real']) {
  test(`${url}: a tap on disc k selects root k, for every k`, async ({ page }) => {
    const errors = watchConsole(page);
    await page.goto(url);
    for (const k of [1, 2, 3, 4, 5, 6]) {
      await tap(page, await handleCentre(page, `root${String(k)}`));
      expect(await root(page), `tap on disc ${String(k)}`).toBe(String(k));
    }
    expect(errors).toEqual([]);
  });
}

/** Every handle that takes a press, pressed at its drawn centre, is the one picked. */
for (const url of ['./?robot=five-bar&t1=5&t2=60', './?robot=five-bar', './?robot=five-bar&mode=ik', './?robot=3rrr', './?robot=3rrr&mode=ik']) {
  test(`${url}: a press at each handle's drawn centre picks that handle`, async ({ page }) => {
    await page.goto(url);
    await settle(page);
    const names = await page
      .locator(`${lab} .panel-robot .handle:not([data-role="inactive"])`)
      .evaluateAll((els) => els.map((e) => e.getAttribute('data-handle') ?? ''));
    expect(names.length).toBeGreaterThan(4);
    const panel = await page.locator(`${lab} .panel-robot`).boundingBox();
    if (!panel) throw new Error('no robot panel');
    let pressed = 0;
    for (const name of names) {
      const at = await handleCentre(page, name);
      // A handle drawn outside the panel's visible part cannot be pressed there.
      if (at.x < panel.x || at.y < panel.y || at.x > panel.x + panel.width || at.y > panel.y + panel.height) continue;
      expect(await pressedHandle(page, at), `press at ${name}'s centre`).toBe(name);
      pressed++;
    }
    expect(pressed).toBeGreaterThan(4);
  });
}

test('five-bar t1=5, t2=60: a drag from A2 moves A2 (b changes, L1 stays)', async ({ page }) => {
  await page.goto('./?robot=five-bar&t1=5&t2=60');
  const before = { b: await readValue(page, 'b'), L1: await readValue(page, 'L1') };
  const at = await handleCentre(page, 'A2');
  await drag(page, at, { x: at.x + 30, y: at.y });
  expect(await readValue(page, 'L1')).toBe(before.L1);
  expect(await readValue(page, 'b')).toBeGreaterThan(before.b + 0.05);
});

test('between an input and a geometry handle a few px apart, each centre picks its own handle; on a tie the input wins', async ({ page }) => {
  // Phone landscape puts θ1 and B1 about 25 px apart; a short crank makes it so on every screen.
  await page.goto('./?robot=five-bar&L1=0.25&t1=90&t2=60');
  await settle(page);
  const crank = await handleCentre(page, 'θ1');
  const elbow = await handleCentre(page, 'B1');
  const gap = Math.hypot(crank.x - elbow.x, crank.y - elbow.y);
  expect(gap).toBeLessThan(44);
  expect(await pressedHandle(page, crank)).toBe('θ1');
  expect(await pressedHandle(page, elbow)).toBe('B1');
  // At the midpoint the two centres are equally far: the input wins.
  expect(await pressedHandle(page, { x: (crank.x + elbow.x) / 2, y: (crank.y + elbow.y) / 2 })).toBe('θ1');
});

test('the complex φ plane zooms and pans, and the fit-view button brings it back', async ({ page }) => {
  await page.goto('./?robot=3rrr');
  const panel = page.locator(`${lab} .panel-complex`);
  const box = await panel.boundingBox();
  if (!box) throw new Error('no complex panel');
  const before = await handleCentre(page, 'root1');
  // Keyboard zoom: the panel is a tab stop.
  await panel.focus();
  await page.keyboard.press('+');
  await page.keyboard.press('+');
  await settle(page);
  const centre = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
  const zoomed = await handleCentre(page, 'root1');
  // Zooming about the centre moves a disc away from it.
  expect(Math.hypot(zoomed.x - centre.x, zoomed.y - centre.y)).toBeGreaterThan(Math.hypot(before.x - centre.x, before.y - centre.y) * 1.3);
  await panel.getByRole('button', { name: /fit the view/i }).click();
  await settle(page);
  const back = await handleCentre(page, 'root1');
  expect(Math.hypot(back.x - before.x, back.y - before.y)).toBeLessThan(1);
});

// Issue 10 §3: no handle gets lost off the panel.
for (const { url, handle } of [
  { url: './?robot=five-bar&mode=ik', handle: 'P' },
  { url: './?robot=3rrr&mode=ik', handle: 'G' },
]) {
  test(`${url}: ${handle} dragged past the panel's edge stays on the panel, and a reload and the fit-view button show it`, async ({ page }) => {
    const errors = watchConsole(page);
    await page.goto(url);
    const panel = page.locator(`${lab} .panel-robot`);
    const box = await panel.boundingBox();
    if (!box) throw new Error('no robot panel');
    const inside = async (): Promise<boolean> => {
      const c = await handleCentre(page, handle);
      return c.x >= box.x && c.y >= box.y && c.x <= box.x + box.width && c.y <= box.y + box.height;
    };
    const from = await handleCentre(page, handle);
    // Far past the bottom-left corner (the pointer is captured, so the moves still reach the handle).
    await drag(page, from, { x: box.x - 150, y: box.y + box.height + 150 }, 20);
    expect(await inside(), 'after the drag').toBe(true);
    await page.waitForFunction(() => window.location.search.includes('x='));
    await page.waitForTimeout(400);
    await page.reload();
    await settle(page);
    expect(await inside(), 'after a reload').toBe(true);
    await panel.getByRole('button', { name: /fit the view/i }).click();
    await settle(page);
    expect(await inside(), 'after fitting the view').toBe(true);
    expect(errors).toEqual([]);
  });
}

// Two fingers need a touch screen: @touch-only keeps it out of the desktop (mouse) project.
test('a second finger pressed on a handle that moved under the first finger’s drag picks that handle @touch-only', async ({ page }) => {
  // The first-visit hint loads in idle time and, on a phone, has p1 make room for it: arriving between the handles'
  // measuring and the second finger (as on a loaded CI machine) it would move D away from where the test presses.
  await withHintsDone(page);
  await page.goto('./?robot=3rrr');
  await settle(page);
  // The view transform from the two base handles, which a crank drag does not move (P is the origin, Q on the x axis).
  const [qx, rx] = [await readValue(page, 'Qx'), await readValue(page, 'Rx')];
  const [q, r] = [await handleCentre(page, 'Q'), await handleCentre(page, 'R')];
  const scale = (r.x - q.x) / (rx - qx);
  const toView = (x: number, y: number): Point => ({ x: q.x + scale * (x - qx), y: q.y - scale * y });
  const crank = await handleCentre(page, 'θ1');
  const session = await page.context().newCDPSession(page);
  const first = (i: number): { x: number; y: number; id: number } => ({ x: crank.x + 2 * i, y: crank.y - 4 * i, id: 1 });
  await session.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [first(0)] });
  for (let i = 1; i <= 8; i++) await session.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [first(i)] });
  await settle(page);
  // D, the elbow of chain 1, has moved with the crank: where it is drawn now.
  const theta1 = (await readValue(page, 'theta1')) * (Math.PI / 180);
  const a1 = await readValue(page, 'a1');
  const d = toView(a1 * Math.cos(theta1), a1 * Math.sin(theta1));
  await session.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [first(8), { x: d.x, y: d.y, id: 2 }] });
  const active = await page.locator(`${lab} .panel-robot .handle.active`).evaluateAll((els) => els.map((e) => e.getAttribute('data-handle')));
  await session.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await session.detach();
  expect(active.sort()).toEqual(['D', 'θ1']);
});
