// VectorSketch: canvas path semantics turned into SVG elements, reused in draw order, written only where they changed.
import { afterEach, beforeEach, describe, expect, test, vi } from 'vitest';
import { VectorSketch } from '../../src/view/vectorSketch';

/** Just enough of an SVG element for the recorder, counting attribute writes. */
class FakeElement {
  readonly attrs = new Map<string, string>();
  textContent = '';
  writes = 0;
  parent: FakeGroup | null = null;
  constructor(readonly tag: string) {}
  setAttribute(k: string, v: string): void {
    this.writes++;
    this.attrs.set(k, v);
  }
  replaceWith(other: FakeElement): void {
    const p = this.parent;
    if (!p) return;
    p.children[p.children.indexOf(this)] = other;
    other.parent = p;
  }
}
class FakeGroup {
  readonly children: FakeElement[] = [];
  append(el: FakeElement): void {
    el.parent = this;
    this.children.push(el);
  }
}

let group: FakeGroup;
let sketch: VectorSketch;
beforeEach(() => {
  vi.stubGlobal('document', { createElementNS: (_ns: string, tag: string) => new FakeElement(tag) });
  group = new FakeGroup();
  sketch = new VectorSketch(group as unknown as SVGGElement);
});
afterEach(() => {
  vi.unstubAllGlobals();
});

const d = (i: number): string => group.children[i]?.attrs.get('d') ?? '';
/** The end point of every command of a path, as numbers. */
const numbers = (path: string): number[] => (path.match(/-?\d+(\.\d+)?/g) ?? []).map(Number);

describe('arc', () => {
  test.each([
    { name: 'full circle', start: 0, end: 2 * Math.PI, ccw: false, pieces: 2, flag: '1', endAt: [15, 10] },
    { name: 'quarter, clockwise on screen', start: 0, end: Math.PI / 2, ccw: false, pieces: 1, flag: '1', endAt: [10, 15] },
    { name: 'quarter, anticlockwise', start: 0, end: -Math.PI / 2, ccw: true, pieces: 1, flag: '0', endAt: [10, 5] },
    { name: 'three quarters anticlockwise', start: 0, end: Math.PI / 2, ccw: true, pieces: 2, flag: '0', endAt: [10, 15] },
    { name: 'start past end, clockwise wraps', start: Math.PI / 2, end: 0, ccw: false, pieces: 2, flag: '1', endAt: [15, 10] },
  ])('$name', ({ start, end, ccw, pieces, flag, endAt }) => {
    sketch.begin();
    sketch.beginPath();
    sketch.arc(10, 10, 5, start, end, ccw);
    sketch.stroke();
    sketch.end();
    const path = d(0);
    const arcs = path.split('A').slice(1);
    expect(arcs).toHaveLength(pieces);
    for (const a of arcs) expect(numbers(a).slice(0, 5)).toEqual([5, 5, 0, 0, Number(flag)]);
    expect(numbers(path).slice(-2)).toEqual(endAt);
    // The path starts at the arc's start point (canvas: a line from the current point, here a move).
    expect(path.startsWith(`M${String(Math.round((10 + 5 * Math.cos(start)) * 100) / 100)} `)).toBe(true);
  });

  test('joins the current point to the arc start with a line, as a canvas does', () => {
    sketch.begin();
    sketch.beginPath();
    sketch.moveTo(0, 0);
    sketch.arc(10, 10, 5, 0, Math.PI / 2);
    sketch.stroke();
    expect(d(0).startsWith('M0 0L15 10A')).toBe(true);
  });
});

