// The 3-RPR's p2 driven by real input (touch on a phone): a root tapped in the complex φ plane is shown, the slice (ρ1, ρ2) at ρ3 is dragged, and Go around the cusp takes the robot to another real assembly at the same leg lengths — each step checked with the core (real, non-singular, det A of one sign), one Undo putting it back.
import { expect, test, type Page } from '@playwright/test';
import { threeRPRConditionNumber, threeRPRForward, threeRPRJacobians, type ThreeRPRGeometry } from '../src/core';
import { THREE_RPR_PRESETS } from '../src/core/threeRPR/presets';
import { drag, settle, tap } from './support/gestures';
import { angleGap, deg, handleCentre, rad, readValues, watchConsole } from './support/lab';

const lab = '.lab:not([hidden])';
const slice = `${lab} .panel-slice`;
const GEOMETRY_KEYS = ['A2x', 'A3x', 'A3y', 'd1', 'd2', 'd3', 'rmin', 'rmax'] as const;
const POSTURE_KEYS = ['rho1', 'rho2', 'rho3', 'x', 'y', 'phi'] as const;
const cusp = THREE_RPR_PRESETS.find((p) => p.id === 'cusp');
if (!cusp) throw new Error('no cusp preset');

async function tapButton(page: Page, selector: string): Promise<void> {
  const box = await page.locator(selector).boundingBox();
  expect(box, `${selector} is on screen`).not.toBeNull();
  if (box) await tap(page, { x: box.x + box.width / 2, y: box.y + box.height / 2 }, false);
}

/** The shown pose (readout, degrees) is a real root of threeRPRForward at the shown leg lengths; returns that root's gap. */
function poseGap(g: ThreeRPRGeometry, v: Record<(typeof POSTURE_KEYS)[number], number>): number {
  const roots = threeRPRForward(g, [v.rho1, v.rho2, v.rho3]).filter((r) => r.real);
  return Math.min(Infinity, ...roots.map((r) => Math.hypot(r.pose.x - v.x, r.pose.y - v.y) + rad(angleGap(deg(r.pose.phi), v.phi))));
}

type Sample = Record<(typeof POSTURE_KEYS)[number], number> & { root: string; real: string };

/** Records every readout refresh during the run (the lab's own display, read by the test). */
async function recordSamples(page: Page): Promise<void> {
  await page.evaluate((keys) => {
    const samples: Record<string, number | string>[] = [];
    (window as unknown as { samples: typeof samples }).samples = samples;
    const value = (p: string): number => Number(document.querySelector(`.lab:not([hidden]) [data-param="${p}"]`)?.getAttribute('data-value'));
    const record = (): void => {
      const branch = document.querySelector('.lab:not([hidden]) .branch-line');
      const s: Record<string, number | string> = { root: branch?.getAttribute('data-root') ?? '', real: branch?.getAttribute('data-root-real') ?? '' };
      for (const k of keys) s[k] = value(k);
      samples.push(s);
    };
    new MutationObserver(record).observe(document.querySelector('.lab:not([hidden]) .readout') as Element, { subtree: true, attributes: true, attributeFilter: ['data-value'] });
  }, POSTURE_KEYS);
}

/** The root discs of the complex φ plane, left to right: each one's Re φ (degrees) as its name says it. */
async function discsLeftToRight(page: Page): Promise<number[]> {
  const discs = await page.locator(`${lab} .panel-complex [data-handle^="root"]`).evaluateAll((els) =>
    els.map((e) => ({ x: e.getBoundingClientRect().x, name: e.getAttribute('aria-label') ?? '' })),
  );
  return discs
    .sort((a, b) => a.x - b.x)
    .map((d) => Number((/φ = ([−-]?[\d.]+)°/.exec(d.name)?.[1] ?? 'NaN').replace('−', '-')));
}

