// "Go around the cusp" as one honest, reversible action (issue 20 §1): one Undo and one Redo, the followed root's continuity on the move to the loop's start (checked against the test's own continuation on the core's forward solver), two loops back to the first solution, interruption by any input, and a refusal that changes nothing.
import { expect, test, type Page } from '@playwright/test';
import { threeRRRForward, type ThreeRRRGeometry } from '../src/core';
import { THREE_RRR_PRESETS } from '../src/robots/threeRRR/model/threeRRRPresets';
import { drag, settle, tap } from './support/gestures';
import { angleGap, deg, handleCentre, rad, readValues, watchConsole } from './support/lab';

const lab = '.lab:not([hidden])';
const slice = `${lab} .panel-slice`;
const GEOMETRY_KEYS = ['Qx', 'Rx', 'Ry', 'h', 'a1', 'b1', 'a2', 'b2', 'a3', 'b3'] as const;
const POSTURE_KEYS = ['theta1', 'theta2', 'theta3', 'x', 'y', 'phi'] as const;
const preset = THREE_RRR_PRESETS.find((p) => p.id === 'cusp');
if (!preset) throw new Error('no cusp preset');
/** The cusp preset's cranks are the loop's start (tests/robots/threeRRR/threeRRRCuspTracking.test.ts), in degrees. */
const START = { t1: deg(preset.state.theta[0]), t2: deg(preset.state.theta[1]), t3: deg(preset.state.theta[2]) };
const undo = (page: Page) => page.getByRole('button', { name: 'Undo', exact: true });
const redo = (page: Page) => page.getByRole('button', { name: 'Redo', exact: true });

async function tapButton(page: Page, selector: string): Promise<void> {
  const box = await page.locator(selector).boundingBox();
  expect(box, `${selector} is on screen`).not.toBeNull();
  if (box) await tap(page, { x: box.x + box.width / 2, y: box.y + box.height / 2 }, false);
}

async function openSlice(page: Page, query: string): Promise<void> {
  await page.goto(`./?robot=3rrr&view=slice&${query}`);
  await expect(page.locator(slice)).toHaveAttribute('data-slice', /^ready/, { timeout: 15_000 });
  await settle(page);
}

/** After the loop a phone shows the φ plane: back to the slice for the next press. */
async function sliceAgain(page: Page): Promise<void> {
  if (await page.locator(slice).isVisible()) return;
  await tapButton(page, `${lab} .panel-complex:not(.panel-slice) .p2-switch`);
  await expect(page.locator(slice)).toBeVisible();
}

/** Everything the student sees of the state, exactly: design, cranks, pose (full-precision readouts), the shown root's number, and the link (its `roots` numbers every solution; the p2 view left out). */
type StateKey = (typeof GEOMETRY_KEYS)[number] | (typeof POSTURE_KEYS)[number];

async function labState(page: Page): Promise<{ values: Record<StateKey, number>; root: string | null; real: string | null; link: string }> {
  await settle(page);
  const values = await readValues(page, [...GEOMETRY_KEYS, ...POSTURE_KEYS]);
  const branch = page.locator(`${lab} .branch-line`);
  // The link is written 200 ms after the last change.
  await page.waitForTimeout(400);
  const params = new URLSearchParams(await page.evaluate(() => window.location.search));
  params.delete('view');
  return { values, root: await branch.getAttribute('data-root'), real: await branch.getAttribute('data-root-real'), link: params.toString() };
}

async function pressGo(page: Page): Promise<void> {
  await tapButton(page, `${slice} .cusp-go`);
}

async function waitDone(page: Page): Promise<void> {
  await expect(page.locator(slice)).toHaveAttribute('data-cusp-run', 'done', { timeout: 30_000 });
  await settle(page);
}