describe('elements', () => {
  test('a fill then a stroke of the same path is one element with both', () => {
    sketch.begin();
    sketch.beginPath();
    sketch.rect(0, 0, 4, 4);
    sketch.fillStyle = '#ff0000';
    sketch.globalAlpha = 0.5;
    sketch.fill();
    sketch.globalAlpha = 1;
    sketch.strokeStyle = '#0000ff';
    sketch.lineWidth = 2;
    sketch.setLineDash([3, 4]);
    sketch.stroke();
    sketch.end();
    expect(group.children).toHaveLength(1);
    const el = group.children[0];
    expect(el?.attrs.get('fill')).toBe('#ff0000');
    expect(el?.attrs.get('fill-opacity')).toBe('0.5');
    expect(el?.attrs.get('stroke')).toBe('#0000ff');
    expect(el?.attrs.get('stroke-opacity')).toBe('1');
    expect(el?.attrs.get('stroke-dasharray')).toBe('3 4');
  });

  const frame = (points: number): void => {
    sketch.begin();
    for (let i = 0; i < points; i++) {
      sketch.beginPath();
      sketch.moveTo(i, 0);
      sketch.lineTo(i, 10);
      sketch.stroke();
    }
    sketch.fillStyle = '#000';
    sketch.textAlign = 'center';
    sketch.fillText('A', 5, 5);
    sketch.end();
  };

  test('the same frame twice writes nothing the second time', () => {
    frame(3);
    const writes = group.children.map((el) => el.writes);
    frame(3);
    expect(group.children.map((el) => el.writes)).toEqual(writes);
  });

  test('elements a frame does not use are hidden, and shown again when needed', () => {
    frame(3);
    frame(1);
    // Path 0 is used; the text now sits where path 1 was (replaced), the rest are hidden.
    expect(group.children.map((el) => [el.tag, el.attrs.get('display')])).toEqual([
      ['path', 'inline'],
      ['text', 'inline'],
      ['path', 'none'],
      ['text', 'none'],
    ]);
    frame(3);
    expect(group.children.filter((el) => el.attrs.get('display') === 'inline')).toHaveLength(4);
    expect(group.children.map((el) => el.tag)).toEqual(['path', 'path', 'path', 'text']);
  });

  test('save and restore bring back the styles', () => {
    sketch.begin();
    sketch.strokeStyle = '#111';
    sketch.setLineDash([1, 2]);
    sketch.save();
    sketch.strokeStyle = '#222';
    sketch.setLineDash([]);
    sketch.restore();
    sketch.beginPath();
    sketch.moveTo(0, 0);
    sketch.lineTo(1, 1);
    sketch.stroke();
    expect(group.children[0]?.attrs.get('stroke')).toBe('#111');
    expect(group.children[0]?.attrs.get('stroke-dasharray')).toBe('1 2');
  });
});

describe('filled then stroked', () => {
  const disc = (): void => {
    sketch.beginPath();
    sketch.arc(10, 10, 5, 0, 2 * Math.PI);
    sketch.fillStyle = '#ff0';
    sketch.fill();
    sketch.strokeStyle = '#123';
    sketch.stroke();
  };

  test('a disc filled and stroked the same way every frame writes nothing after the first frame', () => {
    sketch.begin();
    disc();
    sketch.end();
    const el = group.children[0];
    if (!el) throw new Error('no element');
    expect(el.attrs.get('stroke')).toBe('#123');
    const before = el.writes;
    sketch.begin();
    disc();
    sketch.end();
    expect(el.writes).toBe(before);
  });

  test('a fill with no stroke of its path gets no stroke, also when it is the last thing drawn', () => {
    sketch.begin();
    disc();
    sketch.beginPath();
    sketch.rect(0, 0, 4, 4);
    sketch.fill();
    sketch.end();
    expect(group.children.map((c) => c.attrs.get('stroke'))).toEqual(['#123', 'none']);
    // The next frame strokes the square too: the same element takes the stroke.
    sketch.begin();
    disc();
    sketch.beginPath();
    sketch.rect(0, 0, 4, 4);
    sketch.fill();
    sketch.stroke();
    sketch.end();
    expect(group.children.map((c) => c.attrs.get('stroke'))).toEqual(['#123', '#123']);
  });
});