let errors: string[] = [];
test.beforeEach(({ page }) => {
  errors = watchConsole(page);
});
test.afterEach(() => {
  expect(errors, 'console errors').toEqual([]);
});

test('a root tapped in the complex φ plane is shown: the pose is that real root of threeRPRForward', async ({ page }) => {
  await page.goto('./?robot=3rpr&preset=literature');
  await expect(page.locator(`${lab} .branch-line`)).toHaveAttribute('data-real-count', '6');
  const g = await readValues(page, GEOMETRY_KEYS);
  const before = await readValues(page, POSTURE_KEYS);
  const shown = await page.locator(`${lab} .branch-line`).getAttribute('data-root');
  const other = shown === '1' ? 'root2' : 'root1';
  await tap(page, await handleCentre(page, other));
  await settle(page);
  await expect(page.locator(`${lab} .branch-line`)).toHaveAttribute('data-root', other.slice(4));
  const after = await readValues(page, POSTURE_KEYS);
  expect(after.rho1).toBe(before.rho1);
  expect(angleGap(after.phi, before.phi)).toBeGreaterThan(1);
  expect(poseGap(g, after)).toBeLessThan(1e-8);
});

test('the slice (ρ1, ρ2) at ρ3: its point dragged sets both legs, and the pose stays a root of threeRPRForward', async ({ page }) => {
  await page.goto('./?robot=3rpr&preset=literature&view=slice');
  await expect(page.locator(slice)).toHaveAttribute('data-slice', /^ready/, { timeout: 15_000 });
  await settle(page);
  const g = await readValues(page, GEOMETRY_KEYS);
  const before = await readValues(page, POSTURE_KEYS);
  const from = await handleCentre(page, 'ρ1ρ2');
  await drag(page, from, { x: from.x + 12, y: from.y - 8 }, 8);
  const after = await readValues(page, POSTURE_KEYS);
  // Right raises ρ1, up raises ρ2; ρ3 is the slice's and stays.
  expect(after.rho1).toBeGreaterThan(before.rho1);
  expect(after.rho2).toBeGreaterThan(before.rho2);
  expect(after.rho3).toBe(before.rho3);
  expect(poseGap(g, after)).toBeLessThan(1e-8);
  // The link keeps the view.
  await page.waitForTimeout(400);
  expect(new URL(page.url()).searchParams.get('view')).toBe('slice');
});

