// The 3-RPR's dexterity and path tools in the browser: κ, the GCI and the legs' forces for a load are the core's at the shown posture; an inverse segment of B1 plays to its end with the legs the core's inverse, and its CSV names the leg lengths; a forward joint path is written in lengths.
import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { threeRPRConditionNumber, threeRPRInverse, threeRPRLegForces, type ThreeRPRGeometry } from '../src/core';
import { handleCentre, rad, readValue, readValues, watchConsole } from './support/lab';
import { drag } from './support/gestures';

const lab = '.lab:not([hidden])';
const bar = `${lab} .path-bar`;
const GEOMETRY_KEYS = ['A2x', 'A3x', 'A3y', 'd1', 'd2', 'd3', 'rmin', 'rmax'] as const;
const POSTURE_KEYS = ['rho1', 'rho2', 'rho3', 'x', 'y', 'phi'] as const;

let errors: string[] = [];
test.beforeEach(({ page }) => {
  errors = watchConsole(page);
});
test.afterEach(() => {
  expect(errors, 'console errors').toEqual([]);
});

async function posture(page: Page): Promise<{ g: ThreeRPRGeometry; rho: [number, number, number]; pose: { x: number; y: number; phi: number } }> {
  const g = await readValues(page, GEOMETRY_KEYS);
  const v = await readValues(page, POSTURE_KEYS);
  return { g, rho: [v.rho1, v.rho2, v.rho3], pose: { x: v.x, y: v.y, phi: rad(v.phi) } };
}

test('κ, 1/κ and the GCI of the 3-RPR: κ is the core’s at the shown posture, the map’s GCI the same in the readout and the scale', async ({ page }) => {
  await page.goto('./?robot=3rpr&preset=literature&dex=map');
  await expect(page.locator(`${lab} .panel-robot canvas.dex-raster`)).toBeVisible();
  await expect(page.locator(`${lab} [data-param="gci"]`)).toHaveAttribute('data-value', /\d/);
  const { g, rho, pose } = await posture(page);
  const kappa = await readValue(page, 'kappa');
  expect(Math.abs(kappa / threeRPRConditionNumber(g, rho, pose) - 1)).toBeLessThan(1e-9);
  expect(await readValue(page, 'inverseKappa')).toBeCloseTo(1 / kappa, 12);
  const gci = await readValue(page, 'gci');
  expect(gci).toBeGreaterThan(0);
  expect(gci).toBeLessThanOrEqual(1);
  await expect(page.locator(`${lab} .dex-scale-gci`)).toHaveText(`GCI\n${gci.toFixed(2)}`);
});

test('a load on the platform: the readout’s f1, f2, f3 are the legs’ actuator forces of the core (in the load’s unit), and follow a drag of the load', async ({ page }) => {
  await page.goto('./?robot=3rpr&load=0.3,-1,0.2');
  await expect(page.locator(`${lab} [data-param="f1"]`)).toHaveAttribute('data-value', /\d/);
  await expect(page.locator(`${lab} [data-param="tau1"]`)).toHaveCount(0);
  const check = async (): Promise<number[]> => {
    const { g, rho, pose } = await posture(page);
    const [Fx, Fy, M] = (new URL(page.url()).searchParams.get('load') ?? '').split(',').map(Number);
    const f = await readValues(page, ['f1', 'f2', 'f3'] as const);
    const core = threeRPRLegForces(g, rho, pose, { Fx: Fx ?? NaN, Fy: Fy ?? NaN, M: M ?? NaN }).forces;
    [f.f1, f.f2, f.f3].forEach((v, i) => {
      expect(Math.abs(v - (core[i] ?? NaN))).toBeLessThan(1e-9 * Math.max(1, Math.abs(v)));
    });
    return [f.f1, f.f2, f.f3];
  };
  const before = await check();
  // The legend says what the numbers are: leg forces, in the load's unit.
  await page.locator(`${lab} .legend-toggle`).click();
  await expect(page.locator(`${lab} [data-legend="dex-scales"]`)).toContainText('leg forces');
  await page.locator(`${lab} .legend-toggle`).click();
  const at = await handleCentre(page, 'load F');
  await drag(page, at, { x: at.x + 50, y: at.y });
  await expect.poll(async () => readValue(page, 'f1')).not.toBeCloseTo(before[0] ?? 0, 3);
  await expect.poll(() => Number(new URL(page.url()).searchParams.get('load')?.split(',')[0])).toBeGreaterThan(0.35);
  await check();
});

