// The 3RRR's singularities in the browser (issue 11): p1's type-2 curves in inverse mode, p2's switch to the joint-space slice and its URL key, and the loop around a cusp that changes the assembly without a singularity, checked against the core.
import { expect, test, type Page } from '@playwright/test';
import { threeRRRForward, threeRRRJacobians, type ThreeRRRGeometry } from '../src/core';
import { drag, settle, tap } from './support/gestures';
import { angleGap, handleCentre, rad, readValues, watchConsole } from './support/lab';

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

test('p2 switches to the slice and back; the view is in the URL (view=slice) and a bad value is refused with a notice', async ({ page }) => {
  const errors = watchConsole(page);
  await page.goto('./?robot=3rrr');
  await showSlice(page);
  await expect(page.locator(`${lab} .panel-complex:not(.panel-slice)`)).toBeHidden();
  await expect.poll(() => page.evaluate(() => window.location.search)).toContain('view=slice');
  const slice = page.locator(`${lab} .panel-slice`);
  // The slice's regions are a raster of the count grid under retained curves; the default design's slice has curves.
  await expect(slice.locator('canvas.slice-raster')).toHaveAttribute('width', '128');
  // Computed off the main thread here (a sandboxed frame, which refuses workers, computes it between frames).
  await expect(slice).toHaveAttribute('data-slice-route', 'worker');
  expect(Number((await slice.getAttribute('data-slice'))?.split(' ')[1])).toBeGreaterThan(0);

  await page.reload();
  await expect(page.locator(`${lab} .panel-slice`)).toBeVisible();
  await expect(page.locator(`${lab} .panel-complex:not(.panel-slice)`)).toBeHidden();
  await tapButton(page, `${lab} .panel-slice .p2-switch:not(.cusp-go)`);
  await expect(page.locator(`${lab} .panel-complex:not(.panel-slice)`)).toBeVisible();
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
  await expect(page.locator(`${lab} .branch-line`)).toHaveAttribute('data-root-real', 'true');
  expect(errors).toEqual([]);
});
