// Files of issue 13 §4: the CSV, a PNG of the panels and an SVG of p1, downloaded, or shown in a dialog to copy where downloads are blocked (a sandboxed frame).
import type { CanvasPanel } from '../CanvasPanel';
import { VectorSketch } from '../vectorSketch';
import { copyText } from '../clipboard';
import type { PathWords } from '../../i18n/pathWords';

const SVG_NS = 'http://www.w3.org/2000/svg';

/** A sandboxed frame without allow-same-origin has an opaque origin, and its downloads are blocked. */
export const downloadsBlocked = (): boolean => window.origin === 'null';

/** Saves `blob` as `name` through a download link; false where it cannot (the caller shows the dialog instead). */
export function download(name: string, blob: Blob): boolean {
  if (downloadsBlocked()) return false;
  try {
    const url = URL.createObjectURL(blob);
    const a = document.createElement('a');
    a.href = url;
    a.download = name;
    a.hidden = true;
    document.body.append(a);
    a.click();
    a.remove();
    window.setTimeout(() => {
      URL.revokeObjectURL(url);
    }, 10_000);
    return true;
  } catch {
    return false;
  }
}

/** A modal dialog with the text (and Copy) or an image to save by hand. */
export function showCopyDialog(text: PathWords, title: string, content: { text: string } | { image: string }): HTMLDialogElement {
  const dialog = document.createElement('dialog');
  dialog.className = 'path-dialog';
  const heading = document.createElement('h2');
  heading.textContent = title;
  dialog.append(heading);
  const row = document.createElement('div');
  row.className = 'path-dialog-buttons';
  if ('text' in content) {
    const area = document.createElement('textarea');
    area.readOnly = true;
    area.value = content.text;
    area.rows = 8;
    area.setAttribute('aria-label', title);
    dialog.append(area);
    const copy = document.createElement('button');
    copy.type = 'button';
    copy.textContent = text.copy;
    copy.addEventListener('click', () => {
      area.select();
      void copyText(content.text).then((ok) => {
        if (ok) copy.textContent = text.copied;
      });
    });
    row.append(copy);
  } else {
    const img = document.createElement('img');
    img.src = content.image;
    img.alt = title;
    dialog.append(img);
  }
  const close = document.createElement('button');
  close.type = 'button';
  close.textContent = text.close;
  close.addEventListener('click', () => {
    dialog.close();
    dialog.remove();
  });
  row.append(close);
  dialog.append(row);
  document.body.append(dialog);
  dialog.showModal();
  return dialog;
}

/**
 * A panel drawn again, every layer (grid, curves and path, robot), into a standalone SVG document on the panel's
 * background. Not a copy of the page's SVG: on the page the moving labels and p2's root discs are HTML (issue 9).
 */
export function panelSvg(panel: CanvasPanel): string {
  const w = panel.width, h = panel.height;
  const svg = document.createElementNS(SVG_NS, 'svg');
  svg.setAttribute('xmlns', SVG_NS);
  svg.setAttribute('width', String(w));
  svg.setAttribute('height', String(h));
  svg.setAttribute('viewBox', `0 0 ${String(w)} ${String(h)}`);
  for (const layer of panel.layers) {
    const group = document.createElementNS(SVG_NS, 'g');
    svg.append(group);
    const sketch = new VectorSketch(group);
    sketch.begin();
    layer(sketch, panel.transform, w, h);
    sketch.end();
  }
  return new XMLSerializer().serializeToString(svg);
}

const loadImage = (src: string): Promise<HTMLImageElement> =>
  new Promise((resolve, reject) => {
    const img = new Image();
    img.onload = () => {
      resolve(img);
    };
    img.onerror = () => {
      reject(new Error('image'));
    };
    img.src = src;
  });

/** The panels side by side in one PNG, each drawn again as its SVG (panelSvg). */
export async function panelsPng(panels: readonly CanvasPanel[]): Promise<{ blob: Blob | null; dataUrl: string }> {
  const shown = panels.filter((p) => p.width > 0 && !p.element.hidden && p.element.offsetParent !== null);
  const gap = 8;
  const width = shown.reduce((sum, p) => sum + p.width, 0) + gap * Math.max(0, shown.length - 1);
  const height = Math.max(1, ...shown.map((p) => p.height));
  const canvas = document.createElement('canvas');
  canvas.width = Math.max(1, width);
  canvas.height = height;
  const ctx = canvas.getContext('2d');
  if (!ctx) return { blob: null, dataUrl: '' };
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  let x = 0;
  for (const p of shown) {
    try {
      const img = await loadImage(`data:image/svg+xml;charset=utf-8,${encodeURIComponent(panelSvg(p))}`);
      ctx.drawImage(img, x, 0, p.width, p.height);
    } catch {
      // A panel that does not render as an image stays blank in the file.
    }
    x += p.width + gap;
  }
  const dataUrl = canvas.toDataURL('image/png');
  const blob = await new Promise<Blob | null>((resolve) => {
    canvas.toBlob(resolve, 'image/png');
  });
  return { blob, dataUrl };
}
