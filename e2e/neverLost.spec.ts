// Issue 20 §3: the phone never loses the lab — a sideways swipe anywhere is no Back or Forward, and no handle sits under a button of its panel.
import { expect, test, type Page } from '@playwright/test';
import { settle, usesTouch, type Point } from './support/gestures';
import { expectStillTheLab, labDocument, watchConsole } from './support/lab';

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
      test.skip(!usesTouch(), 'touch swipes');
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
