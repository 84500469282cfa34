// 3RRR lab driven by real pointer input (mouse on desktop, CDP touch on phone and tablet), checked against the core's own FK and IK.
import { expect, test, type Page } from '@playwright/test';
import { threeRRRForward, threeRRRInverse, threeRRRInverseBranch, THREE_RRR_WORKING_MODES, type ThreeRRRGeometry } from '../src/core';
import { drag, insideAny, settle, tap } from './support/gestures';
import { angleGap, deg, expectStillTheLab, FUZZ_ACTIONS, fuzzSeed, handleCentre, labDocument, rad, readoutTexts, readValue, readValues, watchConsole, withHintsDone } from './support/lab';

const GEOMETRY_KEYS = ['Qx', 'Rx', 'Ry', 'h', 'a1', 'b1', 'a2', 'b2', 'a3', 'b3'] as const;
const POSE_KEYS = ['x', 'y', 'phi'] as const;
const THETA_KEYS = ['theta1', 'theta2', 'theta3'] as const;
const lab = '.lab:not([hidden])';

async function geometry(page: Page): Promise<ThreeRRRGeometry> {
  return readValues(page, GEOMETRY_KEYS);
}

async function setMode(page: Page, mode: 'Forward kinematics' | 'Inverse kinematics'): Promise<void> {
  await page.locator(lab).getByRole('radio', { name: mode }).check();
  await settle(page);
}

async function branch(page: Page, attribute: 'data-working-modes' | 'data-root' | 'data-root-real'): Promise<string> {
  return (await page.locator(`${lab} .branch-line`).getAttribute(attribute)) ?? '';
}

/** The readout's pose is a real root of threeRRRForward for the readout's own design and angles (to its exactness). */
async function expectPoseOnForward(page: Page): Promise<void> {
  const g = await geometry(page);
  const { theta1, theta2, theta3, x, y, phi } = await readValues(page, [...THETA_KEYS, ...POSE_KEYS]);
  const roots = threeRRRForward(g, [rad(theta1), rad(theta2), rad(theta3)]).filter((r) => r.real);
  expect(roots.length).toBeGreaterThan(0);
  const gap = Math.min(...roots.map((r) => Math.hypot(r.pose.x - x, r.pose.y - y) + rad(angleGap(deg(r.pose.phi), phi))));
  expect(gap).toBeLessThan(1e-8);
}

/** The readout's angles are the inverse solution of its pose for the displayed working modes. */
async function expectAnglesOnInverse(page: Page): Promise<void> {
  const v = await readValues(page, [...THETA_KEYS, ...POSE_KEYS]);
  const wm = await branch(page, 'data-working-modes');
  const index = THREE_RRR_WORKING_MODES.findIndex((m) => m.map((s) => (s === 1 ? '+' : '-')).join('') === wm);
  expect(index, `working modes ${wm}`).toBeGreaterThanOrEqual(0);
  const expected = threeRRRInverse(await geometry(page), { x: v.x, y: v.y, phi: rad(v.phi) })[index];
  expect(expected).toBeDefined();
  THETA_KEYS.forEach((k, i) => {
    expect(angleGap(v[k], deg(expected?.[i] ?? Number.NaN))).toBeLessThan(1e-7);
  });
}

let errors: string[] = [];
test.beforeEach(async ({ page }) => {
  errors = watchConsole(page);
  // These tests drag the handles where they measured them: the first-visit hint, arriving in idle time, may have p1 make
  // room for it on a phone between the two (CI once saw a crank drag miss its moved disc). The hint's own tests: firstStep.spec.
  await withHintsDone(page);
  await page.goto('./?robot=3rrr');
  await expect(page.locator(`${lab} [data-param="theta1"]`)).toHaveAttribute('data-value', /\d/);
});
test.afterEach(() => {
  expect(errors, 'console errors').toEqual([]);
});

