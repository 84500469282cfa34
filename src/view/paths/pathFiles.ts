// Files of issue 13 §4: the CSV, a PNG of the panels on screen (p1 and p2 side by side, issue 20 §5) and an SVG of p1, downloaded, or shown in a dialog to copy where downloads are blocked (a sandboxed frame).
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
 * A panel drawn again, every layer (grid, curves and path, robot) or those given, into a standalone SVG document on
 * the panel's background, `scale` times its CSS size. Not a copy of the page's SVG: on the page the moving labels and
 * p2's root discs are HTML (issue 9).
 */
export function panelSvg(panel: CanvasPanel, layers = panel.layers, scale = 1): string {
  const w = panel.width, h = panel.height;
  const svg = document.createElementNS(SVG_NS, 'svg');
  svg.setAttribute('xmlns', SVG_NS);
  svg.setAttribute('width', String(w * scale));
  svg.setAttribute('height', String(h * scale));
  svg.setAttribute('viewBox', `0 0 ${String(w)} ${String(h)}`);
  for (const layer of layers) {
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

/** A panel is in the file when it is on screen: laid out, not hidden (a panel the plots replace is not). */
export const panelShown = (p: CanvasPanel): boolean => p.width > 0 && p.height > 0 && !p.element.hidden && p.element.offsetParent !== null;

/** The gap between panels in the PNG, in CSS px. */
export const PNG_GAP = 8;
/** The PNG's pixels per CSS px: sharp on a slide or a HiDPI screen, whatever the device that made it. */
export const PNG_SCALE = 2;

async function drawLayers(ctx: CanvasRenderingContext2D, panel: CanvasPanel, layers: CanvasPanel['layers']): Promise<void> {
  try {
    // Rastered at the file's scale (its width and height), not stretched from the CSS size.
    const img = await loadImage(`data:image/svg+xml;charset=utf-8,${encodeURIComponent(panelSvg(panel, layers, PNG_SCALE))}`);
    ctx.drawImage(img, 0, 0, panel.width, panel.height);
  } catch {
    // A layer that does not render as an image stays blank in the file.
  }
}

/** The rasters under the drawing (a dexterity map, the slice's region counts), where and as the page shows them. */
function drawRasters(ctx: CanvasRenderingContext2D, panel: CanvasPanel, box: DOMRect): void {
  for (const raster of panel.element.querySelectorAll<HTMLCanvasElement>(':scope > canvas')) {
    if (raster.hidden || raster.width === 0 || raster.offsetParent === null) continue;
    const r = raster.getBoundingClientRect();
    const style = getComputedStyle(raster);
    ctx.save();
    ctx.globalAlpha = Number(style.opacity) || 0;
    ctx.imageSmoothingEnabled = style.imageRendering !== 'pixelated';
    ctx.drawImage(raster, r.left - box.left, r.top - box.top, r.width, r.height);
    ctx.restore();
  }
}

/**
 * p2's root discs, which on the page are their handles (HTML, styles.css .handle-root): the disc with its ring and
 * number, and the chosen root's square, at the sizes the stylesheet gives them.
 */
function drawRootDiscs(ctx: CanvasRenderingContext2D, panel: CanvasPanel, box: DOMRect): void {
  for (const disc of panel.handleLayer.querySelectorAll<HTMLElement>('.root-disc')) {
    const r = disc.getBoundingClientRect();
    if (r.width === 0) continue;
    const x = r.left + r.width / 2 - box.left, y = r.top + r.height / 2 - box.top;
    if (x < 0 || y < 0 || x > panel.width || y > panel.height) continue;
    const style = getComputedStyle(disc);
    ctx.beginPath();
    ctx.arc(x, y, r.width / 2 - 0.75, 0, 2 * Math.PI);
    ctx.fillStyle = style.backgroundColor;
    ctx.fill();
    ctx.lineWidth = 1.5;
    ctx.strokeStyle = '#1f2a44';
    ctx.stroke();
    ctx.fillStyle = style.color;
    ctx.font = `700 ${style.fontSize} ${style.fontFamily}`;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillText(disc.textContent, x, y + 0.5);
    if (disc.parentElement?.dataset.chosen !== undefined) {
      ctx.lineWidth = 2.5;
      ctx.strokeStyle = '#000000';
      ctx.strokeRect(x - 13, y - 13, 26, 26);
    }
  }
}

/** Where a panel is drawn in the PNG (CSS px). */
export type PngPlace = { panel: CanvasPanel; x: number; y: number };

/**
 * Where each panel on screen goes in the PNG: the columns side by side, a column's panels one under the other (p2's
 * complex plane above its slice, as the side column shows them), PNG_GAP apart; panels not on screen are left out.
 */
export function pngLayout(columns: readonly (readonly CanvasPanel[])[]): { places: PngPlace[]; width: number; height: number } {
  const places: PngPlace[] = [];
  let x = 0, height = 0;
  for (const column of columns.map((c) => c.filter(panelShown)).filter((c) => c.length > 0)) {
    if (places.length > 0) x += PNG_GAP;
    let y = 0, width = 0;
    for (const panel of column) {
      if (y > 0) y += PNG_GAP;
      places.push({ panel, x, y });
      y += panel.height;
      width = Math.max(width, panel.width);
    }
    height = Math.max(height, y);
    x += width;
  }
  return { places, width: Math.max(1, x), height: Math.max(1, height) };
}

/**
 * The panels in one PNG (pngLayout, PNG_SCALE pixels per CSS px), each drawn again from its layers (panelSvg), with the
 * rasters under them and the root discs over them as the page shows them.
 */
export async function panelsPng(columns: readonly (readonly CanvasPanel[])[]): Promise<{ blob: Blob | null; dataUrl: string }> {
  const layout = pngLayout(columns);
  const canvas = document.createElement('canvas');
  canvas.width = layout.width * PNG_SCALE;
  canvas.height = layout.height * PNG_SCALE;
  const ctx = canvas.getContext('2d');
  if (!ctx) return { blob: null, dataUrl: '' };
  ctx.scale(PNG_SCALE, PNG_SCALE);
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(0, 0, layout.width, layout.height);
  for (const { panel: p, x, y } of layout.places) {
    const box = p.element.getBoundingClientRect();
    const [grid, ...above] = p.layers;
    ctx.save();
    ctx.translate(x, y);
    ctx.beginPath();
    ctx.rect(0, 0, p.width, p.height);
    ctx.clip();
    await drawLayers(ctx, p, grid ? [grid] : []);
    drawRasters(ctx, p, box);
    await drawLayers(ctx, p, above);
    drawRootDiscs(ctx, p, box);
    ctx.restore();
  }
  const dataUrl = canvas.toDataURL('image/png');
  const blob = await new Promise<Blob | null>((resolve) => {
    canvas.toBlob(resolve, 'image/png');
  });
  return { blob, dataUrl };
}