test('an inverse segment of B1 plays to its end: the legs are the core’s inverse all along, and the CSV names the leg lengths', async ({ page }) => {
  await page.goto('./?robot=3rpr&mode=ik');
  await page.getByRole('button', { name: 'Path', exact: true }).click();
  await expect(page.locator(bar)).toBeVisible();
  const start = await posture(page);
  await page.locator(`${bar} .path-shape`).selectOption('segment');
  await expect(page.locator(bar)).toHaveAttribute('data-samples', '1001');
  await page.locator(`${bar} .path-speed`).selectOption('4');
  await page.locator(`${bar} .path-play`).click();
  await expect.poll(async () => Number(await page.locator(bar).getAttribute('data-s')), { timeout: 8000 }).toBe(1);
  const end = await posture(page);
  // A segment to the right of B1, a sixth of the platform's perimeter long; φ held.
  expect(end.pose.x - start.pose.x).toBeCloseTo((start.g.d1 + start.g.d2 + start.g.d3) / 6, 6);
  expect(end.pose.y).toBeCloseTo(start.pose.y, 6);
  expect(end.pose.phi).toBeCloseTo(start.pose.phi, 9);
  threeRPRInverse(end.g, end.pose).forEach((r, i) => {
    expect(Math.abs((end.rho[i] ?? NaN) - r)).toBeLessThan(1e-9);
  });
  const download = page.waitForEvent('download');
  await page.locator(`${bar} .path-files > summary`).click();
  await page.locator(`${bar} .path-export-csv`).click();
  const file = await download;
  expect(file.suggestedFilename()).toBe('m-parola-3rpr-path.csv');
  const csv = readFileSync(await file.path(), 'utf8').split('\n');
  expect(csv[0]).toBe('s,x,y,phi_deg,rho1,rho2,rho3,reachable,singular,inverse_kappa');
  for (const line of [csv[1], csv[500], csv[1001]]) {
    const [, x, y, phi, r1, r2, r3, reachable] = (line ?? '').split(',').map(Number);
    expect(reachable).toBe(1);
    const rho = threeRPRInverse(start.g, { x: x ?? NaN, y: y ?? NaN, phi: rad(phi ?? NaN) });
    [r1, r2, r3].forEach((r, i) => {
      expect(Math.abs((r ?? NaN) - (rho[i] ?? NaN))).toBeLessThan(1e-9);
    });
  }
});

test('a forward joint path starts at the legs’ lengths and is written in lengths, not degrees', async ({ page }) => {
  await page.goto('./?robot=3rpr');
  const { rho } = await posture(page);
  await page.getByRole('button', { name: 'Path', exact: true }).click();
  await expect(page.locator(bar)).toBeVisible();
  await page.locator(`${bar} .path-shape`).selectOption('joint');
  await expect.poll(() => new URL(page.url()).searchParams.get('path') ?? '').toMatch(/^joint_/);
  const values = (new URL(page.url()).searchParams.get('path') ?? '').split('_').slice(1).map(Number);
  expect(values).toHaveLength(6);
  rho.forEach((r, i) => {
    expect(values[i]).toBeCloseTo(r, 6);
  });
  // Each leg 0.15 longer or shorter at the end, within the stroke.
  values.slice(3).forEach((v, i) => {
    expect(Math.abs(v - (rho[i] ?? NaN))).toBeCloseTo(0.15, 6);
  });
});

test('the Values sheet takes a leg length and a design value by expression, and refuses one outside the stroke without a change', async ({ page }) => {
  await page.goto('./?robot=3rpr');
  await expect(page.locator(`${lab} [data-param="rho1"]`)).toHaveAttribute('data-value', /\d/);
  await page.getByRole('button', { name: 'Values' }).click();
  const type = async (key: string, text: string): Promise<string> => {
    const input = page.locator(`.parameter-sheet input[data-param="${key}"]`);
    await input.fill(text);
    await input.press('Enter');
    const message = page.locator(`#sheet-${key}-message`);
    await expect(message).not.toBeEmpty();
    return (await message.textContent()) ?? '';
  };
  expect(await type('r1', 'sqrt(2)')).toContain('set to');
  await expect.poll(() => readValue(page, 'rho1')).toBeCloseTo(Math.SQRT2, 12);
  expect(await type('d1', '0.75')).toContain('set to');
  await expect.poll(() => readValue(page, 'd1')).toBe(0.75);
  const before = await readValues(page, POSTURE_KEYS);
  // The default stroke is [0.2, 2].
  expect(await type('r2', '2.5')).toMatch(/outside|stroke/);
  expect(await readValues(page, POSTURE_KEYS)).toEqual(before);
});