test.describe('forward mode: dragging a crank turns it and the pose is a root of threeRRRForward', () => {
  for (const [handle, elbow, changed] of [['θ1', 'D', 'theta1'], ['θ2', 'E', 'theta2'], ['θ3', 'F', 'theta3']] as const) {
    test(handle, async ({ page }) => {
      const before = await readValues(page, THETA_KEYS);
      const at = await handleCentre(page, handle);
      // Across the crank (perpendicular to it), so the angle surely changes: by about 11°, whatever p1's scale (the
      // handle sits at n from the base, so a sideways step of 0.2·n turns the crank by atan(0.2)).
      const end = await handleCentre(page, elbow);
      await drag(page, at, { x: at.x - 0.2 * (end.y - at.y), y: at.y + 0.2 * (end.x - at.x) });
      const after = await readValues(page, THETA_KEYS);
      expect(angleGap(after[changed], before[changed])).toBeGreaterThan(1);
      for (const k of THETA_KEYS) if (k !== changed) expect(after[k]).toBe(before[k]);
      await expectPoseOnForward(page);
    });
  }
});

test('tapping another real root in the complex plane shows that solution', async ({ page }) => {
  const g = await geometry(page);
  const t = await readValues(page, THETA_KEYS);
  const shown = await readValue(page, 'phi');
  const roots = threeRRRForward(g, [rad(t.theta1), rad(t.theta2), rad(t.theta3)]).filter((r) => r.real);
  const other = roots.find((r) => angleGap(deg(r.pose.phi), shown) > 5);
  if (!other) throw new Error('the default design needs two real roots');
  // Find the p2 control that names this root's φ.
  const label = `φ = ${deg(other.phi.re).toFixed(1)}°, real`;
  const control = page.locator(`${lab} .panel-complex [role="button"][aria-label$="${label}"]`);
  await expect(control).toHaveCount(1);
  const box = await control.boundingBox();
  if (!box) throw new Error('root control off screen');
  await tap(page, { x: box.x + box.width / 2, y: box.y + box.height / 2 });
  const v = await readValues(page, POSE_KEYS);
  expect(v.x).toBeCloseTo(other.pose.x, 9);
  expect(v.y).toBeCloseTo(other.pose.y, 9);
  expect(angleGap(v.phi, deg(other.pose.phi))).toBeLessThan(1e-7);
  expect(await branch(page, 'data-root')).toBe((await control.getAttribute('data-handle'))?.replace('root', ''));
  // The black square (drawn by the root's own disc) moved to the tapped root, and only it has one.
  await expect(page.locator(`${lab} .panel-complex [data-handle^="root"][data-chosen]`)).toHaveCount(1);
  await expect(control).toHaveAttribute('data-chosen', '');
  await expectPoseOnForward(page);
});

test('each root in p2 is a focusable control named by its φ', async ({ page }) => {
  const names = await page.locator(`${lab} .panel-complex [data-handle^="root"]`).evaluateAll((els) => els.map((e) => e.getAttribute('aria-label') ?? ''));
  expect(names).toHaveLength(6);
  for (const name of names) expect(name).toMatch(/^root [1-6]: φ = -?\d+\.\d°(, real| [+−] \d+\.\d°i, complex)$/);
  await page.locator(`${lab} [data-handle="root2"]`).focus();
  await page.keyboard.press('Enter');
  await settle(page);
  expect(await branch(page, 'data-root')).toBe('2');
});

test('all six roots stay visible and tappable: nearly coinciding roots are fanned out side by side', async ({ page }) => {
  // The default design has a near-double complex pair (roots 3 and 5, 4 and 6, about 0.1° apart).
  const centres = await page.locator(`${lab} .panel-complex [data-handle^="root"]`).evaluateAll((els) =>
    els.map((e) => {
      const r = e.getBoundingClientRect();
      return { x: r.x + r.width / 2, y: r.y + r.height / 2 };
    }),
  );
  expect(centres).toHaveLength(6);
  for (const [i, a] of centres.entries()) {
    for (const b of centres.slice(i + 1)) expect(Math.hypot(a.x - b.x, a.y - b.y)).toBeGreaterThanOrEqual(17);
  }
});

