// Vite build plugin: builds each lazily loaded part of the lab as a classic script (IIFE) in dist/lazy/, so it loads in a sandboxed iframe too.
//
// Why not import(): a sandboxed frame has an opaque origin, and module scripts (dynamic imports included) are fetched with
// CORS, which most static hosts do not grant; a classic <script src> is not. Each part is built on its own with its own
// copy of what it imports, so a lazy part must not rely on module state shared with the page (it gets what it needs as
// arguments). The page finds the files through the virtual module `virtual:lazy-parts` (name → hashed file name).
import { createHash } from 'node:crypto';
import type { OutputChunk, RolldownOutput } from 'rolldown';
import { build, type Plugin } from 'vite';

const VIRTUAL_ID = 'virtual:lazy-parts';
const RESOLVED_ID = `\0${VIRTUAL_ID}`;

/** The global a part's IIFE assigns its exports to (a top-level `var` in a classic script is a property of window). */
export const lazyGlobal = (name: string): string => `__mparolaLazy_${name}`;

async function buildPart(name: string, entry: string): Promise<string> {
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
    },
  });
  const outputs = (Array.isArray(result) ? result : [result]) as RolldownOutput[];
  const chunk = outputs.flatMap((o) => o.output).find((o): o is OutputChunk => o.type === 'chunk' && o.isEntry);
  if (!chunk) throw new Error(`lazy part ${name}: the build produced no script`);
  return chunk.code;
}

export function classicChunksPlugin(parts: Record<string, string>): Plugin {
  const files = new Map<string, { fileName: string; code: string }>();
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
        const hash = createHash('sha256').update(code).digest('hex').slice(0, 8);
        files.set(name, { fileName: `lazy/${name}-${hash}.js`, code });
      }
    },
    resolveId(id) {
      return id === VIRTUAL_ID ? RESOLVED_ID : null;
    },
    load(id) {
      if (id !== RESOLVED_ID) return null;
      // In dev the page imports the sources directly (see src/view/lazyParts.ts): the map is empty there, and `sources`
      // imports each part's entry.
      const map = Object.fromEntries([...files].map(([name, f]) => [name, f.fileName]));
      const sources = isBuild
        ? 'null'
        : `{${Object.entries(parts).map(([name, entry]) => `${JSON.stringify(name)}: () => import(${JSON.stringify(`/${entry}`)})`).join(', ')}}`;
      return `export default ${JSON.stringify(map)};\nexport const sources = ${sources};`;
    },
    generateBundle() {
      for (const { fileName, code } of files.values()) this.emitFile({ type: 'asset', fileName, source: code });
    },
  };
}
