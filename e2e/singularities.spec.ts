// The 3RRR's singularities in the browser (issue 11): p1's type-2 curves in inverse mode, p2's switch to the joint-space slice and its URL key, and the loop around a cusp that changes the assembly without a singularity, checked against the core.
import { expect, test, type Page } from '@playwright/test';
import { threeRRRCusps, threeRRRForward, threeRRRJacobians, threeRRRJointSingularCurves, type ThreeRRRGeometry } from '../src/core';
import { THREE_RRR_PRESETS } from '../src/robots/threeRRR/model/threeRRRPresets';
import { drag, settle, tap } from './support/gestures';
import { angleGap, differingShare, handleCentre, rad, readValues, watchConsole } from './support/lab';

const lab = '.lab:not([hidden])';
const GEOMETRY_KEYS = ['Qx', 'Rx', 'Ry', 'h', 'a1', 'b1', 'a2', 'b2', 'a3', 'b3'] as const;

async function tapButton(page: Page, selector: string): Promise<void> {
  const box = await page.locator(selector).boundingBox();
  expect(box, `${selector} is on screen`).not.toBeNull();
  if (box) await tap(page, { x: box.x + box.width / 2, y: box.y + box.height / 2 });
}

async function showSlice(page: Page): Promise<void> {
  await tapButton(page, `${lab} .panel-complex:not(.panel-slice) .p2-switch`);
  await expect(page.locator(`${lab} .panel-slice`)).toBeVisible();
  await expect(page.locator(`${lab} .panel-slice`)).toHaveAttribute('data-slice', /^ready/, { timeout: 15_000 });
}

test('inverse mode draws the type-2 curves red dashed on p1, and they follow φ', async ({ page }) => {
  const errors = watchConsole(page);
  await page.goto('./?robot=3rrr&mode=ik');
  const robot = page.locator(`${lab} .panel-robot`);
  await expect(robot).toHaveAttribute('data-task-curves', /^[1-9]/);
  const dashed = robot.locator('svg path[stroke="#c62828"][stroke-dasharray]');
  await expect(dashed.first()).toBeAttached();
  const before = await dashed.first().getAttribute('d');
  // A typed φ through the link: the curves are those of the new orientation.
  await page.goto('./?robot=3rrr&mode=ik&phi=40');
  await expect(robot).toHaveAttribute('data-task-curves', /^[1-9]/);
  expect(await robot.locator('svg path[stroke="#c62828"][stroke-dasharray]').first().getAttribute('d')).not.toBe(before);
  expect(errors).toEqual([]);
});

test('the type-2 curves are solved in a worker, and where none can start, on the main thread: the same curves', async ({ page }) => {
  const errors = watchConsole(page);
  const url = './?robot=3rrr&mode=ik&phi=25';
  const robot = page.locator(`${lab} .panel-robot`);
  const dashed = robot.locator('svg path[stroke="#c62828"][stroke-dasharray]');
  const drawn = async (): Promise<{ count: string | null; d: string | null }> => {
    await expect(robot).toHaveAttribute('data-task-curves', /^[1-9]/);
    return { count: await robot.getAttribute('data-task-curves'), d: await dashed.first().getAttribute('d') };
  };
  await page.goto(url);
  await expect(robot).toHaveAttribute('data-task-curves-route', 'worker');
  const inWorker = await drawn();
  await page.addInitScript(() => {
    // What an opaque-origin frame does: new Worker throws.
    (window as unknown as { Worker: unknown }).Worker = function refused(): never {
      throw new DOMException('workers are not allowed here', 'SecurityError');
    };
  });
  await page.goto(url);
  await expect(robot).toHaveAttribute('data-task-curves-route', 'main');
  expect(await drawn()).toEqual(inWorker);
  expect(errors).toEqual([]);
});

/** True where p2 has room for the slice and the complex plane at once (slicePart.ts BOTH_VIEWS: a desktop, ≥ 900 × 700). */
function roomForBoth(page: Page): boolean {
  const size = page.viewportSize();
  return size !== null && size.width >= 900 && size.height >= 700;
}

