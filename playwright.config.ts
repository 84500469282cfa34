// Playwright: desktop (mouse), phone and tablet (real touch through CDP) projects on Chromium, against the built site.
import { defineConfig, devices } from '@playwright/test';
import { chromiumLaunchOptions } from './e2e/support/browser';

const port = Number(process.env.E2E_PORT ?? 4173);

export default defineConfig({
  testDir: 'e2e',
  testMatch: '**/*.spec.ts',
  // The dev server's smoke test runs in its own project only.
  testIgnore: '**/devServer.spec.ts',
  fullyParallel: true,
  workers: 2,
  retries: 0,
  timeout: 60_000,
  reporter: process.env.CI ? [['list']] : [['list']],
  use: {
    baseURL: `http://127.0.0.1:${port}/`,
    launchOptions: chromiumLaunchOptions(),
    trace: 'off',
  },
  projects: [
    // Tests tagged @touch-only need a touch screen (two fingers at once): not the mouse's project.
    { name: 'desktop', grepInvert: /@touch-only/, use: { ...devices['Desktop Chrome'], viewport: { width: 1280, height: 800 } } },
    // Tests tagged @desktop-only check the build itself, not the device, and @once ones do not depend on the device
    // (link round trips, keyboard walks): they run once, in the desktop project.
    { name: 'phone', grepInvert: /@desktop-only|@once/, use: { ...devices['Pixel 7'], browserName: 'chromium' } },
    // The tablet repeats what depends on its screen size (picking among close targets, layout, undo buttons); the
    // gestures themselves are the phone's touch, and CI must stay under 20 minutes.
    {
      name: 'tablet',
      testMatch: ['**/picking.spec.ts', '**/layout.spec.ts', '**/undo.spec.ts'],
      grepInvert: /@desktop-only|@once/,
      use: { ...devices['Galaxy Tab S4'], browserName: 'chromium' },
    },
    // `npm run dev` as a student or a developer runs it: the sources through the Vite dev server (the spec starts it), lazy parts included.
    {
      name: 'dev',
      testMatch: '**/devServer.spec.ts',
      testIgnore: [],
      use: { ...devices['Desktop Chrome'], viewport: { width: 1280, height: 800 } },
    },
  ],
  webServer: {
    command: `npx vite build --logLevel warn && npx vite preview --host 127.0.0.1 --port ${port} --strictPort --bypass-lock`,
    url: `http://127.0.0.1:${port}/`,
    reuseExistingServer: !process.env.CI,
    timeout: 120_000,
  },
});
