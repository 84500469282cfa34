// Vite plugin: on `vite build`, emits dist/sw.js from src/serviceWorker/sw.template.js with a precache list of every built file.
import { createHash } from 'node:crypto';
import { readdirSync, readFileSync } from 'node:fs';
import { join, relative, sep } from 'node:path';
import type { Plugin, ResolvedConfig } from 'vite';

const SW_FILE = 'sw.js';
const TEMPLATE = new URL('../src/serviceWorker/sw.template.js', import.meta.url);

/** Every file under `dir`, as POSIX paths relative to it. */
function filesUnder(dir: string): string[] {
  return readdirSync(dir, { recursive: true, withFileTypes: true })
    .filter((entry) => entry.isFile())
    .map((entry) => relative(dir, join(entry.parentPath, entry.name)).split(sep).join('/'));
}

/** Replaces `placeholder` exactly once, so a renamed placeholder in the template fails the build instead of shipping a broken worker. */
function fill(source: string, placeholder: string, value: string): string {
  const parts = source.split(placeholder);
  if (parts.length !== 2) throw new Error(`${placeholder} must occur exactly once in the service worker template`);
  return parts.join(value);
}

export function serviceWorkerPlugin(): Plugin {
  let config: ResolvedConfig | undefined;
  return {
    name: 'm-parola:service-worker',
    apply: 'build',
    configResolved(resolved) {
      config = resolved;
    },
    generateBundle: {
      // After Vite's own plugins, so index.html and every chunk (lazy ones included) are already in the bundle.
      order: 'post',
      handler(_options, bundle) {
        const contents = new Map<string, string | Uint8Array>();
        for (const [fileName, output] of Object.entries(bundle)) {
          contents.set(fileName, output.type === 'chunk' ? output.code : output.source);
        }
        // Vite copies public/ into dist/ outside the bundle, so those files are listed from disk.
        const publicDir = config?.publicDir;
        if (publicDir && config?.build.copyPublicDir !== false) {
          for (const file of filesUnder(publicDir)) if (!contents.has(file)) contents.set(file, readFileSync(join(publicDir, file)));
        }
        contents.delete(SW_FILE);
        // Source maps and build manifests are for tools, not for the page.
        const urls = [...contents.keys()].filter((file) => !file.endsWith('.map') && !file.startsWith('.vite/')).sort();
        // The cache name hashes names and contents: any change (even to an unhashed file such as the manifest) makes a new
        // sw.js, which the browser installs into a fresh cache; the old cache is deleted when the new worker activates.
        const hash = createHash('sha256');
        for (const url of urls) hash.update(url).update('\0').update(contents.get(url) ?? '').update('\0');
        const cacheName = `m-parola-${hash.digest('hex').slice(0, 12)}`;
        let source = readFileSync(TEMPLATE, 'utf8');
        source = fill(source, '= PRECACHE_URLS;', `= ${JSON.stringify(urls)};`);
        source = fill(source, '= CACHE_NAME;', `= ${JSON.stringify(cacheName)};`);
        source = source.replace(/^\/\* global .*\*\/\n/m, '');
        this.emitFile({ type: 'asset', fileName: SW_FILE, source });
      },
    },
  };
}