test('inverse mode: dragging G translates the platform (φ unchanged) and the angles match threeRRRInverse', async ({ page }) => {
  await setMode(page, 'Inverse kinematics');
  const before = await readValues(page, POSE_KEYS);
  const at = await handleCentre(page, 'G');
  await drag(page, at, { x: at.x + 14, y: at.y - 10 });
  const after = await readValues(page, POSE_KEYS);
  expect(after.x).toBeGreaterThan(before.x + 0.02);
  expect(after.y).toBeGreaterThan(before.y + 0.01);
  expect(after.phi).toBe(before.phi);
  await expectAnglesOnInverse(page);
});

test('inverse mode: dragging B rotates the platform about G (G unchanged) and the angles match threeRRRInverse', async ({ page }) => {
  await setMode(page, 'Inverse kinematics');
  const before = await readValues(page, POSE_KEYS);
  const at = await handleCentre(page, 'B');
  const G = await handleCentre(page, 'G');
  // Swing B a little counter-clockwise around G (screen y points down).
  const a = Math.atan2(at.y - G.y, at.x - G.x) - 0.25;
  const r = Math.hypot(at.x - G.x, at.y - G.y);
  await drag(page, at, { x: G.x + r * Math.cos(a), y: G.y + r * Math.sin(a) });
  const after = await readValues(page, POSE_KEYS);
  expect(after.x).toBe(before.x);
  expect(after.y).toBe(before.y);
  expect(angleGap(after.phi, before.phi)).toBeGreaterThan(5);
  await expectAnglesOnInverse(page);
});

test.describe('inverse mode: tapping a chain handle flips that chain only', () => {
  for (const [handle, chain] of [['θ1', 0], ['θ2', 1], ['θ3', 2]] as const) {
    test(handle, async ({ page }) => {
      await setMode(page, 'Inverse kinematics');
      const wmBefore = await branch(page, 'data-working-modes');
      const before = await readValues(page, [...THETA_KEYS, ...POSE_KEYS]);
      await tap(page, await handleCentre(page, handle));
      const wmAfter = await branch(page, 'data-working-modes');
      for (let i = 0; i < 3; i++) {
        if (i === chain) expect(wmAfter[i]).not.toBe(wmBefore[i]);
        else expect(wmAfter[i]).toBe(wmBefore[i]);
      }
      const after = await readValues(page, [...THETA_KEYS, ...POSE_KEYS]);
      THETA_KEYS.forEach((k, i) => {
        if (i === chain) expect(angleGap(after[k], before[k])).toBeGreaterThan(1);
        else expect(after[k]).toBe(before[k]);
      });
      for (const k of POSE_KEYS) expect(after[k]).toBe(before[k]);
      await expectAnglesOnInverse(page);
    });
  }
});

test('dragging Q keeps it on the x axis, changes Qx and a2, and leaves the platform where it was', async ({ page }) => {
  const before = await readValues(page, [...GEOMETRY_KEYS, ...POSE_KEYS, 'theta2']);
  const at = await handleCentre(page, 'Q');
  await drag(page, at, { x: at.x + 40, y: at.y - 25 });
  const moved = await handleCentre(page, 'Q');
  expect(moved.y).toBeCloseTo(at.y, 0);
  const after = await readValues(page, [...GEOMETRY_KEYS, ...POSE_KEYS, 'theta2']);
  expect(after.Qx).toBeGreaterThan(before.Qx + 0.03);
  // E stays where it was, so the new a2 is its distance from the new Q.
  const E = { x: before.Qx + before.a2 * Math.cos(rad(before.theta2)), y: before.a2 * Math.sin(rad(before.theta2)) };
  expect(after.a2).not.toBe(before.a2);
  expect(after.a2).toBeCloseTo(Math.hypot(E.x - after.Qx, E.y), 9);
  for (const k of GEOMETRY_KEYS) if (k !== 'Qx' && k !== 'a2') expect(after[k]).toBe(before[k]);
  for (const k of POSE_KEYS) expect(after[k]).toBeCloseTo(before[k], 9);
  await expectPoseOnForward(page);
});

