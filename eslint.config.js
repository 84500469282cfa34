// ESLint flat config: typescript-eslint strict type-checked rules, plus the one-way import rule (view → model → core).
import js from '@eslint/js';
import tseslint from 'typescript-eslint';
import globals from 'globals';
import { existsSync, readdirSync } from 'node:fs';
import { dirname, join, relative, sep } from 'node:path';

const domGlobals = Object.keys(globals.browser).filter((name) => !(name in globals.es2021));

// Robot folders (issue 21): every folder in src/core (its kinematics) and in src/robots (its lab) belongs to one robot;
// the files beside them are shared. A new robot's folders count as soon as they exist.
const folders = (dir) => {
  const path = join(import.meta.dirname, dir);
  return existsSync(path) ? readdirSync(path, { withFileTypes: true }).filter((e) => e.isDirectory()).map((e) => e.name) : [];
};
const robotNames = new Set([...folders('src/core'), ...folders('src/robots')]);

// Imports that cross the robot boundaries today, each one listed so the rule is real and the list only shrinks: a
// target is a path without extension, or a folder ending in '/'. An entry that is no longer used is reported, so it
// goes when its import goes.
const robotImportExceptions = {
  // The core's public index names every robot (issue 21 keeps it: outside code imports the core through it).
  'src/core/index.ts': ['src/core/fiveBar', 'src/core/threeRRR', 'src/core/threeRPR'],
};

/** The robot a path (repo-relative, '/'-separated) belongs to, or null for shared code. */
function robotOf(path) {
  const m = /^src\/(?:core|robots)\/([^/]+)(?:\/|$)/.exec(path);
  return m && m[1] && robotNames.has(m[1]) ? m[1] : null;
}

/** Why `from` may not import `to` (both repo-relative, without extension), or null when it may. */
function boundaryBroken(from, to) {
  if (from.startsWith('src/core/') && !to.startsWith('src/core/')) return 'src/core imports nothing outside src/core.';
  const mine = robotOf(from);
  const theirs = robotOf(to);
  if (mine && theirs && mine !== theirs) return `the ${mine} folders may not import another robot's folder (${theirs}).`;
  if (/^src\/robots\/[^/]+\/model\//.test(from) && /^src\/(?:view|lazy|robots\/[^/]+\/(?:view|lazy))(?:\/|$)|^src\/main$/.test(to)) {
    return "a robot's model may not import view code (views, lazy parts, main).";
  }
  // Shared code: everything in src outside the robot folders but the registry beside them in src/robots/.
  if (!mine && !/^src\/robots\/[^/]+$/.test(from) && theirs) return `shared code may not import a robot's folder (${theirs}).`;
  return null;
}

/**
 * A robot's view code (its declaration, its part, its views) takes the page's view modules and words only through
 * src/view/robotKit.ts: a robot built as a lazy part gets the kit from the page, and any other import of the page's
 * modules would be a copy with its own state (a second frame scheduler, panel set, drag count, loaded-parts map).
 * Types may come from anywhere; a robot's model and its worker-capable lazy parts never see the kit. The views shared
 * by robots of one kind (src/view/legsTriangle/: the 3RRR's and the 3-RPR's complex φ plane and slice switch) are
 * robot view code too: they take the page through the kit, and only robot code imports them.
 */
function kitBroken(from, to, typeOnly) {
  if (typeOnly) return null;
  const library = /^src\/view\/legsTriangle\//;
  // The page itself never imports the robots' view library: its modules are bundled into each robot part that uses them.
  if (library.test(to) && !library.test(from) && !/^src\/robots\//.test(from)) {
    return "src/view/legsTriangle/ is the robots' view library, bundled into their parts: only robot code imports it.";
  }
  if (!/^src\/robots\/[^/]+\/(?:view\/.+|[^/]+)$/.test(from) && !library.test(from)) return null;
  if (!/^src\/(?:view|i18n)(?:\/|$)/.test(to) || to === 'src/view/robotKit' || library.test(to)) return null;
  return "a robot's view code takes the page's view modules and words from src/view/robotKit.ts (types aside).";
}

