// Frame-work benchmark: scripted ~300-frame drags on a throttled phone; prints p50, p95 and frames over 16.7 ms per scenario.
import { readFileSync } from 'node:fs';
import { test, type CDPSession, type Page } from '@playwright/test';

type Scenario = { name: string; url: string; mode?: 'Inverse kinematics'; handle: string; path: (t: number) => { dx: number; dy: number } };

const FRAMES = 300;
/**
 * The control page (floor.html) does the least a drag frame can: one canvas line, one moved element, one text. Its
 * figures are this machine's floor under the same throttling, so the lab's figures can be read against it.
 */
const CONTROL_URL = './bench-control.html';
const scenarios: Scenario[] = [
  { name: 'control: 1 line, 1 move, 1 text', url: CONTROL_URL, handle: 'control', path: (t) => ({ dx: 40 * Math.sin(2 * Math.PI * t), dy: 30 * Math.sin(4 * Math.PI * t) }) },
  { name: 'five-bar forward: θ1 drag', url: './?robot=five-bar&bench', handle: 'θ1', path: (t) => ({ dx: 40 * Math.sin(2 * Math.PI * t), dy: 30 * Math.sin(4 * Math.PI * t) }) },
  { name: 'five-bar forward: θ1θ2 drag', url: './?robot=five-bar&bench', handle: 'θ1θ2', path: (t) => ({ dx: 60 * Math.sin(2 * Math.PI * t), dy: 60 * Math.cos(2 * Math.PI * t) - 60 }) },
  { name: 'five-bar inverse: P drag', url: './?robot=five-bar&bench', mode: 'Inverse kinematics', handle: 'P', path: (t) => ({ dx: 60 * Math.sin(2 * Math.PI * t), dy: 40 * Math.sin(4 * Math.PI * t) }) },
  { name: 'five-bar geometry: B1 drag', url: './?robot=five-bar&bench', handle: 'B1', path: (t) => ({ dx: 30 * Math.sin(2 * Math.PI * t), dy: 30 * Math.sin(4 * Math.PI * t) }) },
  // 3RRR (issue 3 §4): every forward frame solves the sextic, follows the roots and redraws p2 and the workspace at the new φ.
  { name: '3RRR forward: θ1 drag, p2 shown', url: './?robot=3rrr&bench', handle: 'θ1', path: (t) => ({ dx: 30 * Math.sin(2 * Math.PI * t), dy: 25 * Math.sin(4 * Math.PI * t) }) },
  { name: '3RRR inverse: G drag', url: './?robot=3rrr&bench', mode: 'Inverse kinematics', handle: 'G', path: (t) => ({ dx: 40 * Math.sin(2 * Math.PI * t), dy: 30 * Math.sin(4 * Math.PI * t) }) },
  { name: '3RRR inverse: B drag', url: './?robot=3rrr&bench', mode: 'Inverse kinematics', handle: 'B', path: (t) => ({ dx: 25 * Math.sin(2 * Math.PI * t), dy: 25 * Math.cos(2 * Math.PI * t) - 25 }) },
  { name: '3RRR geometry: D drag', url: './?robot=3rrr&bench', handle: 'D', path: (t) => ({ dx: 20 * Math.sin(2 * Math.PI * t), dy: 20 * Math.sin(4 * Math.PI * t) }) },
];

const percentile = (sorted: number[], p: number): number => sorted[Math.min(sorted.length - 1, Math.floor(p * sorted.length))] ?? Number.NaN;

async function touchDrag(session: CDPSession, page: Page, x: number, y: number, s: Scenario): Promise<void> {
  await session.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y, id: 1 }] });
  for (let i = 1; i <= FRAMES; i++) {
    const { dx, dy } = s.path(i / FRAMES);
    await session.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: x + dx, y: y + dy, id: 1 }] });
    // One move per frame, as a finger on a 60 Hz screen.
    await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(resolve)));
  }
  await session.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
}

for (const s of scenarios) {
  test(s.name, async ({ page }) => {
    if (s.url === CONTROL_URL) {
      const body = readFileSync(new URL('floor.html', import.meta.url), 'utf8');
      // Served like the lab (cross-origin isolated, so performance.now() has the same 5 µs resolution).
      await page.route('**/bench-control.html', (route) =>
        route.fulfill({ body, headers: { 'Content-Type': 'text/html', 'Cross-Origin-Opener-Policy': 'same-origin', 'Cross-Origin-Embedder-Policy': 'require-corp' } }),
      );
    }
    await page.goto(s.url);
    if (s.mode) await page.getByRole('radio', { name: s.mode }).check();
    // Drags start once the page has done its idle-time work (the JIT warm-up), as a student's first drag comes a moment
    // after load; the frames of the drag itself are all measured, the first ones included.
    await page.waitForFunction(() => (window as unknown as { __idleWorkDone?: boolean }).__idleWorkDone === true);
    const session = await page.context().newCDPSession(page);
    await session.send('Emulation.setCPUThrottlingRate', { rate: 4 });
    const box = await page.locator(`[data-handle="${s.handle}"]`).boundingBox();
    if (!box) throw new Error(`no handle ${s.handle}`);
    await page.evaluate(() => {
      (window as unknown as { __frameWork: number[] }).__frameWork.length = 0;
    });
    await touchDrag(session, page, box.x + box.width / 2, box.y + box.height / 2, s);
    const frames = await page.evaluate(() => [...(window as unknown as { __frameWork: number[] }).__frameWork]);
    const sorted = [...frames].sort((a, b) => a - b);
    const over = frames.filter((ms) => ms > 16.7).length;
    console.log(
      `${s.name.padEnd(32)} frames ${String(frames.length).padStart(4)}  p50 ${percentile(sorted, 0.5).toFixed(2)} ms  p95 ${percentile(sorted, 0.95).toFixed(2)} ms  max ${(sorted[sorted.length - 1] ?? 0).toFixed(2)} ms  over 16.7 ms: ${over}`,
    );
  });
}
