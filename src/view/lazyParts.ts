// Loads the lab's lazy parts: in a build as classic scripts from dist/lazy/ (these load in sandboxed frames, where
// dynamic import() is refused for want of CORS), in dev straight from the sources.
import lazyFiles, { sources as partSources } from 'virtual:lazy-parts';
import type * as DexterityPart from '../lazy/dexterityPart';
import type * as ExpressionPart from '../lazy/expressionPart';
import type * as SharePart from '../lazy/sharePart';
import type * as SpanishPart from '../lazy/spanishPart';
import type * as PathsPart from '../lazy/pathsPart';
import type * as EmbedPart from '../lazy/embedPart';
import type * as HintPart from '../lazy/hintPart';
import type * as TicksPart from '../lazy/ticksPart';
import type * as NoticePart from '../lazy/noticePart';

/**
 * Every lazy part, by name: each one's exports. The entries are listed in vite.config.ts; a robot's parts (its lazy
 * views, the robot itself) are added by its folder (src/robots/<robot>/parts.ts, a declaration merge), so that shared
 * code names no robot.
 */
export interface LazyParts {
  share: typeof SharePart;
  expression: typeof ExpressionPart;
  spanish: typeof SpanishPart;
  dexterity: typeof DexterityPart;
  paths: typeof PathsPart;
  embed: typeof EmbedPart;
  hint: typeof HintPart;
  /** The complex φ plane's plot (box, grid, zoom-adaptive ticks), shared by the legs-triangle robots. */
  ticks: typeof TicksPart;
  notice: typeof NoticePart;
}

type PartName = keyof LazyParts;

// Folded away in a build (import.meta.env.DEV is false there), so the sources do not become module chunks. A part's
// source is the entry vite.config.ts lists for its name (the build's list: scripts/classicChunksPlugin.ts).
const devSources: Readonly<Record<string, () => Promise<unknown>>> | null = import.meta.env.DEV ? partSources : null;

/** A part's source in dev, by its name. */
function devSource(sources: Readonly<Record<string, () => Promise<unknown>>>, name: string): Promise<unknown> {
  const load = sources[name];
  return load ? load() : Promise.reject(new Error(`lazy part ${name} has no source`));
}

const loading = new Map<string, Promise<unknown>>();

/** Loads a part's script; a part not in the build, not loaded or defining nothing is refused with its name. */
function loadScript<T>(name: string): Promise<T> {
  const hash = lazyFiles[name];
  const refused = new Error(`lazy part ${name}`);
  if (!hash) return Promise.reject(refused);
  return new Promise((resolve, reject) => {
    const script = document.createElement('script');
    // The file name classicChunksPlugin gives the part (lazyFile there).
    script.src = new URL(`./lazy/${name}-${hash}.js`, document.baseURI).href;
    script.async = true;
    script.onload = () => {
      const part = (window as unknown as Record<string, unknown>)[`__mparolaLazy_${name}`];
      if (part) resolve(part as T);
      else reject(refused);
    };
    script.onerror = () => {
      script.remove();
      reject(refused);
    };
    document.head.append(script);
  });
}

/** The part's exports, loaded once; a failed load (offline before the first visit cached it) is retried next time. */
export function loadPart<K extends PartName>(name: K): Promise<LazyParts[K]> {
  // The module's exports are the part's (a dev server runs the sources as they are built).
  return loadNamedPart(name, devSources ? () => devSource(devSources, name) as Promise<LazyParts[K]> : null);
}

/**
 * A part its owner names and types (a robot's tools, issue 21: src/robots/<robot>/tools/, listed in vite.config.ts),
 * loaded once like the parts above. `dev` imports its source in dev; pass `import.meta.env.DEV ? () => import(…) : null`,
 * which a build folds to null, so the source does not become a module chunk.
 */
export function loadNamedPart<T>(name: string, dev: (() => Promise<T>) | null): Promise<T> {
  const known = loading.get(name) as Promise<T> | undefined;
  if (known) return known;
  const promise = dev ? dev() : loadScript<T>(name);
  loading.set(name, promise);
  promise.catch(() => loading.delete(name));
  return promise;
}
