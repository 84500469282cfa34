// Issue 13 in the browser: a path made from the robot's posture plays to its end and moves the robot along it, its plot's cursor follows, a path that leaves the workspace is marked there, the CSV export matches the lab, a bad CSV is refused by line and column with the path kept, and a link or a parent page's message carries the path.
import { readFileSync } from 'node:fs';
import AxeBuilder from '@axe-core/playwright';
import { expect, test, type Page } from '@playwright/test';
import { CourseServer, postToLab, received } from './support/coursePage';
import { drag, tap } from './support/gestures';
import { readValue, watchConsole } from './support/lab';

const lab = '.lab:not([hidden])';
const bar = `${lab} .path-bar`;

let errors: string[] = [];
test.beforeEach(({ page }) => {
  errors = watchConsole(page);
});
test.afterEach(() => {
  expect(errors, 'console errors').toEqual([]);
});

async function openPathTool(page: Page): Promise<void> {
  await page.getByRole('button', { name: 'Path', exact: true }).click();
  await expect(page.locator(bar)).toBeVisible();
}

/** The s the path bar stands at (data-s, 4 decimals). */
const barS = async (page: Page): Promise<number> => Number(await page.locator(bar).getAttribute('data-s'));

/** Scrubs to `value` ∈ [0, 1000] (the range's steps) as a keyboard or a finger would: the range's input event. */
async function scrubTo(page: Page, value: number): Promise<void> {
  await page.locator(`${bar} .path-scrub`).fill(String(value));
}

test('a segment from the gripper plays to its end: P moves along it, the plot cursor follows, and the CSV matches the lab', async ({ page }) => {
  await page.goto('./?robot=five-bar&mode=ik');
  await openPathTool(page);
  const x0 = await readValue(page, 'x');
  const y0 = await readValue(page, 'y');
  await page.locator(`${bar} .path-shape`).selectOption('segment');
  await expect(page.locator(bar)).toHaveAttribute('data-samples', '1001');
  // The path starts at the robot (the readout is unchanged) and has its end handle in p1.
  expect(await readValue(page, 'x')).toBeCloseTo(x0, 9);
  await expect(page.locator(`${lab} .panel-robot [data-handle="path end"]`)).toHaveAttribute('data-role', 'drag');
  await page.locator(`${bar} .path-plots-toggle`).click();
  const plot = page.locator(`${lab} .path-plot.chosen, ${lab} .path-plot`).first();
  await expect(plot).toBeVisible();
  const cursor = plot.locator('.path-plot-cursor');
  const before = await cursor.evaluate((el) => el.getBoundingClientRect().x);

  await page.locator(`${bar} .path-speed`).selectOption('4');
  await page.locator(`${bar} .path-play`).click();
  await expect.poll(() => barS(page), { timeout: 8000 }).toBe(1);
  // The segment goes a quarter of the mean bar length to the right: P ends there, y unchanged.
  expect(await readValue(page, 'x')).toBeCloseTo(x0 + 0.6, 6);
  expect(await readValue(page, 'y')).toBeCloseTo(y0, 6);
  const after = await cursor.evaluate((el) => el.getBoundingClientRect().x);
  expect(after - before).toBeGreaterThan(50);

  // Halfway by scrubbing: the robot follows the scrubber.
  await scrubTo(page, 500);
  await expect.poll(() => readValue(page, 'x')).toBeCloseTo(x0 + 0.3, 6);
  // A tap on the plot a quarter of the way along its s axis (44 px left and 8 px right margins) moves the scrubber there.
  const area = await plot.boundingBox();
  if (!area) throw new Error('no plot');
  await tap(page, { x: area.x + 44 + 0.25 * (area.width - 52), y: area.y + area.height / 2 });
  await expect.poll(() => barS(page)).toBeCloseTo(0.25, 2);
  await expect.poll(() => readValue(page, 'x')).toBeCloseTo(x0 + 0.15, 2);

  const download = page.waitForEvent('download');
  await page.locator(`${bar} .path-files > summary`).click();
  await page.locator(`${bar} .path-export-csv`).click();
  const file = await download;
  expect(file.suggestedFilename()).toBe('m-parola-five-bar-path.csv');
  const csv = readFileSync(await file.path(), 'utf8').split('\n');
  expect(csv[0]).toBe('s,x,y,theta1_deg,theta2_deg,assembly_mode,working_modes,reachable,singular,inverse_kappa');
  const first = (csv[1] ?? '').split(',');
  expect(first[0]).toBe('0');
  expect(Number(first[1])).toBeCloseTo(x0, 9);
  expect(Number(first[2])).toBeCloseTo(y0, 9);
  expect(first[6]).toBe('-+');
  expect(csv.length).toBe(1001 + 2);
});

