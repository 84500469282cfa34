// Access for everyone (issue 4 §5): axe finds no WCAG 2.1 A/AA violation in any state, both labs work from the keyboard alone, the live region speaks.
import AxeBuilder from '@axe-core/playwright';
import { expect, test, type Page } from '@playwright/test';
import { formatFixed } from '../src/view/formatNumber';
import { settle, usesTouch, type Point } from './support/gestures';
import { handleCentre, readValue, watchConsole, withHintsDone } from './support/lab';

let errors: string[] = [];
test.beforeEach(({ page }) => {
  errors = watchConsole(page);
});
test.afterEach(() => {
  expect(errors, 'console errors').toEqual([]);
});

const announcer = (page: Page) => page.locator('[data-testid="announcer"]');

async function open(page: Page, query: string): Promise<void> {
  await page.goto(`./?${query}`);
  await expect(page.locator('.lab:not([hidden]) [data-param="L1"], .lab:not([hidden]) [data-param="a1"], .lab:not([hidden]) [data-param="d1"]').first()).toHaveAttribute('data-value', /\d/);
  await settle(page);
}

/** Zero WCAG 2.0/2.1 A and AA violations; on failure the message lists each rule and the elements it flagged. */
async function expectNoViolations(page: Page, state: string): Promise<void> {
  const result = await new AxeBuilder({ page }).withTags(['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa']).analyze();
  const found = result.violations.map((v) => `${v.id} (${v.help}): ${v.nodes.map((n) => n.target.join(' ')).join(' | ')}`);
  expect(found, `axe violations with ${state}`).toEqual([]);
}

/** What has keyboard focus, in words a failure message can show. */
async function focused(page: Page): Promise<string> {
  return page.evaluate(() => {
    const e = document.activeElement;
    if (!(e instanceof HTMLElement) || e === document.body) return 'body';
    if (e.dataset.handle) return `handle ${e.dataset.handle}`;
    if (e instanceof HTMLInputElement && e.type === 'radio') return `radio ${e.name}=${e.value}`;
    return `${e.tagName.toLowerCase()} ${e.getAttribute('aria-label') ?? e.textContent.trim()}`;
  });
}

/** Presses Tab (or Shift+Tab) until the focused element matches `selector`; fails after `max` presses. */
async function tabTo(page: Page, selector: string, options: { back?: boolean; max?: number } = {}): Promise<void> {
  const max = options.max ?? 40;
  for (let i = 0; i < max; i++) {
    await page.keyboard.press(options.back ? 'Shift+Tab' : 'Tab');
    if (await page.evaluate((s) => document.activeElement?.matches(s) === true, selector)) return;
  }
  throw new Error(`${selector} not reached in ${String(max)} presses (focus on ${await focused(page)})`);
}

/** The order Tab walks from the top of the page until it leaves the page. */
async function tabOrder(page: Page): Promise<string[]> {
  const order: string[] = [];
  for (let i = 0; i < 60; i++) {
    await page.keyboard.press('Tab');
    const now = await focused(page);
    if (now === 'body') break;
    order.push(now);
  }
  return order;
}

/** Steps the focused gripper (five-bar P, up) or platform (3RRR G, down) by arrow key until the lab says it is outside the workspace. */
async function leaveWorkspace(page: Page, robot: 'five-bar' | '3rrr'): Promise<void> {
  const notice = page.locator('.lab:not([hidden]) .notice');
  for (let i = 0; i < 120 && !(await notice.isVisible()); i++) {
    await page.keyboard.press(robot === 'five-bar' ? 'ArrowUp' : 'ArrowDown');
    await settle(page);
  }
  await expect(notice).toContainText('Outside the workspace');
}

/** A continuous drag slow enough (about 3 s) for the live region's throttle to show: mouse on desktop, one CDP touch elsewhere. */
async function slowDrag(page: Page, from: Point, to: Point, steps: number, pauseMs: number): Promise<void> {
  const at = (i: number): Point => ({ x: from.x + ((to.x - from.x) * i) / steps, y: from.y + ((to.y - from.y) * i) / steps });
  if (usesTouch()) {
    const session = await page.context().newCDPSession(page);
    await session.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ ...from, id: 1 }] });
    for (let i = 1; i <= steps; i++) {
      await session.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ ...at(i), id: 1 }] });
      await page.waitForTimeout(pauseMs);
    }
    await session.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  } else {
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    for (let i = 1; i <= steps; i++) {
      await page.mouse.move(at(i).x, at(i).y);
      await page.waitForTimeout(pauseMs);
    }
    await page.mouse.up();
  }
  await settle(page);
}

