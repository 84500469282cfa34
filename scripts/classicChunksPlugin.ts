// Vite build plugin: builds each lazily loaded part of the lab as a classic script (IIFE) in dist/lazy/, so it loads in a sandboxed iframe too.
//
// Why not import(): a sandboxed frame has an opaque origin, and module scripts (dynamic imports included) are fetched with
// CORS, which most static hosts do not grant; a classic <script src> is not. Each part is built on its own with its own
// copy of what it imports, so a lazy part must not rely on module state shared with the page (it gets what it needs as
// arguments) — except a robot part (`kit: true`), whose src/view/robotKit.ts is left out of it and read from the global
// the page sets (the page's own instances: frame scheduler, panels, drag state, loaded parts). The page finds the files
// through the virtual module `virtual:lazy-parts` (name → the hash in its file name lazy/<name>-<hash>.js: the map is in
// the first load, and the file names would repeat what it can rebuild).
import { createHash } from 'node:crypto';
import type { OutputChunk, RolldownOutput } from 'rolldown';
import { build, type Plugin } from 'vite';

const VIRTUAL_ID = 'virtual:lazy-parts';
const RESOLVED_ID = `\0${VIRTUAL_ID}`;

/** A built part's file in dist/ (src/view/lazyParts.ts builds the same name from the virtual module's hash). */
export const lazyFile = (name: string, hash: string): string => `lazy/${name}-${hash}.js`;

/** The global a part's IIFE assigns its exports to (a top-level `var` in a classic script is a property of window). */
export const lazyGlobal = (name: string): string => `__mparolaLazy_${name}`;

/** A part's entry, and whether it is a robot part that takes the page's kit (src/view/robotKit.ts) from a global. */
export type PartEntry = string | { entry: string; kit: true };

/** The robot kit module, by its resolved path or its import specifier (the global is ROBOT_KIT_GLOBAL in robotKit.ts). */
const KIT = /(?:^|[\\/])view[\\/]robotKit(?:\.ts)?$/;
const KIT_GLOBAL = '__mparolaKit';

async function buildPart(name: string, part: PartEntry): Promise<string> {
  const entry = typeof part === 'string' ? part : part.entry;
  const kit = typeof part !== 'string';
  const result = await build({
    configFile: false,
    logLevel: 'warn',
    publicDir: false,
    build: {
      write: false,
      target: 'es2022',
      minify: true,
      emptyOutDir: false,
      copyPublicDir: false,
      lib: { entry, formats: ['iife'], name: lazyGlobal(name), fileName: () => `${name}.js` },
      ...(kit ? { rolldownOptions: { external: (id: string) => KIT.test(id), output: { globals: (id: string) => (KIT.test(id) ? KIT_GLOBAL : id) } } } : {}),
    },
  });
  const outputs = (Array.isArray(result) ? result : [result]) as RolldownOutput[];
  const chunk = outputs.flatMap((o) => o.output).find((o): o is OutputChunk => o.type === 'chunk' && o.isEntry);
  if (!chunk) throw new Error(`lazy part ${name}: the build produced no script`);
  // A part that imported the kit by another path would carry a second copy of the page's modules, with their own state.
  if (kit && !chunk.code.includes(KIT_GLOBAL)) throw new Error(`robot part ${name}: the kit is not taken from ${KIT_GLOBAL}`);
  return chunk.code;
}

/**
 * In dev, each part's loader from the same list the build uses, as the source of a module: a part is found by its
 * name, not by a file-name convention (two robots' taskCurvesPart.ts once met in a glob and the 3RRR loaded the 3-RPR's).
 */
function devSources(parts: Record<string, PartEntry>): string {
  const entries = Object.entries(parts).map(([name, part]) => {
    const entry = typeof part === 'string' ? part : part.entry;
    return `${JSON.stringify(name)}: () => import(${JSON.stringify(`/${entry}`)})`;
  });
  return `{ ${entries.join(', ')} }`;
}

export function classicChunksPlugin(parts: Record<string, PartEntry>): Plugin {
  const files = new Map<string, { hash: string; code: string }>();
  let isBuild = false;
  return {
    name: 'm-parola:classic-chunks',
    configResolved(config) {
      isBuild = config.command === 'build';
    },
    async buildStart() {
      if (!isBuild) return;
      for (const [name, entry] of Object.entries(parts)) {
        const code = await buildPart(name, entry);
        // Six hex digits tell a part's versions apart (the map of hashes is in the first load).
        const hash = createHash('sha256').update(code).digest('hex').slice(0, 6);
        files.set(name, { hash, code });
      }
    },
    resolveId(id) {
      return id === VIRTUAL_ID ? RESOLVED_ID : null;
    },
    load(id) {
      if (id !== RESOLVED_ID) return null;
      // In dev the page imports the sources directly (see src/view/lazyParts.ts), so the map is empty there, and
      // `sources` gives each part's entry from this plugin's own list (a build has none: the first load stays as it is).
      const map = Object.fromEntries([...files].map(([name, f]) => [name, f.hash]));
      const sources = isBuild ? 'null' : devSources(parts);
      return `export default ${JSON.stringify(map)};\nexport const sources = ${sources};`;
    },
    generateBundle() {
      for (const [name, { hash, code }] of files) this.emitFile({ type: 'asset', fileName: lazyFile(name, hash), source: code });
    },
  };
}
