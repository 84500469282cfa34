// A Canvas-2D-shaped recorder that draws into retained SVG: each stroke, fill or text becomes (or updates) one element, so a layer redrawn every frame re-rasters only what moved, off the canvas upload path (issue 9).
//
// Why: with software rendering every changed canvas is rastered on the main thread and uploaded whole at device
// resolution, the larger part of a drag frame. An SVG path that changed is re-rastered on the compositor's raster
// threads, only in its damaged rectangle. The draw code stays the same for both targets: it talks to `Sketch`, the
// part of CanvasRenderingContext2D it uses, which both a real context and this recorder implement.

/** The part of CanvasRenderingContext2D the panels draw with (coordinates in CSS px). */
export type Sketch = Pick<
  CanvasRenderingContext2D,
  | 'beginPath' | 'moveTo' | 'lineTo' | 'arc' | 'rect' | 'closePath' | 'stroke' | 'fill' | 'strokeRect' | 'fillRect'
  | 'fillText' | 'setLineDash' | 'save' | 'restore' | 'strokeStyle' | 'fillStyle' | 'lineWidth' | 'lineCap' | 'font'
  | 'textAlign' | 'textBaseline' | 'globalAlpha' | 'lineJoin'
>;

const SVG = 'http://www.w3.org/2000/svg';
const TAU = 2 * Math.PI;

type State = {
  strokeStyle: string | CanvasGradient | CanvasPattern;
  fillStyle: string | CanvasGradient | CanvasPattern;
  lineWidth: number;
  lineCap: CanvasLineCap;
  lineJoin: CanvasLineJoin;
  globalAlpha: number;
  font: string;
  textAlign: CanvasTextAlign;
  textBaseline: CanvasTextBaseline;
  dash: string;
};

/** What an element last had written, so a frame writes only what changed (a same-value write still costs style work). */
type Written = { el: SVGElement; tag: 'path' | 'text'; attrs: Record<string, string> };

/** A text of a layer whose texts are HTML (see the constructor): its span and the text and style last written to it. */
type WrittenSpan = { el: HTMLSpanElement; text: string; transform: string; look: string };

/** Where a span sits from its anchor point for canvas's alignments (fractions of its own box, as CSS translate takes them). */
const spanShift = (align: CanvasTextAlign, baseline: CanvasTextBaseline): string =>
  `${align === 'center' ? '-50%' : align === 'end' || align === 'right' ? '-100%' : '0'},${
    baseline === 'middle' ? '-50%' : baseline === 'bottom' || baseline === 'ideographic' ? '-100%' : baseline === 'alphabetic' ? '-80%' : '0'}`;

/** Two decimals of a CSS pixel: finer than a device pixel at any pixel ratio, and short strings to build and parse. */
const n = (v: number): string => String(Math.round(v * 100) / 100);
const colour = (style: string | CanvasGradient | CanvasPattern): string => (typeof style === 'string' ? style : '#000');

/** SVG's text anchors and baselines for canvas's. */
const ANCHOR: Record<CanvasTextAlign, string> = { start: 'start', left: 'start', center: 'middle', end: 'end', right: 'end' };
const BASELINE: Record<CanvasTextBaseline, string> = {
  top: 'text-before-edge',
  hanging: 'hanging',
  middle: 'central',
  alphabetic: 'alphabetic',
  ideographic: 'ideographic',
  bottom: 'text-after-edge',
};

export class VectorSketch implements Sketch {
  strokeStyle: string | CanvasGradient | CanvasPattern = '#000';
  fillStyle: string | CanvasGradient | CanvasPattern = '#000';
  lineWidth = 1;
  lineCap: CanvasLineCap = 'butt';
  lineJoin: CanvasLineJoin = 'miter';
  globalAlpha = 1;
  font = '10px sans-serif';
  textAlign: CanvasTextAlign = 'start';
  textBaseline: CanvasTextBaseline = 'alphabetic';
  private dash = '';
  private readonly stack: State[] = [];
  private readonly written: Written[] = [];
  private cursor = 0;
  private path = '';
  /** The current point of the path (canvas's arc joins it to the arc's start with a line). */
  private hasPoint = false;
  /** The element the current path was last filled into, so a stroke of the same path lands on the same element. */
  private filled: Written | null = null;