test('dragging A resizes the platform: h and b1, b2, b3 change, the pose stays', async ({ page }) => {
  const before = await readValues(page, [...GEOMETRY_KEYS, ...POSE_KEYS]);
  const at = await handleCentre(page, 'A');
  const G = await handleCentre(page, 'G');
  // Outwards along GA, so the platform grows.
  const k = 0.35;
  await drag(page, at, { x: at.x + (at.x - G.x) * k, y: at.y + (at.y - G.y) * k });
  const after = await readValues(page, [...GEOMETRY_KEYS, ...POSE_KEYS]);
  expect(after.h).toBeGreaterThan(before.h + 0.05);
  for (const key of ['b1', 'b2', 'b3'] as const) expect(after[key]).not.toBe(before[key]);
  for (const key of ['Qx', 'Rx', 'Ry', 'a1', 'a2', 'a3'] as const) expect(after[key]).toBe(before[key]);
  for (const key of POSE_KEYS) expect(after[key]).toBeCloseTo(before[key], 9);
  await expectPoseOnForward(page);
});

test('a URL restores the whole state, and the URL follows changes', async ({ page }) => {
  const g: ThreeRRRGeometry = { Qx: 2.1, Rx: 0.9, Ry: 1.8, h: 0.65, a1: 0.85, b1: 0.8, a2: 0.8, b2: 0.85, a3: 0.8, b3: 0.8 };
  const pose = { x: 1, y: 0.65, phi: rad(5) };
  expect(threeRRRInverseBranch(g, pose, [1, -1, 1])).not.toBeNull();
  const design = GEOMETRY_KEYS.map((k) => `${k}=${String(g[k])}`).join('&');
  await page.goto(`./?robot=3rrr&mode=ik&${design}&x=1&y=0.65&phi=5&wm=+-+`);
  await settle(page);
  await expect(page.locator(lab).getByRole('radio', { name: 'Inverse kinematics' })).toBeChecked();
  expect(await geometry(page)).toEqual(g);
  const v = await readValues(page, POSE_KEYS);
  expect([v.x, v.y]).toEqual([1, 0.65]);
  expect(v.phi).toBeCloseTo(5, 12);
  expect(await branch(page, 'data-working-modes')).toBe('+-+');
  await expectAnglesOnInverse(page);
  // Changes go back into the URL, and a reload restores them.
  const at = await handleCentre(page, 'G');
  await drag(page, at, { x: at.x + 15, y: at.y });
  const moved = await readValues(page, POSE_KEYS);
  await expect.poll(() => Math.abs(Number(new URL(page.url()).searchParams.get('x')) - moved.x)).toBeLessThan(1e-6);
  expect(new URL(page.url()).searchParams.get('robot')).toBe('3rrr');
  await page.reload();
  await settle(page);
  const restored = await readValues(page, POSE_KEYS);
  expect(restored.x).toBeCloseTo(moved.x, 6);
  expect(restored.phi).toBeCloseTo(moved.phi, 6);
  expect(await branch(page, 'data-working-modes')).toBe('+-+');
});