test('the loop is one undo step: one Undo restores cranks, root, φ and numbers exactly, one Redo the loop’s end', async ({ page }) => {
  test.setTimeout(60_000);
  const errors = watchConsole(page);
  await openSlice(page, 'preset=cusp');
  const before = await labState(page);
  await expect(undo(page)).toBeDisabled();
  await pressGo(page);
  await expect(page.locator(slice)).toHaveAttribute('data-cusp-run', 'running');
  // The same button is the Stop control while the loop runs, and the loop is drawn on the slice.
  await expect(page.locator(`${slice} .cusp-go`)).toHaveText('Stop');
  await expect(page.locator(`${slice} svg path[stroke="#b4009e"]`).first()).toBeAttached();
  await waitDone(page);
  await expect(page.locator(`${slice} .cusp-go`)).toHaveText('Go around the cusp');
  const after = await labState(page);
  expect(angleGap(after.values.phi, before.values.phi)).toBeGreaterThan(10);
  expect(after.root).toBe(before.root);
  // One step: after one Undo there is nothing left to undo (the page opened on the preset).
  await undo(page).click();
  expect(await labState(page)).toEqual(before);
  await expect(undo(page)).toBeDisabled();
  await expect(page.locator(`${lab} .notice`)).not.toContainText('another real assembly');
  await redo(page).click();
  expect(await labState(page)).toEqual(after);
  await expect(redo(page)).toBeDisabled();
  // At the loop's end again, the notice says what the loop did.
  await expect(page.locator(`${lab} .notice`)).toContainText('another real assembly');
  expect(errors).toEqual([]);
});

type Sample = { theta1: number; theta2: number; x: number; y: number; phi: number; root: string };

/** Records every readout refresh during the run (the lab's own display, read by the test). */
async function recordSamples(page: Page): Promise<void> {
  await page.evaluate(() => {
    const samples: Sample[] = [];
    (window as unknown as { samples: Sample[] }).samples = samples;
    const value = (p: string): number => Number(document.querySelector(`.lab:not([hidden]) [data-param="${p}"]`)?.getAttribute('data-value'));
    const record = (): void => {
      const root = document.querySelector('.lab:not([hidden]) .branch-line')?.getAttribute('data-root') ?? '';
      samples.push({ theta1: value('theta1'), theta2: value('theta2'), x: value('x'), y: value('y'), phi: value('phi'), root });
    };
    new MutationObserver(record).observe(document.querySelector('.lab:not([hidden]) .readout') as Element, { subtree: true, attributes: true, attributeFilter: ['data-value'] });
  });
}

/**
 * The test's own continuation: the real forward solution nearest φ0 (degrees) at `from`, carried in small steps along
 * the straight line to `to` (degrees), each step to the solution nearest the last one in φ (complex plane) and G,
 * halved until that one is at most a fifth as far as the next nearest. Returns φ in degrees.
 */
function follow(g: ThreeRRRGeometry, theta3: number, from: [number, number], to: [number, number], phi0: number): number {
  const at = (u: number): [number, number, number] => [rad(from[0] + u * (to[0] - from[0])), rad(from[1] + u * (to[1] - from[1])), rad(theta3)];
  const wrap = (a: number): number => Math.atan2(Math.sin(a), Math.cos(a));
  let last = threeRRRForward(g, at(0)).filter((r) => r.real).reduce((a, b) => (Math.abs(wrap(b.phi.re - rad(phi0))) < Math.abs(wrap(a.phi.re - rad(phi0))) ? b : a));
  const scale = Math.max(g.h, g.b1, g.b2, g.b3);
  let done = 0, h = 0.01;
  while (done < 1) {
    const next = Math.min(1, done + h);
    const ranked = threeRRRForward(g, at(next))
      .map((r) => ({ r, d: Math.hypot(wrap(r.phi.re - last.phi.re), r.phi.im - last.phi.im, (r.pose.x - last.pose.x) / scale, (r.pose.y - last.pose.y) / scale) }))
      .sort((a, b) => a.d - b.d);
    const [best, second] = ranked as [(typeof ranked)[number], (typeof ranked)[number]];
    if (best.d > 0.2 * second.d && h > 1e-9) {
      h /= 2;
      continue;
    }
    last = best.r;
    done = next;
    h = Math.min(0.01, 2 * h);
  }
  return deg(last.phi.re);
}

