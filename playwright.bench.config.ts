// Browser frame benchmark: phone emulation with 4× CPU throttling, scripted drags; prints p50/p95 frame work (npm run bench:browser).
import { defineConfig, devices } from '@playwright/test';
import { chromiumLaunchOptions } from './e2e/support/browser';

// BENCH_PORT lets parallel worktrees benchmark at once (each on its own port).
const port = Number(process.env.BENCH_PORT ?? 4174);

export default defineConfig({
  testDir: 'bench/browser',
  testMatch: '**/*.bench.ts',
  workers: 1,
  timeout: 180_000,
  reporter: [['list']],
  // Service workers blocked: once the lab's worker controls the origin, the control page's request would bypass
  // page.route (and round 2 waited forever for a page that never came).
  use: { baseURL: `http://127.0.0.1:${port}/`, launchOptions: chromiumLaunchOptions(), ...devices['Pixel 7'], browserName: 'chromium', serviceWorkers: 'block' },
  webServer: {
    command: `npx vite build --logLevel warn && node scripts/report-size.mjs && BENCH_ISOLATED=1 npx vite preview --host 127.0.0.1 --port ${port} --strictPort --bypass-lock`,
    url: `http://127.0.0.1:${port}/`,
    reuseExistingServer: false,
    timeout: 120_000,
    stdout: 'pipe',
  },
});