test('in forward mode phi in the URL selects the nearest root; invalid values are refused with a notice', async ({ page }) => {
  const t = await readValues(page, THETA_KEYS);
  const g = await geometry(page);
  const roots = threeRRRForward(g, [rad(t.theta1), rad(t.theta2), rad(t.theta3)]).filter((r) => r.real);
  const last = roots[roots.length - 1];
  if (!last || roots.length < 2) throw new Error('needs two real roots');
  await page.goto(`./?robot=3rrr&mode=fk&t1=${String(t.theta1)}&t2=${String(t.theta2)}&t3=${String(t.theta3)}&phi=${String(deg(last.phi.re) + 2)}&h=-1&wm=++`);
  await settle(page);
  expect(angleGap(await readValue(page, 'phi'), deg(last.phi.re))).toBeLessThan(1e-6);
  await expect(page.locator('.app-notices')).toContainText('h=-1');
  await expect(page.locator('.app-notices')).toContainText('wm=++');
  expect(await readValue(page, 'h')).toBe(0.7);
});

test('turning a crank until the chosen root turns complex: it is followed, drawn broken with a notice, never NaN; turning back restores it', async ({ page }) => {
  const start = await readValues(page, POSE_KEYS);
  await page.getByRole('button', { name: 'θ1', exact: true }).focus();
  let steps = 0;
  let sawAid = false;
  while ((await branch(page, 'data-root-real')) === 'true' && steps < 150) {
    await page.keyboard.press('ArrowRight');
    steps++;
    // The notice is drawn on the next frame: wait for it, or a busy machine could fold several steps into one frame
    // and never render the few steps where the aid shows.
    await settle(page);
    if (!sawAid && (await page.locator(`${lab} .notice.notice-info`).isVisible())) {
      sawAid = true;
      // The live region says it too, once the steps settle (the visible notice is not a second live region).
      await expect(page.locator('[data-testid="announcer"]')).toContainText('Close to a singularity');
      await expect(page.locator(`${lab} .notice`)).not.toHaveAttribute('role', 'status');
    }
  }
  await settle(page);
  expect(await branch(page, 'data-root-real')).toBe('false');
  expect(sawAid, 'the singularity aid showed up before the roots merged').toBe(true);
  await expect(page.locator(`${lab} .notice`)).toContainText(/complex/i);
  await expect(page.locator(`${lab} [data-param="x"]`)).toHaveText('—');
  for (const text of await readoutTexts(page)) expect(text).not.toMatch(/NaN|Infinity/);
  for (let i = 0; i < steps; i++) await page.keyboard.press('ArrowLeft');
  await settle(page);
  const back = await readValues(page, POSE_KEYS);
  expect(back.x).toBeCloseTo(start.x, 6);
  expect(back.y).toBeCloseTo(start.y, 6);
  expect(angleGap(back.phi, start.phi)).toBeLessThan(1e-4);
});

test('switching labs keeps each lab its own state', async ({ page }) => {
  const crank = await handleCentre(page, 'θ2');
  await drag(page, crank, { x: crank.x - 10, y: crank.y - 12 });
  const threeRRR = await readValues(page, [...THETA_KEYS, ...POSE_KEYS]);
  await page.getByRole('radio', { name: 'Five-bar' }).check();
  await settle(page);
  await expect(page.locator(`${lab}.lab-five-bar`)).toBeVisible();
  const five = await handleCentre(page, 'θ1');
  await drag(page, five, { x: five.x - 20, y: five.y + 15 });
  const fiveBar = await readValues(page, ['theta1', 'theta2', 'x', 'y']);
  await page.getByRole('radio', { name: '3RRR' }).check();
  await settle(page);
  expect(await readValues(page, [...THETA_KEYS, ...POSE_KEYS])).toEqual(threeRRR);
  await expect.poll(() => new URL(page.url()).searchParams.get('robot')).toBe('3rrr');
  await page.getByRole('radio', { name: 'Five-bar' }).check();
  await settle(page);
  expect(await readValues(page, ['theta1', 'theta2', 'x', 'y'])).toEqual(fiveBar);
});

