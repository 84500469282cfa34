// Loads the lab's lazy parts: in a build as classic scripts from dist/lazy/ (these load in sandboxed frames, where
// dynamic import() is refused for want of CORS), in dev straight from the sources (the entries of vite.config.ts).
import lazyFiles, { sources } from 'virtual:lazy-parts';
import type { ThreeRPRGeometry, ThreeRRRGeometry } from '../core';
import type * as DexterityPart from '../lazy/dexterityPart';
import type * as ExpressionPart from '../lazy/expressionPart';
import type * as SharePart from '../lazy/sharePart';
import type * as SpanishPart from '../lazy/spanishPart';
import type * as TaskCurvesPart from '../robots/threeRRR/lazy/taskCurvesPart';
import type { SlicePartModule } from '../lazy/slicePart';
import type * as PathsPart from '../lazy/pathsPart';
import type * as EmbedPart from '../lazy/embedPart';
import type * as HintPart from '../lazy/hintPart';
import type * as TicksPart from '../lazy/ticksPart';
import type * as NoticePart from '../lazy/noticePart';

/** Every lazy part, by name: each one's exports. The entries are listed in vite.config.ts. */
export interface LazyParts {
  share: typeof SharePart;
  expression: typeof ExpressionPart;
  spanish: typeof SpanishPart;
  dexterity: typeof DexterityPart;
  taskCurves: typeof TaskCurvesPart;
  /** The 3RRR's and the 3-RPR's slice parts (src/robots/<robot>/lazy/slicePart.ts, the shared slice on each one's adapter). */
  slice: SlicePartModule<ThreeRRRGeometry>;
  threeRPRSlice: SlicePartModule<ThreeRPRGeometry>;
  paths: typeof PathsPart;
  embed: typeof EmbedPart;
  hint: typeof HintPart;
  ticks: typeof TicksPart;
  notice: typeof NoticePart;
}

type PartName = keyof LazyParts;

// Folded away in a build (import.meta.env.DEV is false there), so the sources do not become module chunks. In dev the
// virtual module imports each entry of vite.config.ts (classicChunksPlugin), so this file names no robot's part.
const devSources = import.meta.env.DEV ? sources : null;

/**
 * The URL of a built part's script, for a part that runs as a Web Worker (it defines no exports for the page); in dev
 * the source, run as a module worker. Null when the build has no such part.
 */
export function lazyPartUrl(name: string): string | null {
  if (import.meta.env.DEV) return new URL(`src/lazy/${name}.ts`, document.baseURI).href;
  const file = lazyFiles[name];
  return file ? new URL(`./${file}`, document.baseURI).href : null;
}

const loading = new Map<PartName, Promise<unknown>>();

function loadScript<K extends PartName>(name: K): Promise<LazyParts[K]> {
  const file = lazyFiles[name];
  if (!file) return Promise.reject(new Error(`lazy part ${name} is not in this build`));
  return new Promise((resolve, reject) => {
    const script = document.createElement('script');
    script.src = new URL(`./${file}`, document.baseURI).href;
    script.async = true;
    script.onload = () => {
      const part = (window as unknown as Record<string, unknown>)[`__mparolaLazy_${name}`];
      if (part) resolve(part as LazyParts[K]);
      else reject(new Error(`lazy part ${name} loaded but defined nothing`));
    };
    script.onerror = () => {
      script.remove();
      reject(new Error(`lazy part ${name} could not be loaded`));
    };
    document.head.append(script);
  });
}

/** The part's exports, loaded once; a failed load (offline before the first visit cached it) is retried next time. */
export function loadPart<K extends PartName>(name: K): Promise<LazyParts[K]> {
  const known = loading.get(name) as Promise<LazyParts[K]> | undefined;
  if (known) return known;
  const source = devSources?.[name];
  const promise = devSources ? (source ? (source() as Promise<LazyParts[K]>) : Promise.reject(new Error(`lazy part ${name} is not in vite.config.ts`))) : loadScript(name);
  loading.set(name, promise);
  promise.catch(() => loading.delete(name));
  return promise;
}