describe('texts as HTML spans (a layer given a text layer)', () => {
  /** Just enough of an inline style: the whole text, or one property, each write counted. */
  class FakeStyle {
    cssWrites = 0;
    transformWrites = 0;
    private readonly props = new Map<string, string>();
    get cssText(): string {
      return [...this.props].map(([k, v]) => `${k}:${v}`).join(';');
    }
    set cssText(v: string) {
      this.cssWrites++;
      this.props.clear();
      for (const decl of v.split(';')) {
        const at = decl.indexOf(':');
        this.props.set(decl.slice(0, at), decl.slice(at + 1));
      }
    }
    get transform(): string {
      return this.props.get('transform') ?? '';
    }
    set transform(v: string) {
      this.transformWrites++;
      this.props.set('transform', v);
    }
  }
  /** Just enough of a span and its layer, counting writes. */
  class FakeSpan {
    writes = 0;
    private content = '';
    readonly style = new FakeStyle();
    get textContent(): string {
      return this.content;
    }
    set textContent(v: string) {
      this.writes++;
      this.content = v;
    }
  }
  const layer = { spans: [] as FakeSpan[], appendChild(span: FakeSpan): FakeSpan { this.spans.push(span); return span; } };
  let html: VectorSketch;
  beforeEach(() => {
    layer.spans.length = 0;
    vi.stubGlobal('document', { createElementNS: (_ns: string, tag: string) => new FakeElement(tag), createElement: () => new FakeSpan() });
    html = new VectorSketch(group as unknown as SVGGElement, layer as unknown as HTMLElement);
  });
  const frame = (labels: [string, number, number][]): void => {
    html.begin();
    html.font = '600 12px sans-serif';
    html.textAlign = 'center';
    html.textBaseline = 'middle';
    for (const [t, x, y] of labels) html.fillText(t, x, y);
    html.end();
  };

  test('a label is a span placed by a transform centred on its point, and no SVG text', () => {
    frame([['D', 10.004, 20]]);
    expect(group.children).toHaveLength(0);
    const span = layer.spans[0];
    expect(span?.textContent).toBe('D');
    expect(span?.style.cssText).toContain('transform:translate(10px,20px) translate(-50%,-50%)');
    expect(span?.style.cssText).toContain('font:600 12px sans-serif');
  });

  test('an unchanged frame writes nothing; a moved label rewrites only its transform, a restyled one its whole style', () => {
    frame([['D', 10, 20], ['E', 30, 40]]);
    const styles = layer.spans.map((s) => s.style.cssText);
    const writes = layer.spans.map((s) => s.writes);
    const cssWrites = layer.spans.map((s) => s.style.cssWrites);
    frame([['D', 10, 20], ['E', 30, 40]]);
    expect(layer.spans.map((s) => s.style.cssText)).toEqual(styles);
    expect(layer.spans.map((s) => s.writes)).toEqual(writes);
    expect(layer.spans.map((s) => s.style.cssWrites + s.style.transformWrites)).toEqual(cssWrites);
    frame([['D', 11, 20], ['E', 30, 40]]);
    expect(layer.spans[0]?.style.cssText).toContain('transform:translate(11px,20px) translate(-50%,-50%)');
    expect(layer.spans[0]?.style.cssText).toContain('font:600 12px sans-serif');
    expect(layer.spans[0]?.style.cssWrites).toBe(cssWrites[0]);
    expect(layer.spans[0]?.style.transformWrites).toBe(1);
    expect(layer.spans[0]?.writes).toBe(writes[0]);
    expect(layer.spans[1]?.style.cssText).toBe(styles[1]);
    html.begin();
    html.font = '600 14px sans-serif';
    html.fillText('D', 11, 20);
    html.end();
    expect(layer.spans[0]?.style.cssWrites).toBe((cssWrites[0] ?? 0) + 1);
    expect(layer.spans[0]?.style.cssText).toContain('font:600 14px sans-serif');
  });

  test('a frame with fewer labels empties the spans it did not use, and reuses them later', () => {
    frame([['D', 10, 20], ['E', 30, 40]]);
    frame([['D', 10, 20]]);
    expect(layer.spans.map((s) => s.textContent)).toEqual(['D', '']);
    frame([['D', 10, 20], ['F', 5, 5]]);
    expect(layer.spans).toHaveLength(2);
    expect(layer.spans[1]?.textContent).toBe('F');
  });
});