test.describe('axe finds no violations', () => {
  const states: [string, string][] = [
    ['five-bar forward', 'robot=five-bar'],
    ['five-bar inverse', 'robot=five-bar&mode=ik'],
    ['five-bar embedded', 'robot=five-bar&embed=1'],
    ['3RRR forward', 'robot=3rrr'],
    ['3RRR inverse', 'robot=3rrr&mode=ik'],
    ['3RRR embedded', 'robot=3rrr&embed=1'],
    ['3RRR embedded, inverse', 'robot=3rrr&embed=1&mode=ik'],
    ['Spanish', 'robot=3rrr&lang=es'],
    ['3-RPR forward', 'robot=3rpr'],
    ['3-RPR inverse', 'robot=3rpr&mode=ik'],
    ['3-RPR slice', 'robot=3rpr&preset=literature&view=slice'],
    ['3-RPR embedded', 'robot=3rpr&embed=1'],
    ['3-RPR Spanish', 'robot=3rpr&lang=es'],
  ];
  for (const [state, query] of states) {
    test(state, async ({ page }) => {
      await open(page, query);
      await expectNoViolations(page, state);
    });
  }

  test('outside the workspace (broken bars and the notice), in both labs', async ({ page }) => {
    for (const robot of ['five-bar', '3rrr'] as const) {
      await open(page, `robot=${robot}&mode=ik`);
      await page.locator(`.lab:not([hidden]) [data-handle="${robot === 'five-bar' ? 'P' : 'G'}"]`).focus();
      await leaveWorkspace(page, robot);
      await expectNoViolations(page, `${robot} outside the workspace`);
    }
  });

  test('with the legend open, in every lab', async ({ page }) => {
    for (const robot of ['five-bar', '3rrr', '3rpr']) {
      await open(page, `robot=${robot}`);
      await page.locator('.lab:not([hidden]) .legend-toggle').click();
      await expect(page.locator('.lab:not([hidden]) .legend-list')).toBeVisible();
      await expectNoViolations(page, `the ${robot} legend open`);
    }
  });

  test('with the share dialog open', async ({ page }) => {
    await open(page, 'robot=five-bar');
    await page.getByRole('button', { name: 'Share' }).click();
    await expect(page.getByRole('dialog')).toBeVisible();
    await expectNoViolations(page, 'the share dialog open');
  });

  test('with the parameter sheet open, in both labs and modes', async ({ page }) => {
    for (const query of ['robot=five-bar', 'robot=3rrr&mode=ik']) {
      await open(page, query);
      await page.getByRole('button', { name: 'Values' }).click();
      await expect(page.locator('.parameter-sheet input').first()).toBeFocused();
      await expect(page.locator('.sheet-status')).toHaveText('');
      await expectNoViolations(page, `the sheet open (${query})`);
    }
  });
});

