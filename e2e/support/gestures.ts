// Real pointer input for browser tests: mouse on desktop, touch through CDP Input.dispatchTouchEvent on phone and tablet.
import { test, type CDPSession, type Page } from '@playwright/test';

export type Point = { x: number; y: number };

const sessions = new WeakMap<Page, CDPSession>();

async function cdp(page: Page): Promise<CDPSession> {
  let session = sessions.get(page);
  if (!session) {
    session = await page.context().newCDPSession(page);
    sessions.set(page, session);
  }
  return session;
}

/** True in the phone and tablet projects (their devices have touch screens). */
export function usesTouch(): boolean {
  return test.info().project.use.hasTouch === true;
}

/** Waits two animation frames, so the lab has drawn and refreshed its readout after the last input. */
export async function settle(page: Page): Promise<void> {
  await page.evaluate(
    () =>
      new Promise<void>((resolve) => {
        requestAnimationFrame(() => {
          requestAnimationFrame(() => {
            resolve();
          });
        });
      }),
  );
}

/** A drag from `from` to `to` in `steps` moves; `wait: false` skips waiting for the lab to draw (for long random sequences). */
export async function drag(page: Page, from: Point, to: Point, steps = 10, wait = true): Promise<void> {
  const path = Array.from({ length: steps }, (_, i) => ({
    x: from.x + ((to.x - from.x) * (i + 1)) / steps,
    y: from.y + ((to.y - from.y) * (i + 1)) / steps,
  }));
  if (usesTouch()) {
    const session = await cdp(page);
    await session.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: from.x, y: from.y, id: 1 }] });
    for (const p of path) await session.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: p.x, y: p.y, id: 1 }] });
    await session.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  } else {
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    for (const p of path) await page.mouse.move(p.x, p.y);
    await page.mouse.up();
  }
  if (wait) await settle(page);
}

export async function tap(page: Page, at: Point, wait = true): Promise<void> {
  if (usesTouch()) {
    const session = await cdp(page);
    await session.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: at.x, y: at.y, id: 1 }] });
    await session.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  } else {
    await page.mouse.click(at.x, at.y);
  }
  if (wait) await settle(page);
}

/** Two-finger pinch around `centre`, from `startGap` to `endGap` px between the fingers (touch projects only). */
export async function pinch(page: Page, centre: Point, startGap: number, endGap: number, steps = 8): Promise<void> {
  const session = await cdp(page);
  const fingers = (gap: number): { x: number; y: number; id: number }[] => [
    { x: centre.x - gap / 2, y: centre.y, id: 1 },
    { x: centre.x + gap / 2, y: centre.y, id: 2 },
  ];
  await session.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: fingers(startGap) });
  for (let i = 1; i <= steps; i++) {
    await session.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: fingers(startGap + ((endGap - startGap) * i) / steps) });
  }
  await session.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await settle(page);
}

type Box = { x: number; y: number; width: number; height: number };

/**
 * The points that lie inside one of `boxes`. A handle may sit up to 40 px outside its panel, clipped: a tap at its
 * centre then lands on whatever is beneath (the tools row's Share button, say) instead of on the lab.
 */
export function insideAny<P extends { x: number; y: number }>(points: readonly P[], boxes: readonly (Box | null)[]): P[] {
  return points.filter((p) => boxes.some((b) => b !== null && p.x >= b.x && p.x <= b.x + b.width && p.y >= b.y && p.y <= b.y + b.height));
}
