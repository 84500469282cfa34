// Vite build plugin: inlines the entry script and stylesheet into index.html, so the lab starts in a sandboxed iframe (opaque origin) where module scripts and stylesheets fetched with CORS are refused.
import type { Plugin, Rollup } from 'vite';

type OutputAsset = Rollup.OutputAsset;
type OutputChunk = Rollup.OutputChunk;

const escapeScript = (code: string): string => code.replace(/<\/script/gi, '<\\/script').replace(/<!--/g, '<\\!--');
const escapeStyle = (css: string): string => css.replace(/<\/style/gi, '<\\/style');

/**
 * The entry's code with its lazy imports made relative to index.html: Vite writes them relative to the entry's own
 * folder (assets/), and an inline module resolves them against the page instead.
 */
function fromPageRoot(entry: OutputChunk): string {
  const folder = entry.fileName.includes('/') ? entry.fileName.slice(0, entry.fileName.lastIndexOf('/') + 1) : '';
  let code = entry.code;
  for (const target of entry.dynamicImports) {
    if (!folder || !target.startsWith(folder)) continue;
    const relative = `./${target.slice(folder.length)}`;
    code = code.split(`\`${relative}\``).join(`\`./${target}\``).split(`"${relative}"`).join(`"./${target}"`).split(`'${relative}'`).join(`'./${target}'`);
  }
  return code;
}

export function inlineEntryPlugin(): Plugin {
  return {
    name: 'm-parola:inline-entry',
    apply: 'build',
    generateBundle: {
      // After Vite has written index.html, and (by plugin order) before the service worker hashes the bundle.
      order: 'post',
      handler(_options, bundle) {
        const html = bundle['index.html'] as OutputAsset | undefined;
        if (!html || typeof html.source !== 'string') return;
        let page = html.source;
        const chunks = Object.values(bundle).filter((o): o is OutputChunk => o.type === 'chunk');
        for (const entry of chunks.filter((c) => c.isEntry)) {
          // A lazy chunk importing the entry would evaluate it a second time from the file, so such an entry stays a file.
          if (chunks.some((c) => c !== entry && c.imports.includes(entry.fileName))) continue;
          const tag = new RegExp(`<script type="module" crossorigin src="\\./${entry.fileName.replace(/[.]/g, '\\.')}"></script>`);
          if (!tag.test(page)) continue;
          page = page.replace(tag, () => `<script type="module">${escapeScript(fromPageRoot(entry))}</script>`);
          // Deleting from the bundle is how a Rollup/Rolldown plugin drops an output file.
          // eslint-disable-next-line @typescript-eslint/no-dynamic-delete
          delete bundle[entry.fileName];
        }
        for (const asset of Object.values(bundle).filter((o): o is OutputAsset => o.type === 'asset' && o.fileName.endsWith('.css'))) {
          const tag = new RegExp(`<link rel="stylesheet" crossorigin href="\\./${asset.fileName.replace(/[.]/g, '\\.')}">`);
          if (!tag.test(page) || typeof asset.source !== 'string') continue;
          const css = asset.source;
          page = page.replace(tag, () => `<style>${escapeStyle(css)}</style>`);
          // eslint-disable-next-line @typescript-eslint/no-dynamic-delete
          delete bundle[asset.fileName];
        }
        html.source = page;
      },
    },
  };
}