test('a five-bar joint segment has its end handle in p2: dragged, the path and the link follow, and the robot plays to it', async ({ page }) => {
  await page.goto('./?robot=five-bar&mode=fk');
  await openPathTool(page);
  await page.locator(`${bar} .path-shape`).selectOption('joint');
  const end = page.locator(`${lab} .panel-joint [data-handle="path end"]`);
  await expect(end).toHaveAttribute('data-role', 'drag');
  await expect.poll(() => new URL(page.url()).searchParams.get('path')).toBe('joint_120_60_160_20');
  const box = await end.boundingBox();
  if (!box) throw new Error('no path end handle');
  const from = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
  // Down in p2 is a smaller θ2: the end goes to about (160°, 0°).
  await drag(page, from, { x: from.x, y: from.y + 40 });
  await expect.poll(() => new URL(page.url()).searchParams.get('path')).not.toBe('joint_120_60_160_20');
  const value = new URL(page.url()).searchParams.get('path') ?? '';
  const [, , t1End = '', t2End = ''] = value.split('_').slice(1);
  expect(Number(t1End)).toBeCloseTo(160, 6);
  expect(Number(t2End)).toBeLessThan(20);
  await scrubTo(page, 1000);
  await expect.poll(() => readValue(page, 'theta2')).toBeCloseTo(Number(t2End), 6);
});

test('a path that leaves the workspace is marked where it does, and the bar names the event there', async ({ page }) => {
  // From P to the right, out through the outer circle about A1 (x = √(2.4² − 1.846²) ≈ 1.534).
  await page.goto('./?robot=five-bar&mode=ik&x=0.5&y=1.846&path=seg_0.5_1.846_2.5_1.846');
  await expect(page.locator(bar)).toBeVisible();
  await expect(page.locator(bar)).toHaveAttribute('data-events', '1');
  await expect(page.locator(`${lab} .panel-robot [data-legend="path-events"]`)).toBeAttached();
  await scrubTo(page, 500);
  await page.locator(`${bar} .path-step-forward`).click();
  await page.locator(`${bar} .path-step-forward`).click();
  // The step stops at the event, located far finer than a sample.
  await expect(page.locator(bar)).toHaveAttribute('data-event', 'exit');
  const s = await barS(page);
  expect(s).toBeCloseTo((Math.sqrt(2.4 ** 2 - 1.846 ** 2) - 0.5) / 2, 3);
  await expect(page.locator(`${bar} .path-status`)).toContainText('leaves the workspace');
  expect(await readValue(page, 'x')).toBeLessThan(1.535);
});

test('a link with path= restores the path and its handles, and the lab writes it back @once', async ({ page }) => {
  await page.goto('./?robot=five-bar&mode=ik&path=circ_1_1.5_0.5_1.5_1');
  await expect(page.locator(bar)).toHaveAttribute('data-samples', '1001');
  await expect(page.locator(`${lab} .panel-robot [data-handle="path centre"]`)).toHaveAttribute('data-role', 'drag');
  await expect(page.locator(`${lab} .panel-robot [data-handle="path start"]`)).toHaveAttribute('data-role', 'drag');
  // The linked path is where undo starts from: nothing to undo yet.
  await expect(page.locator('.tool-undo')).toBeDisabled();
  // The centre handle moves with the keyboard, and the link follows; undo takes the move back.
  await page.locator(`${lab} .panel-robot [data-handle="path centre"]`).focus();
  await page.keyboard.press('ArrowRight');
  await expect.poll(() => new URL(page.url()).searchParams.get('path')).toBe('circ_1.02_1.5_0.5_1.5_1');
  await page.locator('.tool-undo').click();
  await expect.poll(() => new URL(page.url()).searchParams.get('path')).toBe('circ_1_1.5_0.5_1.5_1');
  // A bad value is refused with a notice, and the path stays.
  await page.goto('./?robot=five-bar&mode=ik&path=circ_1_1.5');
  await expect(page.locator('.app-notices')).toContainText('path=circ_1_1.5 is not a path');
});