const layers = {
  rules: {
    'robot-boundaries': {
      meta: {
        type: 'problem',
        schema: [],
        docs: { description: 'Import boundaries between shared code and the robot folders (issue 21).' },
      },
      create(context) {
        const from = relative(import.meta.dirname, context.filename).split(sep).join('/');
        const allowed = robotImportExceptions[from] ?? [];
        const used = new Set();
        const check = (node, typeOnly = false) => {
          const spec = node && typeof node.value === 'string' ? node.value : null;
          if (spec === null) return;
          if (!spec.startsWith('.')) {
            if (from.startsWith('src/core/')) {
              context.report({ node, message: `${from} may not import '${spec}': src/core imports nothing outside src/core.` });
            }
            return;
          }
          const to = join(dirname(from), spec).split(sep).join('/').replace(/\.(?:ts|js)$/, '').replace(/\/index$/, '');
          const kit = kitBroken(from, to, typeOnly);
          if (kit) context.report({ node, message: `${from} may not import ${to}: ${kit}` });
          const reason = boundaryBroken(from, to);
          if (reason === null) return;
          const exception = allowed.find((a) => (a.endsWith('/') ? to.startsWith(a) : to === a));
          if (exception) used.add(exception);
          else context.report({ node, message: `${from} may not import ${to}: ${reason}` });
        };
        return {
          ImportDeclaration: (node) => check(node.source, node.importKind === 'type' || (node.specifiers.length > 0 && node.specifiers.every((x) => x.importKind === 'type'))),
          ExportNamedDeclaration: (node) => check(node.source, node.exportKind === 'type'),
          ExportAllDeclaration: (node) => check(node.source, node.exportKind === 'type'),
          ImportExpression: (node) => check(node.source),
          TSImportType: (node) => check(node.source ?? node.argument?.literal, true),
          'Program:exit': (node) => {
            for (const a of allowed) {
              if (used.has(a)) continue;
              const message = `eslint.config.js lists ${a} as an import exception of ${from}, which no longer needs it: remove it.`;
              context.report({ node, message });
            }
          },
        };
      },
    },
  },
};

export default tseslint.config(
  { ignores: ['dist/', 'node_modules/', 'test-results/', 'playwright-report/', 'coverage/', 'shots/', 'scripts/_*'] },
  js.configs.recommended,
  ...tseslint.configs.strictTypeChecked,
  {
    languageOptions: {
      parserOptions: { projectService: true, tsconfigRootDir: import.meta.dirname },
      globals: { ...globals.browser, ...globals.node },
    },
    rules: {
      '@typescript-eslint/restrict-template-expressions': ['error', { allowNumber: true }],
    },
  },
  {
    // The core is pure kinematics: no DOM, no model, no view.
    files: ['src/core/**/*.ts'],
    languageOptions: { globals: { ...globals.es2021 } },
    rules: {
      'no-restricted-globals': ['error', ...domGlobals.map((name) => ({ name, message: 'src/core must not use the DOM.' }))],
      'no-restricted-imports': ['error', { patterns: [
        { group: ['**/model/**', '**/view/**', '../model', '../view', '**/main'], message: 'src/core may not import model or view code.' },
      ] }],
    },
  },
  {
    // The models (shared and each robot's) derive state from the core; they never touch views.
    files: ['src/model/**/*.ts', 'src/robots/*/model/**/*.ts'],
    rules: {
      'no-restricted-imports': ['error', { patterns: [
        { group: ['**/view/**', '../view', '**/main'], message: 'A model may not import view code.' },
      ] }],
    },
  },
  {
    // Robot folders and shared code (issue 21): see robotImportExceptions above for today's crossings.
    files: ['src/**/*.ts'],
    plugins: { layers },
    rules: { 'layers/robot-boundaries': 'error' },
  },
  {
    files: ['**/*.js', '**/*.mjs'],
    ...tseslint.configs.disableTypeChecked,
  },
);
