// 3-RPR lab driven by real pointer input (mouse on desktop, CDP touch on phone), checked against the core's own forward and inverse kinematics.
import { expect, test, type Page } from '@playwright/test';
import { threeRPRForward, threeRPRInverse, type ThreeRPRGeometry } from '../src/core';
import { drag, settle } from './support/gestures';
import { angleGap, deg, handleCentre, rad, readoutTexts, readValues, watchConsole, withHintsDone } from './support/lab';

const GEOMETRY_KEYS = ['A2x', 'A3x', 'A3y', 'd1', 'd2', 'd3', 'rmin', 'rmax'] as const;
const POSE_KEYS = ['x', 'y', 'phi'] as const;
const RHO_KEYS = ['rho1', 'rho2', 'rho3'] as const;
const lab = '.lab:not([hidden])';

const geometry = (page: Page): Promise<ThreeRPRGeometry> => readValues(page, GEOMETRY_KEYS);

async function setMode(page: Page, mode: 'Forward kinematics' | 'Inverse kinematics'): Promise<void> {
  await page.locator(lab).getByRole('radio', { name: mode }).check();
  await settle(page);
}

/** The readout's pose is a real root of threeRPRForward for the readout's own design and leg lengths. */
async function expectPoseOnForward(page: Page): Promise<void> {
  const g = await geometry(page);
  const { rho1, rho2, rho3, x, y, phi } = await readValues(page, [...RHO_KEYS, ...POSE_KEYS]);
  const roots = threeRPRForward(g, [rho1, rho2, rho3]).filter((r) => r.real);
  expect(roots.length).toBeGreaterThan(0);
  const gap = Math.min(...roots.map((r) => Math.hypot(r.pose.x - x, r.pose.y - y) + rad(angleGap(deg(r.pose.phi), phi))));
  expect(gap).toBeLessThan(1e-8);
}

/** The readout's leg lengths are threeRPRInverse of its pose, each within the stroke. */
async function expectLengthsOnInverse(page: Page): Promise<void> {
  const g = await geometry(page);
  const v = await readValues(page, [...RHO_KEYS, ...POSE_KEYS]);
  const rho = threeRPRInverse(g, { x: v.x, y: v.y, phi: rad(v.phi) });
  RHO_KEYS.forEach((k, i) => {
    expect(Math.abs(v[k] - (rho[i] ?? NaN))).toBeLessThan(1e-9);
    expect(v[k]).toBeGreaterThanOrEqual(g.rmin);
    expect(v[k]).toBeLessThanOrEqual(g.rmax);
  });
}

let errors: string[] = [];
test.beforeEach(async ({ page }) => {
  errors = watchConsole(page);
  // These tests drag the handles where they measured them: the first-visit hint, arriving in idle time, may have p1 make
  // room for it on a phone between the two (CI once saw a crank drag miss its moved disc). The hint's own tests: firstStep.spec.
  await withHintsDone(page);
  await page.goto('./?robot=3rpr');
  await expect(page.locator(`${lab} [data-param="rho1"]`)).toHaveAttribute('data-value', /\d/);
});
test.afterEach(async ({ page }) => {
  for (const text of await readoutTexts(page)) expect(text).not.toMatch(/NaN|Infinity|undefined/);
  expect(errors, 'console errors').toEqual([]);
});

/** The unit direction on screen (y down) from base joint Ai to platform vertex Bi of leg `leg`, from the readout. */
async function legDirection(page: Page, leg: 0 | 1 | 2): Promise<{ x: number; y: number }> {
  const g = await geometry(page);
  const { x, y, phi } = await readValues(page, POSE_KEYS);
  const p = rad(phi);
  // The platform's angle at B1 from its sides (law of cosines).
  const beta = Math.acos((g.d1 * g.d1 + g.d3 * g.d3 - g.d2 * g.d2) / (2 * g.d1 * g.d3));
  const B = [{ x, y }, { x: x + g.d1 * Math.cos(p), y: y + g.d1 * Math.sin(p) }, { x: x + g.d3 * Math.cos(p + beta), y: y + g.d3 * Math.sin(p + beta) }][leg];
  const A = [{ x: 0, y: 0 }, { x: g.A2x, y: 0 }, { x: g.A3x, y: g.A3y }][leg];
  if (!A || !B) throw new Error('leg');
  const n = Math.hypot(B.x - A.x, B.y - A.y);
  return { x: (B.x - A.x) / n, y: -(B.y - A.y) / n };
}

