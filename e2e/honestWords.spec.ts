// Issue 10 §4, §5 (sandbox), §8: share links that open cleanly, the Values sheet in a sandboxed frame, and pictures and words that say only what is true.
import { expect, test, type FrameLocator, type Locator, type Page } from '@playwright/test';
import { CourseServer, postToLab, received } from './support/coursePage';
import { settle, tap } from './support/gestures';
import { colourPixels, handleCentre, readValue, readValues, watchConsole } from './support/lab';

let errors: string[] = [];
test.beforeEach(({ page }) => {
  errors = watchConsole(page);
});
test.afterEach(() => {
  expect(errors, 'console errors').toEqual([]);
});

async function open(page: Page, query: string): Promise<void> {
  await page.goto(`./?${query}`);
  await expect(page.locator('.lab:not([hidden]) [data-param="L1"], .lab:not([hidden]) [data-param="a1"]').first()).toHaveAttribute('data-value', /\d/);
  await settle(page);
}

const notice = (page: Page): Locator => page.locator('.lab:not([hidden]) .notice');

/** Types `text` into the sheet's row `key` and presses Enter; returns the row's message. */
async function typeValue(page: Page | FrameLocator, key: string, text: string): Promise<string> {
  const input = page.locator(`.parameter-sheet input[data-param="${key}"]`);
  await input.fill(text);
  await input.press('Enter');
  const message = page.locator(`#sheet-${key}-message`);
  await expect(message).not.toBeEmpty();
  return (await message.textContent()) ?? '';
}

async function openSheet(page: Page, name = 'Values'): Promise<void> {
  await page.getByRole('button', { name, exact: true }).click();
  await expect(page.locator('.parameter-sheet')).toBeVisible();
  // Wait for the expression parser, so every value below is read by mathjs.
  await expect(page.locator('.sheet-status')).toHaveText('');
}

test.describe('Share builds links that open cleanly (§4)', () => {
  for (const [query, modes, keys] of [
    ['robot=five-bar', 'ik', ['x', 'y']],
    ['robot=3rrr&mode=ik', 'fk', ['theta1', 'theta2', 'theta3']],
  ] as const) {
    test(`from ${query}, "${modes} only" writes a link in that mode, which opens without a notice and as drawn`, async ({ page }) => {
    await open(page, query);
    // The posture on screen, which the one-mode lab must open in.
    const before = await readValues(page, keys);
    await page.getByRole('button', { name: 'Share' }).click();
    const dialog = page.getByRole('dialog', { name: 'Share or embed this lab' });
    await dialog.getByLabel('Lab alone (for an iframe)').check();
    await dialog.getByLabel('Modes').selectOption(modes);
    const link = new URL(await dialog.getByLabel('Link', { exact: true }).inputValue());
    expect(link.searchParams.get('modes')).toBe(modes);
    expect(link.searchParams.get('mode')).toBe(modes);
    await page.goto(link.toString());
    await expect(page.locator('.lab:not([hidden])')).toHaveAttribute('data-mode', modes);
    await settle(page);
    await expect(page.locator('.app-notices')).toBeHidden();
    const after = await readValues(page, keys);
    for (const key of keys) expect(after[key], key).toBeCloseTo(before[key], 6);
    });
  }

  test('an origin the dialog cannot use is named, not dropped without a word', async ({ page }) => {
    await open(page, 'robot=five-bar');
    await page.getByRole('button', { name: 'Share' }).click();
    const dialog = page.getByRole('dialog', { name: 'Share or embed this lab' });
    const field = dialog.getByLabel('Trusted parent origins (for postMessage), comma-separated');
    await field.fill('lms.example.edu, https://ok.example.org');
    const warning = dialog.getByText(/lms\.example\.edu/);
    await expect(warning).toBeVisible();
    await expect(warning).toContainText('https://');
    expect(new URL(await dialog.getByLabel('Link', { exact: true }).inputValue()).searchParams.get('parent')).toBe('https://ok.example.org');
    await field.fill('https://ok.example.org');
    await expect(warning).toBeHidden();
  });
});