/** With the slice shown: the complex plane stays above it where there is room (its own switch then hidden), else it gives way. */
async function expectComplexWithSlice(page: Page): Promise<void> {
  const complex = page.locator(`${lab} .panel-complex:not(.panel-slice)`);
  if (roomForBoth(page)) {
    await expect(complex).toBeVisible();
    await expect(complex.locator('.p2-switch')).toBeHidden();
  } else await expect(complex).toBeHidden();
}

test('p2 switches to the slice and back; the view is in the URL (view=slice) and a bad value is refused with a notice', async ({ page }) => {
  const errors = watchConsole(page);
  await page.goto('./?robot=3rrr');
  await showSlice(page);
  await expectComplexWithSlice(page);
  await expect.poll(() => page.evaluate(() => window.location.search)).toContain('view=slice');
  const slice = page.locator(`${lab} .panel-slice`);
  // The slice's regions are a raster of the count grid under retained curves; the default design's slice has curves.
  await expect(slice.locator('canvas.slice-raster')).toHaveAttribute('width', '128');
  // ...and it is seen: hiding it changes the panel (its pale shades differ little from the background; a raster under
  // the grid's background would change nothing).
  const shown = await slice.screenshot();
  const style = await page.addStyleTag({ content: '.slice-raster { visibility: hidden; }' });
  expect(await differingShare(page, shown, await slice.screenshot())).toBeGreaterThan(0.02);
  await style.evaluate((el) => { (el as HTMLElement).remove(); });
  // Computed off the main thread here (a sandboxed frame, which refuses workers, computes it between frames).
  await expect(slice).toHaveAttribute('data-slice-route', 'worker');
  expect(Number((await slice.getAttribute('data-slice'))?.split(' ')[1])).toBeGreaterThan(0);

  await page.reload();
  await expect(page.locator(`${lab} .panel-slice`)).toBeVisible();
  await expectComplexWithSlice(page);
  await tapButton(page, `${lab} .panel-slice .p2-switch:not(.cusp-go)`);
  await expect(page.locator(`${lab} .panel-complex:not(.panel-slice)`)).toBeVisible();
  await expect(page.locator(`${lab} .panel-slice`)).toBeHidden();
  await expect.poll(() => page.evaluate(() => window.location.search)).not.toContain('view=');

  await page.goto('./?robot=3rrr&view=plane');
  await expect(page.locator('.app-notices')).toContainText('view=plane');
  await expect(page.locator(`${lab} .panel-complex:not(.panel-slice)`)).toBeVisible();
  expect(errors).toEqual([]);
});

test('dragging the point of the slice turns both cranks, θ3 stays, and the robot follows a real forward solution', async ({ page }) => {
  const errors = watchConsole(page);
  await page.goto('./?robot=3rrr&view=slice');
  await expect(page.locator(`${lab} .panel-slice`)).toHaveAttribute('data-slice', /^ready/, { timeout: 15_000 });
  const before = await readValues(page, ['theta1', 'theta2', 'theta3']);
  const from = await handleCentre(page, 'θ1θ2');
  await drag(page, from, { x: from.x + 12, y: from.y + 10 }, 6);
  const after = await readValues(page, ['theta1', 'theta2', 'theta3', 'x', 'y', 'phi']);
  // Right in the panel is +θ1, down is −θ2.
  expect(after.theta1).toBeGreaterThan(before.theta1 + 1);
  expect(after.theta2).toBeLessThan(before.theta2 - 1);
  expect(after.theta3).toBe(before.theta3);
  const g: ThreeRRRGeometry = await readValues(page, GEOMETRY_KEYS);
  const roots = threeRRRForward(g, [rad(after.theta1), rad(after.theta2), rad(after.theta3)]).filter((r) => r.real);
  expect(Math.min(...roots.map((r) => Math.hypot(r.pose.x - after.x, r.pose.y - after.y) + rad(angleGap(r.pose.phi * (180 / Math.PI), after.phi))))).toBeLessThan(1e-8);
  expect(errors).toEqual([]);
});

type Sample = { theta1: number; theta2: number; theta3: number; x: number; y: number; phi: number; real: string };