test.describe('forward mode: dragging a leg slides it (its ρ) and the pose is a root of threeRPRForward', () => {
  // Each leg the way the default's assembly stays real for a while (leg 1 down to 0.41, legs 2 and 3 up to the stroke's end).
  for (const [leg, handle, changed, sign] of [[0, 'ρ1', 'rho1', -1], [1, 'ρ2', 'rho2', 1], [2, 'ρ3', 'rho3', 1]] as const) {
    test(handle, async ({ page }) => {
      const before = await readValues(page, RHO_KEYS);
      const at = await handleCentre(page, handle);
      const u = await legDirection(page, leg);
      // 12 px along the leg: the length changes by twice that in model units.
      await drag(page, at, { x: at.x + sign * 12 * u.x, y: at.y + sign * 12 * u.y });
      const after = await readValues(page, RHO_KEYS);
      expect(sign * (after[changed] - before[changed])).toBeGreaterThan(0.01);
      for (const k of RHO_KEYS) if (k !== changed) expect(after[k]).toBe(before[k]);
      await expectPoseOnForward(page);
    });
  }
});

test('a leg is held within its stroke and the lab says so at the end', async ({ page }) => {
  const { rmax } = await geometry(page);
  const at = await handleCentre(page, 'ρ2');
  const u = await legDirection(page, 1);
  // Far along the leg, outwards (the default's assembly stays real up to the stroke's end): the leg stops at rmax.
  await drag(page, at, { x: at.x + 300 * u.x, y: at.y + 300 * u.y }, 40);
  const { rho2 } = await readValues(page, ['rho2']);
  expect(rho2).toBe(rmax);
  await expect(page.locator(`${lab} .notice`)).toContainText('Leg 2 is at the long end of its stroke');
  await expectPoseOnForward(page);
});

test('inverse mode: dragging B1 translates the platform (φ unchanged) and the legs match threeRPRInverse', async ({ page }) => {
  await setMode(page, 'Inverse kinematics');
  const before = await readValues(page, POSE_KEYS);
  const at = await handleCentre(page, 'B1');
  await drag(page, at, { x: at.x + 8, y: at.y - 6 });
  const after = await readValues(page, POSE_KEYS);
  expect(Math.hypot(after.x - before.x, after.y - before.y)).toBeGreaterThan(0.01);
  expect(after.phi).toBe(before.phi);
  await expectLengthsOnInverse(page);
  // The live region names the legs and the pose, and no root: inverse mode has one solution.
  await expect(page.locator('[data-testid="announcer"]')).toContainText('platform B1 at', { timeout: 5000 });
  await expect(page.locator('[data-testid="announcer"]')).not.toContainText('root');
});

test('inverse mode: dragging the rotation handle turns the platform about B1 (B1 unchanged)', async ({ page }) => {
  await setMode(page, 'Inverse kinematics');
  const before = await readValues(page, POSE_KEYS);
  const at = await handleCentre(page, 'φ');
  const b1 = await handleCentre(page, 'B1');
  // Across the line from B1, so the platform turns by about atan(0.25) ≈ 14°.
  await drag(page, at, { x: at.x + 0.25 * (at.y - b1.y), y: at.y - 0.25 * (at.x - b1.x) });
  const after = await readValues(page, POSE_KEYS);
  expect(after.x).toBe(before.x);
  expect(after.y).toBe(before.y);
  expect(angleGap(after.phi, before.phi)).toBeGreaterThan(3);
  await expectLengthsOnInverse(page);
});

test.describe('geometry handles stretch the robot and leave the platform where it was', () => {
  const cases = [
    ['A2', ['A2x'], { x: 10, y: 0 }],
    ['A3', ['A3x', 'A3y'], { x: -8, y: -8 }],
    ['B2', ['d1', 'd2'], { x: 6, y: 6 }],
    ['B3', ['d2', 'd3'], { x: 6, y: -6 }],
  ] as const;
  for (const [handle, keys, step] of cases) {
    test(handle, async ({ page }) => {
      const g0 = await geometry(page);
      const p0 = await readValues(page, POSE_KEYS);
      const at = await handleCentre(page, handle);
      await drag(page, at, { x: at.x + step.x, y: at.y + step.y });
      const g1 = await geometry(page);
      for (const k of keys) expect(g1[k]).not.toBe(g0[k]);
      for (const k of GEOMETRY_KEYS) if (!(keys as readonly string[]).includes(k)) expect(g1[k]).toBe(g0[k]);
      if (handle === 'A2') expect(g1.A2x).toBeGreaterThan(g0.A2x);
      const p1 = await readValues(page, POSE_KEYS);
      expect(p1.x).toBeCloseTo(p0.x, 9);
      expect(p1.y).toBeCloseTo(p0.y, 9);
      // B2 turns the platform (φ is the direction of B1→B2); the others keep it.
      if (handle !== 'B2') expect(angleGap(p1.phi, p0.phi)).toBeLessThan(1e-7);
      await expectPoseOnForward(page);
    });
  }
});

