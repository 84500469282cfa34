// Whole-frame benchmark: scripted touch drags on a throttled phone, measured from a Chromium trace as the renderer main thread's top-level task time per move, against the control page in the same run.
import { readFileSync } from 'node:fs';
import { test, type Browser, type CDPSession, type Page } from '@playwright/test';
import { mainThreadTaskTime } from './traceTasks';

type Kind = 'control' | 'input' | 'geometry' | 'tap' | 'play';
type Scenario = {
  name: string;
  kind: Kind;
  url: string;
  mode?: 'Inverse kinematics';
  /** data-handle of what the finger grabs (or taps); for 'play', the CSS selector of the Play button. */
  handle: string;
  /** Finger offset in CSS px at t ∈ (0, 1]. */
  path: (t: number) => { dx: number; dy: number };
};

/** Moves per drag, one per two animation frames (issue 9). */
const MOVES = 40;
const TAPS = 10;
const ROUNDS = Number(process.env.BENCH_ROUNDS ?? 3);
/** Targets, as a ratio to the control page's figure in the same run (issue 9 §2). */
const TARGET: Record<Exclude<Kind, 'control'>, number> = { input: 1.25, tap: 1.25, geometry: 1.75, play: 1.25 };

const loop = (ax: number, ay: number) => (t: number) => ({ dx: ax * Math.sin(2 * Math.PI * t), dy: ay * Math.sin(4 * Math.PI * t) });
const circle = (r: number) => (t: number) => ({ dx: r * Math.sin(2 * Math.PI * t), dy: r * Math.cos(2 * Math.PI * t) - r });
const FIVE = './?robot=five-bar&bench';
const RRR = './?robot=3rrr&bench';
const RPR = './?robot=3rpr&bench';
/**
 * The control page (floor.html) does the least a drag frame can: one canvas line, one moved element, one text. It is
 * the yardstick: absolute times drift on these shared machines, ratios to it in the same run hold.
 */
