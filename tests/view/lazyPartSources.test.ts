// The dev server finds every lazy part by its name in vite.config.ts's list (the build's own), not by a file-name convention: each part the page loads is listed, and dev imports exactly the listed file.
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import type { Plugin } from 'vite';
import { describe, expect, test } from 'vitest';
import config from '../../vite.config';

const RESOLVED_ID = '\0virtual:lazy-parts';

/** The classic-chunks plugin of vite.config.ts, with its virtual module as a dev server (or a build) serves it. */
function virtualModule(command: 'serve' | 'build'): string {
  const plugin = (config.plugins ?? []).flat().find((p): p is Plugin => typeof p === 'object' && p !== null && 'name' in p && p.name === 'm-parola:classic-chunks');
  if (!plugin) throw new Error('no classic-chunks plugin in vite.config.ts');
  // A hook is a function or { handler }; these two take no plugin context.
  const hook = (h: unknown): ((arg: unknown) => unknown) => (typeof h === 'function' ? h : (h as { handler: unknown }).handler) as (arg: unknown) => unknown;
  hook(plugin.configResolved)({ command });
  return String(hook(plugin.load)(RESOLVED_ID));
}

/** Every name the sources pass to loadPart('…'). */
function loadedNames(dir: string, out = new Set<string>()): Set<string> {
  for (const f of readdirSync(dir)) {
    const path = join(dir, f);
    if (statSync(path).isDirectory()) loadedNames(path, out);
    else if (path.endsWith('.ts')) for (const m of readFileSync(path, 'utf8').matchAll(/loadPart\('([A-Za-z]+)'\)/g)) out.add(m[1] as string);
  }
  return out;
}

describe('lazy part sources in dev', () => {
  const dev = virtualModule('serve');
  const sources = new Map([...dev.matchAll(/"([A-Za-z]+)": \(\) => import\("\/([^"]+)"\)/g)].map((m) => [m[1] as string, m[2] as string]));

  test('every part the page loads has its listed source, and the file is there', () => {
    const names = [...loadedNames('src')];
    expect(names.length).toBeGreaterThan(10);
    for (const name of names) {
      expect(sources.get(name), name).toBeDefined();
      expect(existsSync(sources.get(name) ?? ''), `${name}: ${sources.get(name) ?? ''}`).toBe(true);
    }
  });

  test("two robots' files of one name are two parts (the 3RRR's and the 3-RPR's taskCurvesPart.ts)", () => {
    expect(sources.get('taskCurves')).toBe('src/robots/threeRRR/lazy/taskCurvesPart.ts');
    expect(sources.get('threeRPRTaskCurves')).toBe('src/robots/threeRPR/lazy/taskCurvesPart.ts');
  });

  test('a build carries no sources (its first load does not grow)', () => {
    expect(virtualModule('build')).toMatch(/export const sources = null;$/);
  });
});