test.describe('framed by a course page on another origin (§5 sandbox, §8 postMessage)', () => {
  const course = new CourseServer();
  test.beforeAll(async () => {
    await course.start();
  });
  test.afterAll(() => {
    course.stop();
  });

  test('in an iframe sandboxed with allow-scripts only, the Values sheet sets values with Enter and with Set', async ({ page, baseURL }) => {
    await course.open(page, `${baseURL ?? ''}?robot=five-bar`, 'sandbox="allow-scripts"');
    const lab = page.frameLocator('#lab');
    await expect(lab.locator('[data-param="theta1"]')).toHaveText('120.0');
    await lab.getByRole('button', { name: 'Values', exact: true }).click();
    expect(await typeValue(lab, 'L1', '1.1')).toContain('L1 set to');
    await expect(lab.locator('.readout [data-param="L1"]')).toHaveAttribute('data-value', '1.1');
    await lab.locator('.parameter-sheet input[data-param="t1"]').fill('100');
    await lab.getByRole('button', { name: 'Set θ1' }).click();
    await expect(lab.locator('#sheet-t1-message')).toContainText('θ1 set to');
    await expect(lab.locator('[data-param="theta1"]')).toHaveText('100.0');
    // The expression parser is a lazy part loaded as a classic script, which an opaque origin may load without CORS.
    await expect(lab.locator('.sheet-status')).toBeEmpty();
    expect(await typeValue(lab, 't2', 'acos(0.5)')).toContain('θ2 set to 60.00°');
  });

  test('in an iframe sandboxed with allow-scripts only, Share opens its dialog (a lazy part)', async ({ page, baseURL }) => {
    await course.open(page, `${baseURL ?? ''}?robot=five-bar`, 'sandbox="allow-scripts"');
    const lab = page.frameLocator('#lab');
    await lab.getByRole('button', { name: 'Share' }).click();
    await expect(lab.getByRole('dialog', { name: 'Share or embed this lab' })).toBeVisible();
    await expect(lab.getByRole('dialog').locator('input, textarea').first()).toBeVisible();
  });

  test.describe('postMessage @once', () => {
    const labUrl = (baseURL: string | undefined): string => `${baseURL ?? ''}?robot=five-bar&embed=1&parent=${course.origin}`;
    const result = async (page: Page, count: number): Promise<{ ok?: boolean; reachable?: boolean; notices?: string[] }> => {
      await expect.poll(async () => (await received(page)).filter((m) => m.type === 'set-state-result').length).toBe(count);
      return (await received(page)).filter((m) => m.type === 'set-state-result')[count - 1] ?? {};
    };

    test('a version given as a string is told it must be the number 1', async ({ page, baseURL }) => {
      await course.open(page, labUrl(baseURL));
      await expect.poll(async () => (await received(page)).map((m) => m.type)).toContain('ready');
      await postToLab(page, { source: 'm-parola', version: '1', type: 'set-state', state: { t1: 100 } });
      expect((await result(page, 1)).notices).toEqual(['version must be the number 1']);
    });

    test('set-state-result says whether the resulting posture is reachable', async ({ page, baseURL }) => {
      await course.open(page, labUrl(baseURL));
      await expect.poll(async () => (await received(page)).map((m) => m.type)).toContain('ready');
      // The elbows are 3 apart at (180°, 0°), beyond L2 + L3 = 2.8: taken, and drawn broken.
      await postToLab(page, { source: 'm-parola', version: 1, type: 'set-state', state: { t1: 180, t2: 0 } });
      expect(await result(page, 1)).toMatchObject({ ok: true, reachable: false });
      await postToLab(page, { source: 'm-parola', version: 1, type: 'set-state', state: { t1: 120, t2: 60 } });
      expect(await result(page, 2)).toMatchObject({ ok: true, reachable: true });
    });

    test('a get-state request is answered with a state message', async ({ page, baseURL }) => {
      await course.open(page, labUrl(baseURL));
      await expect.poll(async () => (await received(page)).map((m) => m.type)).toContain('ready');
      const ready = (await received(page)).find((m) => m.type === 'ready');
      expect((await received(page)).filter((m) => m.type === 'state')).toEqual([]);
      await postToLab(page, { source: 'm-parola', version: 1, type: 'get-state' });
      await expect.poll(async () => (await received(page)).filter((m) => m.type === 'state').length).toBe(1);
      const state = (await received(page)).find((m) => m.type === 'state');
      expect(state).toMatchObject({ source: 'm-parola', version: 1, type: 'state', robot: 'five-bar', query: ready?.query });
    });
  });
});

test.describe('honest pictures (§8)', () => {
  /** Pixels of the input yellow (#f5c400) in a screenshot of p2 (whatever draws it: canvas or SVG). */
  const yellowPixels = async (page: Page): Promise<number> =>
    colourPixels(page, await page.locator('.lab:not([hidden]) .panel-joint').screenshot(), [245, 196, 0], [12, 12, 40]);

  test('five-bar inverse mode with no solution shows no yellow point in p2', async ({ page }) => {
    await open(page, 'robot=five-bar&mode=ik');
    // The detector sees the point when there is a solution...
    expect(await yellowPixels(page)).toBeGreaterThan(20);
    await open(page, 'robot=five-bar&mode=ik&x=3&y=3');
    await expect(notice(page)).toBeVisible();
    // ...and none without one, neither drawn nor as a handle over the panel.
    expect(await yellowPixels(page)).toBe(0);
    const panel = await page.locator('.lab:not([hidden]) .panel-joint').boundingBox();
    const handle = await page.locator('[data-handle="θ1θ2"]').boundingBox();
    if (!panel || !handle) throw new Error('missing boxes');
    const inside = handle.x + handle.width > panel.x && handle.x < panel.x + panel.width && handle.y + handle.height > panel.y && handle.y < panel.y + panel.height;
    expect(inside).toBe(false);
  });

  test('forward mode with the loop open: a tap on P does not flip the hidden assembly mode', async ({ page }) => {
    await open(page, 'robot=five-bar&t1=180&t2=0');
    await expect(notice(page)).toBeVisible();
    await tap(page, await handleCentre(page, 'P'));
    await page.waitForTimeout(400);
    // The URL follows the lab; a "+" in it is the sign (URLSearchParams would read it as a space).
    expect(page.url()).toMatch(/[?&]asm=\+(&|$)/);
    // Turned back to where it closes, the robot is in the assembly mode it had.
    await openSheet(page);
    expect(await typeValue(page, 't1', '120')).toContain('set to');
    expect(await typeValue(page, 't2', '60')).toContain('set to');
    await expect(page.locator('.lab:not([hidden]) .branch-line')).toHaveAttribute('data-assembly-mode', '+');
  });
});