const CONTROL_URL = './bench-control.html';
const allScenarios: Scenario[] = [
  { name: 'control page', kind: 'control', url: CONTROL_URL, handle: 'control', path: loop(40, 30) },
  { name: 'five-bar θ1', kind: 'input', url: FIVE, handle: 'θ1', path: loop(40, 30) },
  { name: 'five-bar θ2', kind: 'input', url: FIVE, handle: 'θ2', path: loop(40, 30) },
  { name: 'five-bar θ1θ2 (p2)', kind: 'input', url: FIVE, handle: 'θ1θ2', path: circle(60) },
  { name: 'five-bar P (inverse)', kind: 'input', url: FIVE, mode: 'Inverse kinematics', handle: 'P', path: loop(60, 40) },
  { name: 'five-bar A2', kind: 'geometry', url: FIVE, handle: 'A2', path: loop(30, 30) },
  { name: 'five-bar B1', kind: 'geometry', url: FIVE, handle: 'B1', path: loop(30, 30) },
  { name: 'five-bar B2', kind: 'geometry', url: FIVE, handle: 'B2', path: loop(30, 30) },
  { name: '3RRR θ1', kind: 'input', url: RRR, handle: 'θ1', path: loop(30, 25) },
  { name: '3RRR θ2', kind: 'input', url: RRR, handle: 'θ2', path: loop(30, 25) },
  { name: '3RRR θ3', kind: 'input', url: RRR, handle: 'θ3', path: loop(30, 25) },
  { name: '3RRR G (inverse)', kind: 'input', url: RRR, mode: 'Inverse kinematics', handle: 'G', path: loop(40, 30) },
  { name: '3RRR B (inverse)', kind: 'input', url: RRR, mode: 'Inverse kinematics', handle: 'B', path: circle(25) },
  { name: '3RRR Q', kind: 'geometry', url: RRR, handle: 'Q', path: loop(20, 20) },
  { name: '3RRR R', kind: 'geometry', url: RRR, handle: 'R', path: loop(20, 20) },
  { name: '3RRR D', kind: 'geometry', url: RRR, handle: 'D', path: loop(20, 20) },
  { name: '3RRR E', kind: 'geometry', url: RRR, handle: 'E', path: loop(20, 20) },
  { name: '3RRR F', kind: 'geometry', url: RRR, handle: 'F', path: loop(20, 20) },
  { name: '3RRR A', kind: 'geometry', url: RRR, handle: 'A', path: loop(20, 20) },
  { name: '3RRR root tap', kind: 'tap', url: RRR, handle: 'root', path: () => ({ dx: 0, dy: 0 }) },
  // The 3-RPR's drags, each beside its 3RRR counterpart (a leg like a crank, B1 like G, φ like B, B2 and A3 like D and R).
  { name: '3-RPR ρ1', kind: 'input', url: RPR, handle: 'ρ1', path: loop(30, 25) },
  { name: '3-RPR ρ3', kind: 'input', url: RPR, handle: 'ρ3', path: loop(30, 25) },
  { name: '3-RPR B1 (inverse)', kind: 'input', url: RPR, mode: 'Inverse kinematics', handle: 'B1', path: loop(40, 30) },
  { name: '3-RPR φ (inverse)', kind: 'input', url: RPR, mode: 'Inverse kinematics', handle: 'φ', path: circle(25) },
  { name: '3-RPR A3', kind: 'geometry', url: RPR, handle: 'A3', path: loop(20, 20) },
  { name: '3-RPR B2', kind: 'geometry', url: RPR, handle: 'B2', path: loop(20, 20) },
  { name: '3-RPR root tap', kind: 'tap', url: RPR, handle: 'root', path: () => ({ dx: 0, dy: 0 }) },
  // Issue 13: a path played back (a tap on Play, 80 frames, each moving the robot), per update: the target of an input drag.
  { name: 'five-bar path playback (inverse)', kind: 'play', url: `${FIVE}&mode=ik&path=seg_0.5_1.85_1_1.2`, handle: '.path-play', path: () => ({ dx: 0, dy: 0 }) },
  { name: '3RRR path playback (forward)', kind: 'play', url: `${RRR}&path=joint_-35_82.2_-157.2_5_42.2_-117.2`, handle: '.path-play', path: () => ({ dx: 0, dy: 0 }) },
  { name: '3-RPR path playback (forward)', kind: 'play', url: `${RPR}&path=joint_1.513_0.978_0.76_1.613_0.878_0.86`, handle: '.path-play', path: () => ({ dx: 0, dy: 0 }) },
  // Issue 12: the same drags with the dexterity map shown (a geometry drag recomputes it as drafts in the worker).
  { name: 'five-bar θ1, map', kind: 'input', url: `${FIVE}&dex=map,vel`, handle: 'θ1', path: loop(40, 30) },
  { name: 'five-bar B1, map', kind: 'geometry', url: `${FIVE}&dex=map`, handle: 'B1', path: loop(30, 30) },
  { name: '3RRR θ1, map', kind: 'input', url: `${RRR}&dex=map,vel`, handle: 'θ1', path: loop(30, 25) },
  { name: '3RRR D, map', kind: 'geometry', url: `${RRR}&dex=map`, handle: 'D', path: loop(20, 20) },
  { name: '3-RPR ρ1, map', kind: 'input', url: `${RPR}&dex=map,vel`, handle: 'ρ1', path: loop(30, 25) },
  { name: '3-RPR B2, map', kind: 'geometry', url: `${RPR}&dex=map`, handle: 'B2', path: loop(20, 20) },
];
/** BENCH_ONLY=regex keeps the scenarios whose name matches (the control page always runs): for quick A/B probes. */
const only = process.env.BENCH_ONLY ? new RegExp(process.env.BENCH_ONLY) : null;
const scenarios = allScenarios.filter((s) => s.kind === 'control' || !only || only.test(s.name));

/**
 * The paired ratio: each scenario's figure over the control page measured around it in the same round (every
 * PAIR_EVERY scenarios), interpolated to its place, then the median over rounds. A column beside the issue's ratio
 * (medians over rounds, one control per round): this machine's speed drifts within a round, and the neighbouring
 * control drifts with it.
 */
const PAIR_EVERY = 5;

/** The control page's figure at a scenario's place in the round, linear between the nearest measurements around it. */
function yardstickAt(yardsticks: readonly { at: number; ms: number }[], at: number): number {
  const before = [...yardsticks].reverse().find((y) => y.at <= at) ?? yardsticks[0];
  const after = yardsticks.find((y) => y.at > at) ?? before;
  if (!before || !after) return Number.NaN;
  if (after.at === before.at) return before.ms;
  return before.ms + ((after.ms - before.ms) * (at - before.at)) / (after.at - before.at);
}

const median = (xs: number[]): number => {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? (s[m] as number) : ((s[m - 1] as number) + (s[m] as number)) / 2;
};