test.describe('keyboard only @once', () => {
  test('Tab goes header → tools → robot panel and its handles → side panels, and leaves the page (no trap); Shift+Tab walks it back', async ({ page }) => {
    // The first-visit hint's close button is a Tab stop of its own while it shows (e2e/firstStep.spec.ts): here the student has seen it.
    await withHintsDone(page);
    await open(page, 'robot=five-bar');
    const order = await tabOrder(page);
    expect(order).toEqual([
      'radio robot=five-bar',
      'button Copy link',
      'button Reset',
      'select Design',
      'button Values',
      'button Path',
      'button Share',
      'select Language',
      'div Robot in the XY plane',
      'handle θ1',
      'handle θ2',
      'handle P',
      'handle A2',
      'handle B1',
      'handle B2',
      'button Fit the view',
      'button Legend',
      'handle θ1θ2',
      'radio five-bar-mode=fk',
    ]);
    // Past the end the page lets go; the next Tab starts again at the top.
    await page.keyboard.press('Tab');
    expect(await focused(page)).toBe('radio robot=five-bar');
    await tabTo(page, '.lab-five-bar [data-handle="θ1θ2"]');
    await page.keyboard.press('Shift+Tab');
    expect(await focused(page)).toBe('button Legend');

    // 3RRR forward: the input cranks, then the geometry handles (G and B only move with the platform here), then the roots in p2.
    await open(page, 'robot=3rrr');
    const handles = (await tabOrder(page)).filter((s) => s.startsWith('handle '));
    expect(handles.slice(0, 9)).toEqual(['θ1', 'θ2', 'θ3', 'Q', 'R', 'D', 'E', 'F', 'A'].map((h) => `handle ${h}`));
    expect(handles.slice(9).every((h) => h.startsWith('handle root'))).toBe(true);
  });

  test('walkthrough: switch robot and mode, move and toggle handles, set a value in the sheet, open and close the share dialog', async ({ page }) => {
    await open(page, 'robot=five-bar');
    await page.keyboard.press('Tab');
    expect(await focused(page)).toBe('radio robot=five-bar');
    await page.keyboard.press('ArrowRight');
    await expect(page.locator('.lab-3rrr')).toBeVisible();
    await expect(page.locator('.lab-five-bar')).toBeHidden();

    // A drag handle moves by arrows (1°, Shift 0.1°) and shows a visible focus ring.
    await tabTo(page, '.lab-3rrr [data-handle="θ1"]');
    const ring = await page.evaluate(() => {
      const s = getComputedStyle(document.activeElement ?? document.body);
      return { outline: s.outlineStyle, shadow: s.boxShadow };
    });
    expect(ring.outline !== 'none' || ring.shadow !== 'none', `focus ring ${JSON.stringify(ring)}`).toBe(true);
    const theta1 = await readValue(page, 'theta1');
    for (let i = 0; i < 3; i++) await page.keyboard.press('ArrowRight');
    await page.keyboard.press('Shift+ArrowLeft');
    await settle(page);
    expect(await readValue(page, 'theta1')).toBeCloseTo(theta1 + 2.9, 6);
    await expect(announcer(page)).toContainText('platform at');

    // Inverse mode from the mode radio group; a crank handle is then a tap handle that flips its chain's working mode.
    await tabTo(page, '.lab-3rrr input[name="three-rrr-mode"]:checked');
    await page.keyboard.press('ArrowDown');
    await expect(page.locator('.lab-3rrr')).toHaveAttribute('data-mode', 'ik');
    await tabTo(page, '.lab-3rrr [data-handle="θ2"]', { back: true });
    const branch = page.locator('.lab-3rrr .branch-line');
    const before = (await branch.getAttribute('data-working-modes')) ?? '';
    await page.keyboard.press('Enter');
    await expect(branch).not.toHaveAttribute('data-working-modes', before);
    await page.keyboard.press(' ');
    await expect(branch).toHaveAttribute('data-working-modes', before);

    // Back to the five-bar, whose P is a tap handle in forward mode: Enter flips the assembly mode.
    await tabTo(page, 'input[name="robot"]:checked', { back: true });
    await page.keyboard.press('ArrowLeft');
    await expect(page.locator('.lab-five-bar')).toBeVisible();
    await tabTo(page, '.lab-five-bar [data-handle="P"]');
    const assembly = page.locator('.lab-five-bar .branch-line');
    await expect(assembly).toHaveAttribute('data-assembly-mode', '+');
    await page.keyboard.press('Enter');
    await expect(assembly).toHaveAttribute('data-assembly-mode', '-');
    await page.keyboard.press('Tab');
    expect(await focused(page)).toBe('handle A2');
    const b = await readValue(page, 'b');
    await page.keyboard.press('ArrowRight');
    await settle(page);
    expect(await readValue(page, 'b')).toBeCloseTo(b + 0.02, 9);

    // The parameter sheet opens on its first field; a typed value applies with Enter; Escape closes it and focus goes back to its button.
    await tabTo(page, 'button.tool-values', { back: true });
    await page.keyboard.press('Enter');
    await expect(page.locator('.parameter-sheet')).toBeVisible();
    expect(await focused(page)).toMatch(/^input/);
    await tabTo(page, '.parameter-sheet input[data-param="L1"]');
    await page.keyboard.press('ControlOrMeta+A');
    await page.keyboard.type('1.2');
    await page.keyboard.press('Enter');
    await expect.poll(() => readValue(page, 'L1')).toBe(1.2);
    await page.keyboard.press('Escape');
    await expect(page.locator('.parameter-sheet')).toBeHidden();
    expect(await focused(page)).toBe('button Values');

    // The share dialog is modal: Tab stays inside it; Escape closes it and focus returns to Share (after the Path tool).
    await page.keyboard.press('Tab');
    expect(await focused(page)).toBe('button Path');
    await page.keyboard.press('Tab');
    expect(await focused(page)).toBe('button Share');
    await page.keyboard.press('Enter');
    const dialog = page.getByRole('dialog', { name: 'Share or embed this lab' });
    await expect(dialog).toBeVisible();
    for (let i = 0; i < 14; i++) {
      const inside = await page.evaluate(() => document.activeElement === document.body || document.activeElement?.closest('dialog') !== null);
      expect(inside, `focus ${await focused(page)} stays in the dialog`).toBe(true);
      await page.keyboard.press('Tab');
    }
    await page.keyboard.press('Escape');
    await expect(dialog).toBeHidden();
    expect(await focused(page)).toBe('button Share');
  });

  test('the robot panel pans with arrows, zooms with + and −, and 0 resets the view', async ({ page }) => {
    await open(page, 'robot=five-bar');
    await tabTo(page, '.lab-five-bar .panel-robot');
    const spread = async (): Promise<number> => {
      const a = await handleCentre(page, 'θ1');
      const c = await handleCentre(page, 'θ2');
      return Math.hypot(a.x - c.x, a.y - c.y);
    };
    const home = await handleCentre(page, 'P');
    const gap = await spread();
    await page.keyboard.press('+');
    await settle(page);
    expect(await spread()).toBeCloseTo(gap * 1.25, 0);
    await page.keyboard.press('ArrowLeft');
    await settle(page);
    expect((await handleCentre(page, 'P')).x).toBeGreaterThan(home.x);
    await page.keyboard.press('0');
    await settle(page);
    const back = await handleCentre(page, 'P');
    expect(back.x).toBeCloseTo(home.x, 0);
    expect(back.y).toBeCloseTo(home.y, 0);
    // The legend opens and closes from the keyboard too.
    await tabTo(page, '.lab-five-bar .legend-toggle');
    await page.keyboard.press('Enter');
    await expect(page.locator('.lab-five-bar .legend-list')).toBeVisible();
    await expect(page.locator('.lab-five-bar .legend-list')).toContainText('workspace boundary');
    await page.keyboard.press('Escape');
    await expect(page.locator('.lab-five-bar .legend-list')).toBeHidden();
  });
});