test('away from the loop’s start, the shown root is followed by continuity on a straight move there, then round; it comes back as itself and the notice names the two the cusp exchanges', async ({ page }) => {
  test.setTimeout(60_000);
  const errors = watchConsole(page);
  const press: [number, number] = [START.t1 - 10, START.t2 + 4];
  await openSlice(page, `preset=cusp&t1=${String(press[0])}&t2=${String(press[1])}&phi=-24.7`);
  const g: ThreeRRRGeometry = await readValues(page, GEOMETRY_KEYS);
  const before = await readValues(page, POSTURE_KEYS);
  const root = await page.locator(`${lab} .branch-line`).getAttribute('data-root');
  await recordSamples(page);
  await pressGo(page);
  await waitDone(page);
  const samples = await page.evaluate(() => (window as unknown as { samples: Sample[] }).samples);
  // The samples on the straight move: θ on the line from the press to the loop's start.
  const onLine = samples.filter((s) => {
    const u = (s.theta1 - press[0]) / (START.t1 - press[0]);
    return u >= 0 && u <= 1 && Math.abs(s.theta2 - (press[1] + u * (START.t2 - press[1]))) < 1e-9;
  });
  // One sample per drawn frame: a frame advances the run by at most 50 ms, so even a loaded machine draws the shortest
  // move (0.7 s) in 14 frames or more.
  expect(onLine.length).toBeGreaterThan(10);
  for (const s of onLine) {
    expect(s.root).toBe(root);
    const own = follow(g, before.theta3, press, [s.theta1, s.theta2], before.phi);
    expect(angleGap(s.phi, own), `φ at θ = (${String(s.theta1)}, ${String(s.theta2)})`).toBeLessThan(1e-6);
  }
  // The move ends at the loop's start on the followed root, not on the solution nearest the press's φ there.
  const atStart = Number(await page.locator(slice).getAttribute('data-cusp-start-phi'));
  expect(angleGap(deg(atStart), follow(g, before.theta3, press, [START.t1, START.t2], before.phi))).toBeLessThan(1e-6);
  const nearest = threeRRRForward(g, [rad(START.t1), rad(START.t2), rad(START.t3)]).filter((r) => r.real).reduce((a, b) => (angleGap(deg(b.phi.re), before.phi) < angleGap(deg(a.phi.re), before.phi) ? b : a));
  expect(angleGap(deg(nearest.phi.re), deg(atStart))).toBeGreaterThan(1);
  await expect(page.locator(slice)).toHaveAttribute('data-cusp-outcome', 'itself');
  const end = await readValues(page, POSTURE_KEYS);
  expect(angleGap(end.phi, deg(atStart))).toBeLessThan(1e-6);
  await expect(page.locator(`${lab} .notice`)).toContainText(`from φ = ${before.phi.toFixed(1).replace('-', '−')}° straight to the ring and round, came back as itself`);
  await expect(page.locator(`${lab} .notice`)).toContainText(/The cusp exchanges roots \d \(φ = −61\.4°\) and \d \(φ = −22\.5°\)/);
  expect(errors).toEqual([]);
});