async function frames(page: Page, n: number): Promise<void> {
  await page.evaluate(
    (count) =>
      new Promise<void>((resolve) => {
        let left = count;
        const step = (): void => {
          if (--left <= 0) resolve();
          else requestAnimationFrame(step);
        };
        requestAnimationFrame(step);
      }),
    n,
  );
}

/** Waits until the page has nothing left to do: a frame, then an idle period. */
async function idle(page: Page): Promise<void> {
  await frames(page, 2);
  await page.evaluate(() => new Promise<void>((resolve) => requestIdleCallback(() => { resolve(); }, { timeout: 2000 })));
}

async function centre(page: Page, selector: string): Promise<{ x: number; y: number }> {
  const box = await page.locator(selector).first().boundingBox();
  if (!box) throw new Error(`no element ${selector}`);
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

async function drag(session: CDPSession, page: Page, s: Scenario, { x, y }: { x: number; y: number }): Promise<number> {
  await session.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y, id: 1 }] });
  for (let i = 1; i <= MOVES; i++) {
    const { dx, dy } = s.path(i / MOVES);
    await session.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: x + dx, y: y + dy, id: 1 }] });
    await frames(page, 2);
  }
  await session.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await idle(page);
  return MOVES;
}

/** Where the root discs are (a tap selects a root, it moves no disc). */
async function discCentres(page: Page): Promise<{ x: number; y: number }[]> {
  const centres: { x: number; y: number }[] = [];
  for (let i = 0; i < TAPS; i++) centres.push(await centre(page, `[data-handle="root${(i % 6) + 1}"]`));
  return centres;
}

/** Taps the root discs in turn (each tap selects another root), waiting until the page is idle after each. */
async function taps(session: CDPSession, page: Page, centres: readonly { x: number; y: number }[]): Promise<number> {
  for (const { x, y } of centres) {
    await session.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y, id: 1 }] });
    await session.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await idle(page);
  }
  return centres.length;
}

/**
 * Taps Play, lets the path play for 2·MOVES frames, then taps it again (pause). Playback moves the robot on every frame
 * (a drag here on every other one), so its figure is per update: one draw of the lab, as the control page's per move.
 */
async function play(session: CDPSession, page: Page, { x, y }: { x: number; y: number }): Promise<number> {
  await session.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y, id: 1 }] });
  await session.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await frames(page, 2 * MOVES);
  await session.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y, id: 1 }] });
  await session.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await idle(page);
  return 2 * MOVES;
}

type Measured = { wholeMs: number; cpuMs: number; scriptMs: number };

async function measure(browser: Browser, page: Page, s: Scenario): Promise<Measured> {
  await page.goto(s.url);
  if (s.mode) await page.getByRole('radio', { name: s.mode }).check();
  // Gestures start once the page has done its idle-time work (the JIT warm-up), as a student's first drag comes a
  // moment after load; every frame of the gesture itself is measured, the first ones included.
  await page.waitForFunction(() => (window as unknown as { __idleWorkDone?: boolean }).__idleWorkDone === true);
  // A linked path opens the path bar once its lazy part is in, with the path tracked.
  if (s.kind === 'play') await page.locator(s.handle).first().waitFor({ state: 'visible' });
  const session = await page.context().newCDPSession(page);
  await session.send('Emulation.setCPUThrottlingRate', { rate: 4 });
  await idle(page);
  await page.evaluate(() => {
    (window as unknown as { __frameWork: number[] }).__frameWork.length = 0;
  });
  // Where the finger goes is found before the trace starts: the harness's DOM queries are not the page's work.
  const centres = s.kind === 'tap' ? await discCentres(page) : [await centre(page, s.kind === 'play' ? s.handle : `[data-handle="${s.handle}"]`)];
  await browser.startTracing(page, { categories: ['devtools.timeline', 'disabled-by-default-devtools.timeline'] });
  const start = centres[0] as { x: number; y: number };
  const count = s.kind === 'tap' ? await taps(session, page, centres) : s.kind === 'play' ? await play(session, page, start) : await drag(session, page, s, start);
  const trace = await browser.stopTracing();
  const script = await page.evaluate(() => (window as unknown as { __frameWork: number[] }).__frameWork.reduce((a, b) => a + b, 0));
  await session.send('Emulation.setCPUThrottlingRate', { rate: 1 });
  await session.detach();
  const tasks = mainThreadTaskTime(JSON.parse(trace.toString('utf8')) as unknown);
  return { wholeMs: tasks.wall / count, cpuMs: tasks.cpu / count, scriptMs: script / count };
}