test('a bad CSV is refused with its line and column, and the path and posture are kept @once', async ({ page }) => {
  await page.goto('./?robot=five-bar&mode=ik');
  await openPathTool(page);
  await page.locator(`${bar} .path-shape`).selectOption('circle');
  await expect(page.locator(bar)).toHaveAttribute('data-samples', '1001');
  const x = await readValue(page, 'x');
  await page.locator(`${bar} .path-file`).setInputFiles({ name: 'bad.csv', mimeType: 'text/csv', buffer: Buffer.from('s,x,y\n0,0.5,1.8\n0.5,0.6,abc\n') });
  await expect(page.locator(`${bar} .path-status`)).toContainText('line 3, column y: “abc” is not a number');
  await expect(page.locator(bar)).toHaveAttribute('data-samples', '1001');
  expect(await readValue(page, 'x')).toBe(x);
  // A good file of poses plays with the current working modes.
  await page.locator(`${bar} .path-file`).setInputFiles({ name: 'good.csv', mimeType: 'text/csv', buffer: Buffer.from('s,x,y\n0,0.5,1.8\n1,0.7,1.6\n') });
  await expect(page.locator(bar)).toHaveAttribute('data-samples', '2');
  await scrubTo(page, 1000);
  await expect.poll(() => readValue(page, 'x')).toBeCloseTo(0.7, 9);
  // A joint-angle file plays in forward mode (the lab switches to it), with the solution tracked from the current one.
  await page.locator(`${bar} .path-file`).setInputFiles({ name: 'log.csv', mimeType: 'text/csv', buffer: Buffer.from('theta1_deg,theta2_deg\n120,60\n130,50\n140,40\n') });
  await expect(page.locator(bar)).toHaveAttribute('data-samples', '3');
  await expect(page.locator(lab)).toHaveAttribute('data-mode', 'fk');
  await scrubTo(page, 1000);
  await expect.poll(() => readValue(page, 'theta1')).toBeCloseTo(140, 9);
  expect(await readValue(page, 'theta2')).toBeCloseTo(40, 9);
});

test('on a page fixed to one mode (modes=ik), a joint-angle file and a forward link path are refused, not switched to @once', async ({ page }) => {
  await page.goto('./?robot=five-bar&modes=ik');
  await openPathTool(page);
  await page.locator(`${bar} .path-shape`).selectOption('circle');
  await expect(page.locator(bar)).toHaveAttribute('data-samples', '1001');
  await page.locator(`${bar} .path-file`).setInputFiles({ name: 'log.csv', mimeType: 'text/csv', buffer: Buffer.from('theta1_deg,theta2_deg\n120,60\n130,50\n') });
  await expect(page.locator(`${bar} .path-status`)).toContainText('fixed to inverse kinematics');
  await expect(page.locator(lab)).toHaveAttribute('data-mode', 'ik');
  await expect(page.locator(bar)).toHaveAttribute('data-samples', '1001');
  await page.goto('./?robot=five-bar&modes=ik&path=joint_0_90_45_45');
  await expect(page.locator('.notices, [role="alert"]').filter({ hasText: 'fixed to inverse kinematics' }).first()).toBeVisible();
  await expect(page.locator(lab)).toHaveAttribute('data-mode', 'ik');
  // The address is rewritten once the lab has settled, after the notice is shown.
  await expect.poll(() => new URL(page.url()).searchParams.get('path')).toBeNull();
  // A refused link value is corrected, not a step: there is nothing to undo on a page just opened.
  await expect(page.getByRole('button', { name: 'Undo', exact: true })).toBeDisabled();
  await page.goto('./?robot=five-bar&path=bogus');
  await expect(page.locator('.notices, [role="alert"]').filter({ hasText: /path/i }).first()).toBeVisible();
  await expect.poll(() => new URL(page.url()).searchParams.get('path')).toBeNull();
  await expect(page.getByRole('button', { name: 'Undo', exact: true })).toBeDisabled();
});

test('a 3RRR joint segment plays from the current angles, each crank turning 40° @once', async ({ page }) => {
  await page.goto('./?robot=3rrr&mode=fk');
  await openPathTool(page);
  const t1 = await readValue(page, 'theta1');
  const t2 = await readValue(page, 'theta2');
  await page.locator(`${bar} .path-shape`).selectOption('joint');
  await expect(page.locator(bar)).toHaveAttribute('data-samples', '1001');
  await scrubTo(page, 1000);
  await expect.poll(() => readValue(page, 'theta1')).toBeCloseTo(t1 + 40, 6);
  expect(await readValue(page, 'theta2')).toBeCloseTo(t2 - 40, 6);
  await expect.poll(() => new URL(page.url()).searchParams.get('path')).toMatch(/^joint_/);
  // p1 as SVG: drawn again from its layers, so the joint labels (HTML on the page) are texts of the file, with the grid.
  const download = page.waitForEvent('download');
  await page.locator(`${bar} .path-files > summary`).click();
  await page.locator(`${bar} .path-export-svg`).click();
  const svg = readFileSync(await (await download).path(), 'utf8');
  const texts = [...svg.matchAll(/<text[^>]*>([^<]*)<\/text>/g)].map((m) => m[1]);
  for (const label of ['P', 'Q', 'R', 'D', 'E', 'F', 'A', 'B', 'C']) expect(texts).toContain(label);
  expect(svg).not.toContain('NaN');
});