test('two loops bring the robot back to the solution it started on: the second goes round the other way', async ({ page }) => {
  test.setTimeout(60_000);
  const errors = watchConsole(page);
  await openSlice(page, 'preset=cusp');
  const first = await labState(page);
  await pressGo(page);
  await waitDone(page);
  await expect(page.locator(slice)).toHaveAttribute('data-cusp-direction', 'ccw');
  await expect(page.locator(slice)).toHaveAttribute('data-cusp-outcome', 'other');
  const middle = await labState(page);
  expect(angleGap(middle.values.phi, first.values.phi)).toBeGreaterThan(10);
  await sliceAgain(page);
  await pressGo(page);
  await waitDone(page);
  await expect(page.locator(slice)).toHaveAttribute('data-cusp-direction', 'cw');
  await expect(page.locator(slice)).toHaveAttribute('data-cusp-outcome', 'other');
  const last = await labState(page);
  expect(last.root).toBe(first.root);
  for (const k of ['theta1', 'theta2', 'theta3', 'x', 'y', 'phi'] as const) expect(Math.abs(last.values[k] - first.values[k]), k).toBeLessThan(1e-6);
  // The second loop is one undo step too.
  await undo(page).click();
  expect((await labState(page)).values).toEqual(middle.values);
  expect(errors).toEqual([]);
});

type Interruption = 'slice drag' | 'crank drag' | 'arrow key' | 'tap' | 'undo key';

/** Where the run ended (stopped), in degrees. */
async function endTheta(page: Page): Promise<[number, number]> {
  const raw = (await page.locator(slice).getAttribute('data-cusp-end-theta')) ?? '';
  const [a, b] = raw.split(',').map(Number);
  return [deg(a ?? NaN), deg(b ?? NaN)];
}

for (const how of ['slice drag', 'crank drag', 'arrow key', 'tap', 'undo key'] as Interruption[]) {
  test(`${how === 'arrow key' || how === 'undo key' ? 'an' : 'a'} ${how} during the loop stops it where it is: not done, no loop claimed, the input taken, no root renumbered`, async ({ page }) => {
    test.setTimeout(60_000);
    const errors = watchConsole(page);
    await openSlice(page, 'preset=cusp');
    const before = await labState(page);
    await pressGo(page);
    await expect(page.locator(slice)).toHaveAttribute('data-cusp-run', 'running');
    // Well into the loop: the cranks have moved a few degrees.
    await expect
      .poll(async () => {
        const t = await readValues(page, ['theta1', 'theta2']);
        return Math.hypot(angleGap(t.theta1, before.values.theta1), angleGap(t.theta2, before.values.theta2));
      }, { timeout: 10_000 })
      .toBeGreaterThan(2);
    if (how === 'slice drag') {
      const from = await handleCentre(page, 'θ1θ2');
      await drag(page, from, { x: from.x - 20, y: from.y + 12 }, 6);
    } else if (how === 'crank drag') {
      const from = await handleCentre(page, 'θ1');
      await drag(page, from, { x: from.x + 10, y: from.y + 14 }, 6);
    } else if (how === 'arrow key') {
      await page.locator(`${slice} [data-handle="θ1θ2"]`).focus();
      await page.keyboard.press('ArrowRight');
    } else if (how === 'tap') {
      const box = await page.locator(`${lab} .panel-robot`).boundingBox();
      if (!box) throw new Error('no p1');
      await tap(page, { x: box.x + 12, y: box.y + box.height / 2 });
    } else await page.keyboard.press('Control+z');
    await expect(page.locator(slice)).toHaveAttribute('data-cusp-run', 'stopped');
    await expect(page.locator(slice)).toHaveAttribute('data-cusp-outcome', 'stopped');
    const stoppedAt = await endTheta(page);
    await settle(page);
    // (A drag may take the followed root where it is complex: no pose then, but cranks.)
    const now = await readValues(page, ['theta1', 'theta2', 'theta3']);
    // Nothing moves after the input (the loop is not resumed behind it).
    await page.waitForTimeout(700);
    expect(await readValues(page, ['theta1', 'theta2', 'theta3'])).toEqual(now);
    const notice = page.locator(`${lab} .notice`);
    await expect(notice).not.toContainText('another real assembly');
    await expect(notice).not.toContainText('came back');
    if (how === 'undo key') {
      // The loop so far was one step, and the Undo that stopped it took it back.
      expect(await labState(page)).toEqual(before);
      await expect(undo(page)).toBeDisabled();
      await redo(page).click();
      await settle(page);
      const redone = await readValues(page, ['theta1', 'theta2']);
      expect(angleGap(redone.theta1, stoppedAt[0])).toBeLessThan(1e-9);
      expect(angleGap(redone.theta2, stoppedAt[1])).toBeLessThan(1e-9);
    } else {
      // The shown root keeps its number (followed by continuity, never solved afresh).
      expect(await page.locator(`${lab} .branch-line`).getAttribute('data-root')).toBe(before.root);
      if (how === 'slice drag') {
        // The drag was taken: the point is under the finger's end, away from where the loop stopped.
        expect(Math.hypot(now.theta1 - stoppedAt[0], now.theta2 - stoppedAt[1])).toBeGreaterThan(1);
      } else if (how === 'crank drag') {
        expect(angleGap(now.theta1, stoppedAt[0])).toBeGreaterThan(0.5);
        expect(angleGap(now.theta2, stoppedAt[1])).toBeLessThan(1e-9);
      } else if (how === 'arrow key') {
        expect(angleGap(now.theta1, stoppedAt[0] + 1)).toBeLessThan(1e-9);
        expect(angleGap(now.theta2, stoppedAt[1])).toBeLessThan(1e-9);
      } else {
        expect(angleGap(now.theta1, stoppedAt[0])).toBeLessThan(1e-9);
        expect(angleGap(now.theta2, stoppedAt[1])).toBeLessThan(1e-9);
        await expect(notice).toContainText('Stopped before the loop was complete');
      }
      // The stopped part of the loop is one undo step of its own, before the input's.
      await expect(undo(page)).toBeEnabled();
    }
    expect(errors).toEqual([]);
  });
}