test('going around the cusp turns the robot into another real solution at the same angles, real and non-singular all along', async ({ page }) => {
  test.setTimeout(60_000);
  const errors = watchConsole(page);
  await page.goto('./?robot=3rrr&preset=cusp');
  await showSlice(page);
  const g: ThreeRRRGeometry = await readValues(page, GEOMETRY_KEYS);
  const start = await readValues(page, ['theta1', 'theta2', 'theta3', 'phi']);
  // Every readout the lab shows during the loop, read by the test itself (not the lab's own verdict).
  await page.evaluate(() => {
    const samples: Sample[] = [];
    (window as unknown as { samples: Sample[] }).samples = samples;
    const value = (p: string): number => Number(document.querySelector(`.lab:not([hidden]) [data-param="${p}"]`)?.getAttribute('data-value'));
    const record = (): void => {
      const real = document.querySelector('.lab:not([hidden]) .branch-line')?.getAttribute('data-root-real') ?? '';
      samples.push({ theta1: value('theta1'), theta2: value('theta2'), theta3: value('theta3'), x: value('x'), y: value('y'), phi: value('phi'), real });
    };
    new MutationObserver(record).observe(document.querySelector('.lab:not([hidden]) .readout') as Element, { subtree: true, attributes: true, attributeFilter: ['data-value'] });
  });
  await tapButton(page, `${lab} .panel-slice .cusp-go`);
  await expect(page.locator(`${lab} .panel-slice`)).toHaveAttribute('data-cusp-run', 'done', { timeout: 30_000 });
  await settle(page);
  const samples = await page.evaluate(() => (window as unknown as { samples: Sample[] }).samples);
  expect(samples.length).toBeGreaterThan(40);
  let minType2 = Infinity;
  for (const s of samples) {
    if (!Number.isFinite(s.phi)) continue;
    expect(s.real, `real at θ = (${String(s.theta1)}, ${String(s.theta2)})`).toBe('true');
    const theta: [number, number, number] = [rad(s.theta1), rad(s.theta2), rad(s.theta3)];
    minType2 = Math.min(minType2, Math.abs(threeRRRJacobians(g, theta, { x: s.x, y: s.y, phi: rad(s.phi) }).type2));
  }
  expect(minType2).toBeGreaterThanOrEqual(1e-3);
  const end = await readValues(page, ['theta1', 'theta2', 'theta3', 'x', 'y', 'phi']);
  // Same angles, another real forward solution.
  expect(angleGap(end.theta1, start.theta1)).toBeLessThan(1e-6);
  expect(angleGap(end.theta2, start.theta2)).toBeLessThan(1e-6);
  expect(angleGap(end.theta3, start.theta3)).toBeLessThan(1e-9);
  expect(angleGap(end.phi, start.phi)).toBeGreaterThan(10);
  const roots = threeRRRForward(g, [rad(end.theta1), rad(end.theta2), rad(end.theta3)]).filter((r) => r.real);
  expect(Math.min(...roots.map((r) => Math.hypot(r.pose.x - end.x, r.pose.y - end.y) + rad(angleGap(r.pose.phi * (180 / Math.PI), end.phi))))).toBeLessThan(1e-8);
  await expect(page.locator(`${lab} .notice`)).toContainText('two other solutions');
  // The whole message can be read: the notice ends inside p1, not cut off by its lower edge.
  const noticeBox = await page.locator(`${lab} .notice`).boundingBox();
  const p1Box = await page.locator(`${lab} .panel-robot`).boundingBox();
  if (!noticeBox || !p1Box) throw new Error('no notice or p1');
  expect(noticeBox.y + noticeBox.height).toBeLessThanOrEqual(p1Box.y + p1Box.height + 1);
  // Nor does it hide the platform's centre G, the new assembly the student is to look at.
  const gripper = await handleCentre(page, 'G');
  const underNotice = gripper.x >= noticeBox.x && gripper.x <= noticeBox.x + noticeBox.width && gripper.y >= noticeBox.y && gripper.y <= noticeBox.y + noticeBox.height;
  expect(underNotice, 'G under the notice').toBe(false);
  await expect(page.locator(`${lab} .branch-line`)).toHaveAttribute('data-root-real', 'true');
  await expectSwapShown(page, start.phi, end.phi);
  expect(errors).toEqual([]);
});

