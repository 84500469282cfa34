// Vite build and Vitest settings: relative base so dist/ works from any static host and any sub-path.
import { defineConfig } from 'vitest/config';
import { inlineEntryPlugin } from './scripts/inlineEntryPlugin.js';
import { serviceWorkerPlugin } from './scripts/serviceWorkerPlugin.js';
import { classicChunksPlugin } from './scripts/classicChunksPlugin.js';

export default defineConfig({
  base: './',
  // The entry is inlined into index.html so the lab starts even in a sandboxed iframe (opaque origin); then dist/sw.js
  // precaches the whole build, so the lab works offline after one visit (README: Offline and installing).
  // Parts not needed to study the robot load on first use, as classic scripts (scripts/classicChunksPlugin.ts).
  plugins: [
    classicChunksPlugin({
      share: 'src/lazy/sharePart.ts',
      expression: 'src/lazy/expressionPart.ts',
      spanish: 'src/lazy/spanishPart.ts',
      dexterity: 'src/lazy/dexterityPart.ts',
      taskCurves: 'src/robots/threeRRR/lazy/taskCurvesPart.ts',
      slice: 'src/robots/threeRRR/lazy/slicePart.ts',
      threeRPRSlice: 'src/robots/threeRPR/lazy/threeRPRSlicePart.ts',
      paths: 'src/lazy/pathsPart.ts',
      embed: 'src/lazy/embedPart.ts',
      hint: 'src/lazy/hintPart.ts',
      ticks: 'src/lazy/ticksPart.ts',
      notice: 'src/lazy/noticePart.ts',
      // Robots other than the default one (issue 21 §3): they use the page's modules through src/view/robotKit.ts.
      threeRRR: { entry: 'src/robots/threeRRR/threeRRRPart.ts', kit: true },
      // Each robot's tools for the shared features (issue 21): its dexterity adapter (also its map worker) and its path adapter.
      fiveBarDexterity: 'src/robots/fiveBar/tools/dexterityPart.ts',
      fiveBarPaths: 'src/robots/fiveBar/tools/pathTools.ts',
      threeRRRDexterity: 'src/robots/threeRRR/tools/dexterityPart.ts',
      threeRRRPaths: 'src/robots/threeRRR/tools/pathTools.ts',
      threeRPR: { entry: 'src/robots/threeRPR/threeRPRPart.ts', kit: true },
      threeRPRTaskCurves: 'src/robots/threeRPR/lazy/taskCurvesPart.ts',
      threeRPRDexterity: 'src/robots/threeRPR/tools/dexterityPart.ts',
      threeRPRPaths: 'src/robots/threeRPR/tools/pathTools.ts',
    }),
    inlineEntryPlugin(),
    serviceWorkerPlugin(),
  ],
  build: {
    target: 'es2022',
    outDir: 'dist',
    assetsInlineLimit: 0,
    sourcemap: false,
    // The lazy parts are classic scripts (classicChunksPlugin), never module-preloaded: the polyfill would be 0.5 KB of
    // the first load for nothing.
    modulePreload: { polyfill: false },
    // Building the lazy parts takes most of the build by design: no timing warning about it.
    rolldownOptions: { checks: { bundlerTimings: false } },
  },
  // The frame benchmark serves the build cross-origin isolated, which gives performance.now() 5 µs resolution instead of 100 µs.
  preview: process.env.BENCH_ISOLATED
    ? { headers: { 'Cross-Origin-Opener-Policy': 'same-origin', 'Cross-Origin-Embedder-Policy': 'require-corp' } }
    : {},
  test: {
    include: ['tests/**/*.test.ts'],
    // bench/browser holds the Playwright frame benchmark, not Vitest benches.
    benchmark: { include: ['bench/*.bench.ts'] },
    environment: 'node',
    // Property tests run thousands of cases: on a loaded 2-core machine the 5 s default timed them out (not a hang).
    testTimeout: 30_000,
  },
});