test('the Stop button stops the loop where it is; a solution that cannot reach the loop is refused and nothing changes', async ({ page }) => {
  test.setTimeout(60_000);
  const errors = watchConsole(page);
  await openSlice(page, 'preset=cusp');
  await pressGo(page);
  await expect(page.locator(slice)).toHaveAttribute('data-cusp-run', 'running');
  await page.waitForTimeout(1500);
  await pressGo(page);
  await expect(page.locator(slice)).toHaveAttribute('data-cusp-run', 'stopped');
  const stoppedAt = await endTheta(page);
  await page.waitForTimeout(500);
  const now = await readValues(page, ['theta1', 'theta2']);
  expect(angleGap(now.theta1, stoppedAt[0])).toBeLessThan(1e-9);
  expect(angleGap(now.theta2, stoppedAt[1])).toBeLessThan(1e-9);
  await expect(page.locator(`${lab} .notice`)).toContainText('Stopped before the loop was complete');

  // Far from the loop, on a solution that meets another on the straight way there.
  await openSlice(page, 'preset=cusp&t1=-130&t2=120&phi=-17.9');
  const before = await labState(page);
  await pressGo(page);
  await expect(page.locator(slice)).toHaveAttribute('data-cusp-run', 'refused');
  await expect(page.locator(slice)).toHaveAttribute('data-cusp-refused', 'unreachable');
  await page.waitForTimeout(300);
  expect(await labState(page)).toEqual(before);
  await expect(undo(page)).toBeDisabled();
  const notice = page.locator(`${lab} .notice`);
  await expect(notice).toContainText(/^Nothing moved: root \d would meet another solution \(det A = 0\) at the cross/);
  // The planned loop, the way to it (dashed) and the cross where it fails are drawn.
  await expect(page.locator(`${slice} svg path[stroke="#b4009e"][stroke-dasharray="5 4"]`)).toHaveCount(1);
  await expect(page.locator(`${slice} svg path[stroke="#b4009e"][stroke-width="3"]`)).toHaveCount(1);
  expect(errors).toEqual([]);
});