test('a URL restores the whole state, and the URL follows changes', async ({ page }) => {
  const design = 'A2x=1.9&A3x=0.9&A3y=1.7&d1=0.8&d2=0.7&d3=0.9&rmin=0.2&rmax=2';
  await page.goto(`./?robot=3rpr&mode=ik&${design}&x=1.45&y=0.25&phi=68`);
  await expect(page.locator(`${lab} [data-param="x"]`)).toHaveAttribute('data-value', '1.45');
  const v = await readValues(page, [...GEOMETRY_KEYS, 'x', 'y', 'phi']);
  expect(v.A2x).toBe(1.9);
  expect(v.A3y).toBe(1.7);
  expect(v.phi).toBeCloseTo(68, 9);
  await expectLengthsOnInverse(page);
  // Changes go back into the URL, and a reload restores them.
  await setMode(page, 'Forward kinematics');
  const at = await handleCentre(page, 'ρ2');
  const u = await legDirection(page, 1);
  await drag(page, at, { x: at.x + 10 * u.x, y: at.y + 10 * u.y });
  await expect.poll(() => new URL(page.url()).searchParams.get('mode')).toBe('fk');
  const shown = await readValues(page, [...RHO_KEYS, ...POSE_KEYS]);
  await expect.poll(() => Number(new URL(page.url()).searchParams.get('r2'))).toBeCloseTo(shown.rho2, 9);
  await page.reload();
  await expect(page.locator(`${lab} [data-param="rho2"]`)).toHaveAttribute('data-value', /\d/);
  const back = await readValues(page, [...RHO_KEYS, ...POSE_KEYS]);
  for (const k of [...RHO_KEYS, 'x', 'y'] as const) expect(back[k]).toBeCloseTo(shown[k], 8);
  expect(angleGap(back.phi, shown.phi)).toBeLessThan(1e-6);
  await expectPoseOnForward(page);
});

test('refused link values keep the state and say why', async ({ page }) => {
  await page.goto('./?robot=3rpr&d1=3&r1=9');
  await expect(page.locator('.app-notices')).toContainText('d1=3 is outside');
  await expect(page.locator('.app-notices')).toContainText('r1=9 is outside');
  const g = await geometry(page);
  expect(g.d1).toBe(0.8);
  await expectPoseOnForward(page);
});

test('handles have their names and touch targets of at least 44 CSS px', async ({ page }) => {
  for (const name of ['ρ1', 'ρ2', 'ρ3', 'B1', 'φ', 'A2', 'A3', 'B2', 'B3']) {
    const el = page.locator(`${lab} [data-handle="${name}"]`);
    await expect(el).toHaveCount(1);
    await expect(el).toHaveAttribute('aria-label', new RegExp(`^${name}`));
    const box = await el.boundingBox();
    if (!box) throw new Error(name);
    expect(box.width).toBeGreaterThanOrEqual(43.99);
    expect(box.height).toBeGreaterThanOrEqual(43.99);
  }
});

test('keyboard: an arrow key slides a leg by 0.01', async ({ page }) => {
  const before = await readValues(page, RHO_KEYS);
  await page.locator(`${lab} [data-handle="ρ1"]`).focus();
  await page.keyboard.press('ArrowRight');
  await settle(page);
  const after = await readValues(page, RHO_KEYS);
  expect(after.rho1 - before.rho1).toBeCloseTo(0.01, 9);
  await expectPoseOnForward(page);
});

test('inverse mode draws the type-2 curves at the platform’s φ (computed in a worker), and they follow a turn', async ({ page }) => {
  await setMode(page, 'Inverse kinematics');
  const panel = page.locator(`${lab} .panel-robot`);
  await expect(panel).toHaveAttribute('data-task-curves', /^[1-9]/);
  await expect(panel).toHaveAttribute('data-task-curves-route', 'worker');
  await page.locator(`${lab} [data-handle="φ"]`).focus();
  for (let k = 0; k < 5; k++) await page.keyboard.press('ArrowUp');
  await settle(page);
  await expect(panel).toHaveAttribute('data-task-curves', /^\d+$/);
});