/** A root disc's centre (page px), its number and its φ as its handle says it ("root 2: φ = −61.4°, real"). */
async function rootDiscs(page: Page): Promise<{ slot: number; x: number; y: number; phi: number; real: boolean }[]> {
  const discs = [];
  for (let slot = 1; slot <= 6; slot++) {
    const h = page.locator(`${lab} [data-handle="root${String(slot)}"]`);
    const label = (await h.getAttribute('aria-label')) ?? '';
    const m = /φ = ([−-]?[\d.]+)°/.exec(label);
    const c = await handleCentre(page, `root${String(slot)}`);
    discs.push({ slot, x: c.x, y: c.y, phi: m ? Number((m[1] ?? '').replace('−', '-')) : NaN, real: label.includes('real') });
  }
  return discs;
}

/**
 * After the loop the complex plane is on screen (with the slice where the screen has room for both: a desktop) and
 * shows the swap: "after" by the tracked root's disc (the black square), "before" by the disc of the real root now
 * where the tracked one started: another solution.
 */
async function expectSwapShown(page: Page, startPhi: number, endPhi: number): Promise<void> {
  const complex = page.locator(`${lab} .panel-complex:not(.panel-slice)`);
  const slice = page.locator(`${lab} .panel-slice`);
  await expect(complex).toBeVisible();
  if (roomForBoth(page)) await expect(slice).toBeVisible();
  else await expect(slice).toBeHidden();
  const before = complex.getByText('before', { exact: true });
  const after = complex.getByText('after', { exact: true });
  await expect(before).toHaveCount(1);
  await expect(after).toHaveCount(1);
  const endRoot = Number(await slice.getAttribute('data-cusp-end-root'));
  const discs = await rootDiscs(page);
  const tracked = discs.find((d) => d.slot === endRoot);
  const there = discs.find((d) => d.real && d.slot !== endRoot && angleGap(d.phi, startPhi) < 0.15);
  expect(tracked && angleGap(tracked.phi, endPhi)).toBeLessThan(0.15);
  expect(there, `a real root now at the start φ ${String(startPhi)}°`).toBeDefined();
  // Each label within a disc's reach of its disc (labels sit above, pushed outward), nearer its own disc than the other.
  const gap = (box: { x: number; y: number; width: number; height: number } | null, d: { x: number; y: number } | undefined): number =>
    box && d ? Math.hypot(Math.max(box.x - d.x, 0, d.x - box.x - box.width), Math.max(box.y - d.y, 0, d.y - box.y - box.height)) : Infinity;
  const afterBox = await after.boundingBox();
  const beforeBox = await before.boundingBox();
  expect(gap(afterBox, tracked)).toBeLessThan(40);
  expect(gap(beforeBox, there)).toBeLessThan(40);
}

test('where no worker can start (as in a sandboxed frame), the slice is computed between frames a few ms at a time and has every curve and cusp', async ({ page }) => {
  test.setTimeout(60_000);
  const errors = watchConsole(page);
  await page.addInitScript(() => {
    // What an opaque-origin frame does: new Worker throws.
    (window as unknown as { Worker: unknown }).Worker = function refused(): never {
      throw new DOMException('workers are not allowed here', 'SecurityError');
    };
  });
  await page.goto('./?robot=3rrr&preset=cusp');
  await showSlice(page);
  const slice = page.locator(`${lab} .panel-slice`);
  await expect(slice).toHaveAttribute('data-slice-route', 'frames');
  const preset = THREE_RRR_PRESETS.find((p) => p.id === 'cusp');
  if (!preset) throw new Error('no cusp preset');
  const { geometry, theta } = preset.state;
  const curves = threeRRRJointSingularCurves(geometry, theta[2]).length;
  const cusps = threeRRRCusps(geometry, theta[2]).length;
  await expect(slice).toHaveAttribute('data-slice', `ready ${String(curves)} ${String(cusps)}`);
  // The longest slice the page spent, recorded by the page (4 ms budgets; on a loaded machine a slice can be paused).
  expect(Number(await slice.getAttribute('data-slice-max-ms'))).toBeGreaterThan(0);
  expect(errors).toEqual([]);
});