test('handles have their names, touch targets of at least 44 CSS px, and p1 and p2 fit the viewport without scrolling', async ({ page }) => {
  for (const name of ['θ1', 'θ2', 'θ3', 'G', 'B', 'Q', 'R', 'D', 'E', 'F', 'A']) {
    const handle = page.locator(`${lab} [data-handle="${name}"]`);
    await expect(handle).toHaveAttribute('aria-label', name);
    if (name === 'G' || name === 'B') continue; // inactive in forward mode
    const box = await handle.boundingBox();
    // Sub-pixel translation can shave a few millionths of a pixel off the measured box.
    expect(box?.width).toBeGreaterThanOrEqual(43.99);
    expect(box?.height).toBeGreaterThanOrEqual(43.99);
  }
  const viewport = page.viewportSize();
  if (!viewport) throw new Error('no viewport');
  for (const selector of ['.panel-robot', '.panel-complex']) {
    const box = await page.locator(`${lab} ${selector}`).boundingBox();
    expect(box, selector).not.toBeNull();
    if (!box) continue;
    expect(box.y + box.height).toBeLessThanOrEqual(viewport.height + 1);
    expect(box.width).toBeGreaterThan(150);
  }
  await setMode(page, 'Inverse kinematics');
  await expect(page.locator(`${lab} .panel-complex`)).toBeHidden();
});

test(`${FUZZ_ACTIONS} random drags and taps in both modes leave no console error and no NaN`, async ({ page }, testInfo) => {
  // About a minute on an idle machine; the margin is for a loaded CI runner.
  test.setTimeout(180_000);
  // Another document before this one in the history: a gesture that went Back would leave the lab (issue 20 §3).
  await page.goto('./?robot=five-bar');
  await page.goto('./?robot=3rrr');
  await expect(page.locator('.lab:not([hidden]) [data-param="theta1"]')).toHaveAttribute('data-value', /\d/);
  const before = await labDocument(page);
  // Each project (device) plays its own sequence, so one CI run covers three.
  let seed = fuzzSeed(testInfo.project.name);
  const random = (): number => {
    seed = (seed * 1103515245 + 12345) % 2147483648;
    return seed / 2147483648;
  };
  const robot = await page.locator(`${lab} .panel-robot`).boundingBox();
  // p2 is only there in forward mode (the first half).
  let complex = await page.locator(`${lab} .panel-complex`).boundingBox();
  // Handle centres are read in one call every few gestures (they drift between reads, which is fine for random input).
  const centres = async (): Promise<{ x: number; y: number }[]> =>
    insideAny(
      await page.locator(`${lab} [data-handle]`).evaluateAll((els) =>
        els.map((e) => e.getBoundingClientRect()).filter((r) => r.width > 0 && r.x > 0 && r.y > 0).map((r) => ({ x: r.x + r.width / 2, y: r.y + r.height / 2 })),
      ),
      [robot, complex],
    );
  let targets = await centres();
  for (let i = 0; i < FUZZ_ACTIONS; i++) {
    if (i === FUZZ_ACTIONS / 2) {
      await setMode(page, 'Inverse kinematics');
      complex = null;
    }
    if (i % 5 === 0) targets = await centres();
    const panel = complex && random() < 0.2 ? complex : robot;
    if (!panel) continue;
    let from = { x: panel.x + random() * panel.width, y: panel.y + random() * panel.height };
    const target = targets[Math.floor(random() * targets.length)];
    if (random() < 0.6 && target) from = target;
    if (random() < 0.3) await tap(page, from);
    else await drag(page, from, { x: from.x + (random() - 0.5) * 160, y: from.y + (random() - 0.5) * 160 }, 3);
    if (i % 50 === 49) {
      for (const text of await readoutTexts(page)) expect(text).not.toMatch(/NaN|Infinity|undefined/);
    }
  }
  for (const text of await readoutTexts(page)) expect(text).not.toMatch(/NaN|Infinity|undefined/);
  await expectStillTheLab(page, before, 'after the random gestures');
});