test.describe('honest words (§8)', () => {
  test('"beyond a red singular curve" only where the θ1θ2 plane has one', async ({ page }) => {
    await open(page, 'robot=five-bar&b=10&L1=0.05&L2=0.05&L3=0.05&L4=0.05');
    await expect(notice(page)).toContainText('No real solution');
    await expect(notice(page)).not.toContainText('red singular curve');
    await open(page, 'robot=five-bar&t1=180&t2=0');
    await expect(notice(page)).toContainText('beyond a red singular curve');
  });

  for (const [query, sentence] of [
    ['robot=five-bar&mode=ik&x=3&y=3', 'Neither chain can reach P.'],
    ['robot=3rrr&mode=ik&x=30&y=30', 'None of the three chains can reach the platform.'],
  ] as const) {
    test(`${query}: "${sentence}"`, async ({ page }) => {
      await open(page, query);
      await expect(notice(page)).toContainText(sentence);
      await expect(notice(page)).not.toContainText('cannot reach');
    });
  }

  test('a bad assembly mode in a link is refused in plain words', async ({ page }) => {
    await open(page, 'robot=five-bar&asm=x');
    await expect(page.locator('.app-notices')).toContainText('asm=x must be + or -');
    await expect(page.locator('.app-notices')).not.toContainText('sign(s)');
  });
});

test.describe('the Values sheet in words (§8)', () => {
  test('refusals name the row, success shows the unit, once', async ({ page }) => {
    await open(page, 'robot=five-bar');
    await openSheet(page);
    const refused = await typeValue(page, 't2', '400');
    expect(refused).toContain('θ2=400');
    expect(refused).not.toContain('t2=');
    expect(await typeValue(page, 't1', '45')).toBe('θ1 set to 45.00°.');
    // Said once on screen (the row), not again in the sheet's status line.
    await expect(page.locator('.parameter-sheet').getByText('θ1 set to 45.00°.')).toHaveCount(1);
    expect(await typeValue(page, 'L1', '1.25')).toBe('L1 set to 1.2500.');
  });

  test('a refusal in the 3RRR names φ, not phi', async ({ page }) => {
    await open(page, 'robot=3rrr&mode=ik');
    await openSheet(page);
    const refused = await typeValue(page, 'phi', '400');
    expect(refused).toContain('φ=400');
    expect(refused).not.toContain('phi');
  });

  test('a long valid expression is refused for its length, saying the limit', async ({ page }) => {
    await open(page, 'robot=five-bar');
    await openSheet(page);
    const before = await readValue(page, 'L1');
    const message = await typeValue(page, 'L1', `${'1+'.repeat(120)}1`);
    expect(message).toContain('at most 200 characters');
    expect(message).not.toContain('not an expression');
    expect(await readValue(page, 'L1')).toBe(before);
  });

  test('an angle is read in radians when it mentions pi or tau or calls an inverse trigonometric function, else in degrees', async ({ page }) => {
    await open(page, 'robot=five-bar');
    await openSheet(page);
    for (const [typed, degrees] of [
      ['acos(0.5)', 60],
      ['atan2(1, 1)', 45],
      ['tau/6', 60],
      ['100', 100],
    ] as const) {
      expect(await typeValue(page, 't1', typed)).toContain('set to');
      await settle(page);
      expect(await readValue(page, 'theta1'), typed).toBeCloseTo(degrees, 9);
    }
  });

  test('Spanish hints write decimals with a comma', async ({ page }) => {
    await open(page, 'robot=five-bar&lang=es');
    await openSheet(page, 'Valores');
    await expect(page.locator('.sheet-hint')).toContainText('1,2');
    await expect(page.locator('.sheet-hint')).not.toContainText('1.2');
    const empty = await typeValue(page, 'L1', '');
    expect(empty).toContain('1,2');
    expect(empty).not.toContain('1.2');
  });
});