test.describe('the live region says what changed', () => {
  test('five-bar: a keyboard step, then "outside the workspace" when P leaves it @once', async ({ page }) => {
    await open(page, 'robot=five-bar');
    await tabTo(page, '.lab-five-bar [data-handle="θ1"]');
    await page.keyboard.press('ArrowRight');
    await expect(announcer(page)).toContainText('θ1 121.0°, θ2 60.0°');
    await expect(announcer(page)).toContainText('assembly mode +');

    await open(page, 'robot=five-bar&mode=ik');
    await tabTo(page, '.lab-five-bar [data-handle="P"]');
    await leaveWorkspace(page, 'five-bar');
    await expect(announcer(page)).toContainText('Outside the workspace: no real solution.');
  });

  test('3RRR: a keyboard step, then "outside the workspace" when G leaves it @once', async ({ page }) => {
    await open(page, 'robot=3rrr&mode=ik');
    await tabTo(page, '.lab-3rrr [data-handle="G"]');
    await page.keyboard.press('ArrowRight');
    await expect(announcer(page)).toContainText('platform at (1.02, 0.60)');
    await leaveWorkspace(page, '3rrr');
    await expect(announcer(page)).toContainText('Outside the workspace for this orientation: no real solution.');
  });

  test('while dragging it speaks at most every 1.5 s, and again when the drag pauses or ends', async ({ page }) => {
    await open(page, 'robot=five-bar');
    await page.waitForTimeout(600);
    await page.evaluate(() => {
      const w = window as unknown as { __spoken: number[]; __moves: number[] };
      w.__spoken = [];
      w.__moves = [];
      document.addEventListener('pointermove', () => w.__moves.push(performance.now()), true);
      const el = document.querySelector('[data-testid="announcer"]');
      if (el) new MutationObserver(() => w.__spoken.push(performance.now())).observe(el, { childList: true, characterData: true, subtree: true });
    });
    const at = await handleCentre(page, 'θ1');
    await slowDrag(page, at, { x: at.x + 60, y: at.y - 40 }, 60, 50);
    await page.waitForTimeout(700);
    const { spoken, moves } = await page.evaluate(() => {
      const w = window as unknown as { __spoken: number[]; __moves: number[] };
      return { spoken: w.__spoken, moves: w.__moves };
    });
    const lastMove = moves.at(-1) ?? 0;
    expect(moves.length).toBeGreaterThan(30);
    // Something is said during the drag, not only after it.
    expect(spoken.some((t) => t < lastMove)).toBe(true);
    // Each announcement comes at least 1.5 s after the previous one, unless the pointer had rested for the 400 ms settle time
    // (a loaded machine may pause mid-drag; that pause counts as settling).
    for (let i = 1; i < spoken.length; i++) {
      const t = spoken[i] ?? 0;
      const gap = t - (spoken[i - 1] ?? 0);
      const rest = t - Math.max(0, ...moves.filter((m) => m < t));
      expect(gap >= 1450 || rest >= 390, `announcement ${String(i)}: ${gap.toFixed(0)} ms after the previous, ${rest.toFixed(0)} ms after the last move`).toBe(true);
    }
    expect(spoken.at(-1) ?? 0).toBeGreaterThan(lastMove);
    await expect(announcer(page)).toContainText(`θ1 ${formatFixed('en', await readValue(page, 'theta1'), 1)}°`);
  });
});