  private readonly spans: WrittenSpan[] = [];
  private spanCursor = 0;

  /**
   * `textLayer`: where this layer's texts go as HTML spans placed by a CSS transform, for a layer whose labels move on
   * every frame (a moved SVG text is laid out again, its text shaped and the SVG's bounds recomputed; a moved span is
   * only repainted). Without it texts are SVG text elements, as an exported drawing needs them.
   */
  constructor(
    readonly group: SVGGElement,
    private readonly textLayer: HTMLElement | null = null,
  ) {}

  /** Starts a frame of this layer: the elements are reused in draw order. */
  begin(): void {
    this.cursor = 0;
    this.spanCursor = 0;
    this.beginPath();
    this.strokeStyle = '#000';
    this.fillStyle = '#000';
    this.lineWidth = 1;
    this.lineCap = 'butt';
    this.lineJoin = 'miter';
    this.globalAlpha = 1;
    this.dash = '';
    this.stack.length = 0;
  }

  /** Ends a frame: the elements this frame did not use are hidden (kept for the next frames that need them). */
  end(): void {
    this.dropFill();
    for (let i = this.cursor; i < this.written.length; i++) this.set(this.written[i] as Written, 'display', 'none');
    // An unused span is emptied (nothing to paint) rather than hidden: no state beyond its text and style to keep.
    for (let i = this.spanCursor; i < this.spans.length; i++) {
      const span = this.spans[i] as WrittenSpan;
      if (span.text !== '') span.el.textContent = span.text = '';
    }
  }

  beginPath(): void {
    this.path = '';
    this.hasPoint = false;
    this.dropFill();
  }

  moveTo(x: number, y: number): void {
    this.path += `M${n(x)} ${n(y)}`;
    this.hasPoint = true;
    this.dropFill();
  }

  lineTo(x: number, y: number): void {
    this.path += `${this.hasPoint ? 'L' : 'M'}${n(x)} ${n(y)}`;
    this.hasPoint = true;
    this.dropFill();
  }

  closePath(): void {
    if (this.path !== '') this.path += 'Z';
    this.dropFill();
  }

  rect(x: number, y: number, w: number, h: number): void {
    this.path += `M${n(x)} ${n(y)}h${n(w)}v${n(h)}h${n(-w)}Z`;
    this.hasPoint = true;
    this.dropFill();
  }

  /** Canvas arc semantics (a line from the current point to the start; clockwise on screen unless anticlockwise). */
  arc(x: number, y: number, r: number, start: number, end: number, anticlockwise = false): void {
    let sweep: number;
    if (anticlockwise) sweep = start - end >= TAU ? -TAU : -((((start - end) % TAU) + TAU) % TAU);
    else sweep = end - start >= TAU ? TAU : (((end - start) % TAU) + TAU) % TAU;
    const sx = x + r * Math.cos(start);
    const sy = y + r * Math.sin(start);
    this.lineTo(sx, sy);
    if (r <= 0 || sweep === 0) return;
    // More than half a turn is drawn as two arcs: one SVG arc of nearly a full turn is ill-defined.
    const pieces = Math.abs(sweep) > Math.PI ? 2 : 1;
    const flag = sweep > 0 ? 1 : 0;
    for (let k = 1; k <= pieces; k++) {
      const a = start + (sweep * k) / pieces;
      this.path += `A${n(r)} ${n(r)} 0 0 ${flag} ${n(x + r * Math.cos(a))} ${n(y + r * Math.sin(a))}`;
    }
    this.dropFill();
  }

  stroke(): void {
    if (this.path === '') return;
    const attrs = {
      stroke: colour(this.strokeStyle),
      'stroke-width': n(this.lineWidth),
      'stroke-dasharray': this.dash || 'none',
      'stroke-linecap': this.lineCap,
      'stroke-linejoin': this.lineJoin,
      'stroke-opacity': n(this.globalAlpha),
    };
    // Filled then stroked (a joint's disc and rim) is one element, stroke over fill as on a canvas.
    if (this.filled) {
      this.write(this.filled, attrs);
      this.filled = null;
      return;
    }
    this.dropFill();
    this.write(this.next('path'), { d: this.path, fill: 'none', ...attrs });
  }