test('Go around the cusp (the cusp preset): another real assembly at the same leg lengths, real and non-singular all the way, one Undo back', async ({ page }) => {
  test.setTimeout(60_000);
  await page.goto('./?robot=3rpr&preset=cusp&view=slice');
  await expect(page.locator(slice)).toHaveAttribute('data-slice', /^ready/, { timeout: 15_000 });
  await settle(page);
  const g = await readValues(page, GEOMETRY_KEYS);
  const before = await readValues(page, POSTURE_KEYS);
  const root = await page.locator(`${lab} .branch-line`).getAttribute('data-root');
  expect(before.rho1).toBeCloseTo(cusp.rho[0], 9);
  expect(before.rho2).toBeCloseTo(cusp.rho[1], 9);
  const detSign = Math.sign(threeRPRJacobians(g, [before.rho1, before.rho2, before.rho3], { x: before.x, y: before.y, phi: rad(before.phi) }).detA);
  await recordSamples(page);
  await tapButton(page, `${slice} .cusp-go`);
  await expect(page.locator(slice)).toHaveAttribute('data-cusp-run', 'running');
  // The loop, a few px across on the whole slice, is brought into view: its circle drawn at least 60 px wide.
  await expect.poll(async () => (await page.locator(`${slice} svg path[stroke="#b4009e"]`).first().boundingBox())?.width ?? 0).toBeGreaterThan(60);
  await expect(page.locator(slice)).toHaveAttribute('data-cusp-run', 'done', { timeout: 30_000 });
  await settle(page);
  // …and stays in view after the run (the notice's arrival does not refit the slice); on a phone p2 shows the φ plane.
  if (await page.locator(slice).isVisible()) expect((await page.locator(`${slice} svg path[stroke="#b4009e"]`).first().boundingBox())?.width ?? 0).toBeGreaterThan(60);
  const samples = await page.evaluate(() => (window as unknown as { samples: Sample[] }).samples);
  // One sample per drawn frame of a ~5 s loop.
  expect(samples.length).toBeGreaterThan(20);
  for (const s of samples) {
    // The tracked root keeps its number and stays real; the pose is a root of the core's forward problem there…
    expect(s.root).toBe(root);
    expect(s.real).toBe('true');
    expect(poseGap(g, s), `pose at ρ = (${String(s.rho1)}, ${String(s.rho2)})`).toBeLessThan(1e-7);
    // …and not singular: det A keeps its sign and κ stays bounded.
    const pose = { x: s.x, y: s.y, phi: rad(s.phi) };
    const rho: [number, number, number] = [s.rho1, s.rho2, s.rho3];
    expect(Math.sign(threeRPRJacobians(g, rho, pose).detA)).toBe(detSign);
    expect(threeRPRConditionNumber(g, rho, pose)).toBeLessThan(1e4);
    expect(s.rho3).toBe(before.rho3);
  }
  const after = await readValues(page, POSTURE_KEYS);
  // Same leg lengths (the loop closes), another real assembly: the preset's φ 75.1° becomes 46.2°.
  for (const k of ['rho1', 'rho2', 'rho3'] as const) expect(Math.abs(after[k] - before[k]), k).toBeLessThan(1e-9);
  expect(angleGap(after.phi, before.phi)).toBeGreaterThan(20);
  expect(angleGap(before.phi, 75.1)).toBeLessThan(0.1);
  expect(angleGap(after.phi, 46.2)).toBeLessThan(0.1);
  await expect(page.locator(slice)).toHaveAttribute('data-cusp-outcome', 'other');
  // The φ plane (on a phone it is shown again after the loop) draws the discs in the order of their Re φ, also where
  // close ones are fanned out side by side: the swap shows as a swap of numbers, not of places.
  const order = await discsLeftToRight(page);
  expect(order).toHaveLength(6);
  expect(order.every(Number.isFinite)).toBe(true);
  for (let i = 1; i < order.length; i++) expect(order[i] ?? NaN).toBeGreaterThanOrEqual((order[i - 1] ?? NaN) - 0.05);
  await expect(page.locator(`${lab} .notice`)).toContainText('another real assembly');
  expect(poseGap(g, after)).toBeLessThan(1e-8);
  // One gesture, one undo step.
  await page.getByRole('button', { name: 'Undo', exact: true }).click();
  await settle(page);
  const undone = await readValues(page, POSTURE_KEYS);
  for (const k of POSTURE_KEYS) expect(undone[k], k).toBe(before[k]);
});

test('a complex root tapped, then inverse mode: it starts from the last real posture and says so, until the platform moves', async ({ page }) => {
  await page.goto('./?robot=3rpr');
  await expect(page.locator(`${lab} .branch-line`)).toHaveAttribute('data-real-count', '4');
  const real = await readValues(page, ['x', 'y', 'phi']);
  await tap(page, await handleCentre(page, 'root5'));
  await settle(page);
  await expect(page.locator(`${lab} .branch-line`)).toHaveAttribute('data-root-real', 'false');
  await page.getByRole('radio', { name: 'Inverse kinematics' }).check();
  await settle(page);
  await expect(page.locator(`${lab} .notice`)).toContainText('starts from the last real posture');
  expect(await readValues(page, ['x', 'y', 'phi'])).toEqual(real);
  const at = await handleCentre(page, 'B1');
  await drag(page, at, { x: at.x + 10, y: at.y - 6 }, 4);
  await expect(page.locator(`${lab} .notice`)).not.toContainText('last real posture');
});