test('whole-frame cost per move, as a ratio to the control page', async ({ page, browser }) => {
  test.setTimeout(60 * 60_000);
  const body = readFileSync(new URL('floor.html', import.meta.url), 'utf8');
  // Served like the lab (cross-origin isolated, so performance.now() has the same resolution).
  await page.route('**/bench-control.html', (route) =>
    route.fulfill({ body, headers: { 'Content-Type': 'text/html', 'Cross-Origin-Opener-Policy': 'same-origin', 'Cross-Origin-Embedder-Policy': 'require-corp' } }),
  );
  const whole = new Map<string, number[]>(scenarios.map((s) => [s.name, []]));
  const script = new Map<string, number[]>(scenarios.map((s) => [s.name, []]));
  const cpu = new Map<string, number[]>(scenarios.map((s) => [s.name, []]));
  const paired = new Map<string, number[]>(scenarios.map((s) => [s.name, []]));
  const controlScenario = scenarios.find((s) => s.kind === 'control');
  for (let round = 0; round < ROUNDS; round++) {
    // The control page again every PAIR_EVERY scenarios and at the round's end, for the paired ratio (not the median).
    const yardsticks: { at: number; ms: number }[] = [];
    const measured: { name: string; at: number; ms: number }[] = [];
    for (const [at, s] of scenarios.entries()) {
      if (controlScenario && s !== controlScenario && at % PAIR_EVERY === 0) yardsticks.push({ at, ms: (await measure(browser, page, controlScenario)).wholeMs });
      const m = await measure(browser, page, s);
      whole.get(s.name)?.push(m.wholeMs);
      script.get(s.name)?.push(m.scriptMs);
      cpu.get(s.name)?.push(m.cpuMs);
      if (s === controlScenario) yardsticks.push({ at, ms: m.wholeMs });
      else measured.push({ name: s.name, at, ms: m.wholeMs });
      if (process.env.BENCH_VERBOSE) console.log(`  ${s.name}: ${m.wholeMs.toFixed(2)} ms (cpu ${m.cpuMs.toFixed(2)}, script ${m.scriptMs.toFixed(2)})`);
    }
    if (controlScenario) yardsticks.push({ at: scenarios.length, ms: (await measure(browser, page, controlScenario)).wholeMs });
    for (const m of measured) paired.get(m.name)?.push(m.ms / yardstickAt(yardsticks, m.at));
    console.log(`round ${String(round + 1)} of ${String(ROUNDS)} done`);
  }
  const control = median(whole.get('control page') ?? []);
  const controlCpu = median(cpu.get('control page') ?? []);
  const lines = [
    `Whole frame: renderer main thread, top-level tasks per move (per tap), median of ${ROUNDS} interleaved rounds; CPU 4×, ${MOVES} moves / ${TAPS} taps`,
    `${'scenario'.padEnd(22)} ${'ms/move'.padStart(8)} ${'× control'.padStart(10)} ${'target'.padStart(7)}    ${'cpu ×'.padStart(6)} ${'paired ×'.padStart(8)} ${'script ms'.padStart(9)}  rounds (ms)`,
  ];
  let misses = 0;
  for (const s of scenarios) {
    const w = median(whole.get(s.name) ?? []);
    const ratio = w / control;
    const target = s.kind === 'control' ? undefined : TARGET[s.kind];
    const ok = target === undefined || ratio <= target;
    if (!ok) misses++;
    lines.push(
      `${s.name.padEnd(22)} ${w.toFixed(2).padStart(8)} ${ratio.toFixed(2).padStart(10)} ${(target ? `≤ ${target.toFixed(2)}` : '').padStart(7)} ${ok ? ' ok' : ' --'} ${(median(cpu.get(s.name) ?? []) / controlCpu).toFixed(2).padStart(6)} ${(s.kind === 'control' ? '' : median(paired.get(s.name) ?? []).toFixed(2)).padStart(8)} ${median(script.get(s.name) ?? []).toFixed(2).padStart(9)}  ${(whole.get(s.name) ?? []).map((v) => v.toFixed(1)).join(' ')}`,
    );
  }
  lines.push(misses === 0 ? 'every scenario meets its target' : `${misses} scenario(s) over target`);
  console.log(lines.join('\n'));
});
