// Issue 20 §3: the phone never loses the lab — a sideways swipe anywhere is no Back or Forward, and no handle sits under a button of its panel.
import { expect, test, type Page } from '@playwright/test';
import { drag, settle, type Point } from './support/gestures';
import { expectStillTheLab, labDocument, pressedHandle, watchConsole } from './support/lab';

const lab = '.lab:not([hidden])';

/** A one-finger swipe by touch (CDP), `dx` px sideways, as a student flicks across the page. */
async function swipe(page: Page, from: Point, dx: number): Promise<void> {
  const session = await page.context().newCDPSession(page);
  const steps = 12;
  await session.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: from.x, y: from.y, id: 1 }] });
  for (let i = 1; i <= steps; i++) {
    await session.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: from.x + (dx * i) / steps, y: from.y, id: 1 }] });
  }
  await session.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await session.detach();
}

async function centreOf(page: Page, selector: string): Promise<Point> {
  const box = await page.locator(selector).first().boundingBox();
  if (!box) throw new Error(`no ${selector}`);
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

test.describe('a sideways swipe never navigates away @touch-only', () => {
  for (const robot of ['five-bar', '3rrr']) {
    test(`${robot}: swipes over the readout, the mode selector, the title bar, the tools row and p1, both ways`, async ({ page }) => {
      const errors = watchConsole(page);
      // A page to go back to, and one to go forward to: both history directions are open.
      await page.goto('./?robot=five-bar&t1=100');
      await page.goto(`./?robot=${robot}`);
      await settle(page);
      await page.goto('./?robot=five-bar&t1=110');
      await page.goBack();
      await expect(page.locator(`${lab} [data-param="theta1"]`)).toHaveAttribute('data-value', /\d/);
      const before = await labDocument(page);
      const width = page.viewportSize()?.width ?? 400;
      for (const selector of [`${lab} .readout`, `${lab} .mode-selector`, '.app-header', '.app-tools', `${lab} .panel-robot`]) {
        for (const dx of [0.7 * width, -0.7 * width]) {
          const at = await centreOf(page, selector);
          // Start near the edge the finger leaves from, so the whole swipe stays on the screen.
          const from = { x: dx > 0 ? 0.1 * width : 0.9 * width, y: at.y };
          await swipe(page, from, dx);
          // A history swipe commits after its animation: give it time to leave.
          await page.waitForTimeout(700);
          await expectStillTheLab(page, before, `after a swipe of ${String(Math.round(dx))} px over ${selector}`);
        }
      }
      expect(errors).toEqual([]);
    });
  }
});

/** Every handle that takes a press and sits on its panel: what the page has at its centre (elementFromPoint). */
async function handlesAtTheirCentres(page: Page): Promise<{ name: string; x: number; y: number; hit: string }[]> {
  return page.locator(`${lab} .handle:not([data-role="inactive"])`).evaluateAll((els) =>
    els.flatMap((el) => {
      const panel = el.closest('.panel');
      const r = el.getBoundingClientRect();
      const p = panel?.getBoundingClientRect();
      const x = r.x + r.width / 2;
      const y = r.y + r.height / 2;
      // A handle drawn off its panel's visible part cannot be pressed there (and is on no button of it).
      const right = Math.min(p?.right ?? 0, innerWidth) - 1;
      const bottom = Math.min(p?.bottom ?? 0, innerHeight) - 1;
      if (!p || panel?.closest('[hidden]') || x < p.left || x > right || y < p.top || y > bottom) return [];
      const at = document.elementFromPoint(x, y);
      const handle = at?.closest('.handle');
      const hit = handle ? `handle ${handle.getAttribute('data-handle') ?? ''}${handle.closest('.panel') === panel ? '' : ' of another panel'}` : `${at?.tagName ?? 'nothing'}.${at?.className.toString() ?? ''}`;
      return [{ name: el.getAttribute('data-handle') ?? '', x, y, hit }];
    }),
  );
}

/** At every handle's centre the page has that handle, never a button; where two targets overlap, a press there takes it. */
async function expectEveryHandleOnTop(page: Page, state: string): Promise<void> {
  const found = await handlesAtTheirCentres(page);
  expect(found.length, `handles with ${state}`).toBeGreaterThan(0);
  for (const h of found) {
    expect(h.hit, `at ${h.name}'s centre with ${state}`).toMatch(/^handle [^ ]+$/);
    if (h.hit !== `handle ${h.name}`) expect(await pressedHandle(page, h), `a press at ${h.name}'s centre (under ${h.hit}) with ${state}`).toBe(h.name);
  }
}

test.describe('no handle is under a button of its panel', () => {
  const states = [
    'robot=five-bar',
    'robot=five-bar&mode=ik',
    'robot=five-bar&preset=wide-workspace',
    'robot=five-bar&preset=asymmetric&mode=ik',
    // The gripper (a link's posture) at the home view's top right corner, where reset view sits.
    'robot=five-bar&mode=ik&x=2.3&y=2.1',
    'robot=five-bar&mode=ik&x=-1.4&y=2.1',
    'robot=3rrr',
    'robot=3rrr&mode=ik',
    'robot=3rrr&preset=six-real',
    'robot=3rrr&preset=cusp&view=slice',
    'robot=3rrr&preset=six-real&view=slice',
  ];
  test('every handle of both robots, in both modes and both p2 views, is what the page has at its centre', async ({ page }) => {
    const errors = watchConsole(page);
    for (const state of states) {
      await page.goto(`./?${state}`);
      if (state.includes('view=slice')) await expect(page.locator(`${lab} .panel-slice`)).toHaveAttribute('data-slice', /^ready/);
      await settle(page);
      await expectEveryHandleOnTop(page, state);
    }
    expect(errors).toEqual([]);
  });

  test('the five-bar’s P dragged onto reset view in inverse mode stops beside it, and its centre is P; so does the 3RRR’s G', async ({ page }) => {
    for (const [state, name] of [['robot=five-bar&mode=ik', 'P'], ['robot=3rrr&mode=ik', 'G']] as const) {
      await page.goto(`./?${state}`);
      await settle(page);
      const reset = await page.locator(`${lab} .panel-robot .reset-view`).boundingBox();
      if (!reset) throw new Error('no reset view button');
      const target = { x: reset.x + reset.width / 2, y: reset.y + reset.height / 2 };
      const from = await centreOf(page, `${lab} [data-handle="${name}"]`);
      // Onto the button's centre and held there, then a little around it, as a finger hunting for the corner would.
      await drag(page, from, target, 16);
      const at = await centreOf(page, `${lab} [data-handle="${name}"]`);
      const under = at.x > reset.x - 4 && at.x < reset.x + reset.width + 4 && at.y > reset.y - 4 && at.y < reset.y + reset.height + 4;
      expect(under, `${name} at ${JSON.stringify(at)}, reset view at ${JSON.stringify(reset)}`).toBe(false);
      // It went as far as the button let it: within a target of it.
      expect(Math.hypot(at.x - target.x, at.y - target.y)).toBeLessThan(60);
      await expectEveryHandleOnTop(page, `${state}, ${name} dragged onto reset view`);
      expect(await pressedHandle(page, at)).toBe(name);
    }
  });
});