test('axe finds no WCAG A/AA violation with the path bar (its end φ field too), its plots and its File menu open @once', async ({ page }) => {
  // One state: axe takes seconds per run, and the bar is the same code for both robots.
  for (const query of ['robot=3rrr&mode=ik&path=circ_1.4_0.6_1_0.6_1~phi_10_60']) {
    await page.goto(`./?${query}`);
    await expect(page.locator(bar)).toHaveAttribute('data-samples', '1001');
    await page.locator(`${bar} .path-plots-toggle`).click();
    await page.locator(`${bar} .path-files > summary`).click();
    const result = await new AxeBuilder({ page }).withTags(['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa']).analyze();
    expect(result.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(' | ')}`), query).toEqual([]);
  }
});

test.describe('a parent page sets and reads the path @once', () => {
  const course = new CourseServer();
  test.beforeAll(async () => {
    await course.start();
  });
  test.afterAll(() => {
    course.stop();
  });

  test('in a frame sandboxed with allow-scripts only, set-state with a path comes back in the state', async ({ page, baseURL }) => {
    await course.open(page, `${baseURL ?? ''}?robot=five-bar&embed=1&parent=${course.origin}`, 'sandbox="allow-scripts"');
    await expect.poll(async () => (await received(page)).map((m) => m.type)).toContain('ready');
    await postToLab(page, { source: 'm-parola', version: 1, type: 'set-state', state: { mode: 'ik', x: 0.5, y: 1.8, path: 'seg_0.5_1.8_1_1.6' } });
    const frame = page.frameLocator('#lab');
    await expect(frame.locator('.path-bar')).toHaveAttribute('data-samples', '1001');
    await postToLab(page, { source: 'm-parola', version: 1, type: 'get-state' });
    await expect
      .poll(async () => (await received(page)).filter((m) => m.type === 'state').some((m) => (m.query ?? '').includes('path=seg_0.5_1.8_1_1.6')))
      .toBe(true);
    // Downloads are blocked in this frame: the CSV comes in a dialog, to copy.
    await frame.locator('.path-files > summary').click();
    await frame.locator('.path-export-csv').click();
    await expect(frame.locator('dialog.path-dialog textarea')).toHaveValue(/^s,x,y,theta1_deg,theta2_deg,assembly_mode,working_modes,reachable,singular,inverse_kappa\n0,0\.5,1\.8,/);
  });
});

test('a link keeps the scrubber where it was (at=): reopened, the bar stands at the same s and the robot at the same posture; a bad at is said @once', async ({ page }) => {
  await page.goto('./?robot=five-bar&mode=ik&x=0.5&y=1.85&path=seg_0.5_1.85_1_1.2');
  await expect(page.locator(bar)).toHaveAttribute('data-samples', '1001');
  await scrubTo(page, 500);
  await expect.poll(() => barS(page)).toBeCloseTo(0.5, 4);
  await expect.poll(() => new URL(page.url()).searchParams.get('at')).toBe('0.5');
  const theta = [await readValue(page, 'theta1'), await readValue(page, 'theta2')];
  await page.goto(page.url());
  await expect(page.locator(bar)).toHaveAttribute('data-samples', '1001');
  await expect.poll(() => barS(page)).toBeCloseTo(0.5, 4);
  expect(await readValue(page, 'theta1')).toBeCloseTo(theta[0] ?? Number.NaN, 9);
  expect(await readValue(page, 'theta2')).toBeCloseTo(theta[1] ?? Number.NaN, 9);
  // Back to the start: the link no longer says at.
  await scrubTo(page, 0);
  await expect.poll(() => new URL(page.url()).searchParams.get('at')).toBeNull();
  await page.goto('./?robot=five-bar&mode=ik&path=seg_0.5_1.85_1_1.2&at=2');
  await expect(page.locator('.notices, [role="alert"]').filter({ hasText: 'at=2 is outside 0…1' }).first()).toBeVisible();
  await expect(page.locator(bar)).toHaveAttribute('data-samples', '1001');
  expect(await barS(page)).toBe(0);
});