  fill(): void {
    if (this.path === '') return;
    this.dropFill();
    const el = this.next('path');
    // Its stroke is settled by what comes next: the stroke of the same path, or 'none' (see dropFill).
    this.write(el, { d: this.path, fill: colour(this.fillStyle), 'fill-opacity': n(this.globalAlpha) });
    this.filled = el;
  }

  strokeRect(x: number, y: number, w: number, h: number): void {
    const path = this.path;
    this.beginPath();
    this.rect(x, y, w, h);
    this.stroke();
    this.path = path;
  }

  fillRect(x: number, y: number, w: number, h: number): void {
    const path = this.path;
    this.beginPath();
    this.rect(x, y, w, h);
    this.fill();
    this.dropFill();
    this.path = path;
  }

  fillText(text: string, x: number, y: number): void {
    if (this.textLayer) {
      this.spanText(this.textLayer, text, x, y);
      return;
    }
    const el = this.next('text');
    this.write(el, {
      x: n(x),
      y: n(y),
      fill: colour(this.fillStyle),
      'fill-opacity': n(this.globalAlpha),
      style: `font:${this.font}`,
      'text-anchor': ANCHOR[this.textAlign],
      'dominant-baseline': BASELINE[this.textBaseline],
    });
    if (el.el.textContent !== text) el.el.textContent = text;
  }

  /** fillText into an HTML span of `layer`, reused in draw order and written only where it changed. */
  private spanText(layer: HTMLElement, text: string, x: number, y: number): void {
    let span = this.spans[this.spanCursor++];
    if (!span) this.spans.push((span = { el: layer.appendChild(document.createElement('span')), text: '', transform: '', look: '' }));
    const transform = `translate(${n(x)}px,${n(y)}px) translate(${spanShift(this.textAlign, this.textBaseline)})`;
    const look = `font:${this.font};color:${colour(this.fillStyle)};opacity:${n(this.globalAlpha)}`;
    // A moved label differs only in its transform: only that is written (and parsed); its look is written when it changes.
    if (span.look !== look) {
      span.el.style.cssText = `transform:${transform};${look}`;
      span.look = look;
      span.transform = transform;
    } else if (span.transform !== transform) span.el.style.transform = span.transform = transform;
    if (span.text !== text) span.el.textContent = span.text = text;
  }

  setLineDash(segments: readonly number[]): void {
    this.dash = segments.join(' ');
  }

  save(): void {
    const { strokeStyle, fillStyle, lineWidth, lineCap, lineJoin, globalAlpha, font, textAlign, textBaseline, dash } = this;
    this.stack.push({ strokeStyle, fillStyle, lineWidth, lineCap, lineJoin, globalAlpha, font, textAlign, textBaseline, dash });
  }

  restore(): void {
    const s = this.stack.pop();
    if (!s) return;
    ({ strokeStyle: this.strokeStyle, fillStyle: this.fillStyle, lineWidth: this.lineWidth, lineCap: this.lineCap, lineJoin: this.lineJoin } = s);
    this.globalAlpha = s.globalAlpha;
    ({ font: this.font, textAlign: this.textAlign, textBaseline: this.textBaseline, dash: this.dash } = s);
  }

  /**
   * The last fill was not followed by a stroke of the same path: it has no stroke. Written only now, not in fill(), so
   * a disc filled then stroked every frame does not toggle its stroke to 'none' and back (two style writes per frame).
   */
  private dropFill(): void {
    if (!this.filled) return;
    this.set(this.filled, 'stroke', 'none');
    this.filled = null;
  }

  /** The next element in draw order, made or replaced when this frame needs another kind there. */
  private next(tag: 'path' | 'text'): Written {
    let w = this.written[this.cursor];
    if (!w || w.tag !== tag) {
      const el = document.createElementNS(SVG, tag);
      const fresh: Written = { el, tag, attrs: {} };
      if (w) w.el.replaceWith(el);
      else this.group.append(el);
      this.written[this.cursor] = fresh;
      w = fresh;
    }
    this.cursor++;
    this.set(w, 'display', 'inline');
    return w;
  }

  private write(w: Written, attrs: Record<string, string>): void {
    for (const key in attrs) this.set(w, key, attrs[key] as string);
  }

  private set(w: Written, key: string, value: string): void {
    if (w.attrs[key] === value) return;
    w.attrs[key] = value;
    w.el.setAttribute(key, value);
  }
}
