// A panel: retained SVG layers for what only the view changes (grid), the curves and the moving robot, a handle overlay, and pan/pinch/wheel zoom.
import type { Vec2 } from '../core';
import { pickHandle, type Handle } from './Handle';
import { a11yWords } from './a11yWords';
import { requestFrame } from './frameScheduler';
import { clearOfButtons, freeAreas, underButton, type Box, type Room } from './panelFit';
import { VectorSketch, type Sketch } from './vectorSketch';
import { ViewTransform, type Bounds } from './ViewTransform';

/**
 * Draws one layer, in CSS px of the panel (into retained SVG on the page, into a canvas or an SVG file for an export);
 * `buttons` are what the panel's own buttons cover (none in an export), which tick labels keep clear of.
 */
export type DrawLayer = (ctx: Sketch, t: ViewTransform, width: number, height: number, buttons?: readonly Box[]) => void;

/** Arrow keys move the view (the camera), so the drawing moves the other way. */
const PAN_KEYS: Record<string, [number, number]> = {
  ArrowLeft: [-1, 0],
  ArrowRight: [1, 0],
  ArrowUp: [0, -1],
  ArrowDown: [0, 1],
};

export type PanelOptions = {
  className: string;
  label: string;
  /** Pan with one pointer, zoom with two or with the wheel. */
  zoomable: boolean;
  /** The model rectangle shown by default and after "reset view". */
  home: () => Bounds;
  /**
   * A plot (p2's views): the room its tick labels need around the home bounds, which its buttons never cover. Without
   * it (p1) the home view is the biggest fit in which no handle is under a button.
   */
  room?: () => Room;
  /**
   * What only the view changes (grid, axes, tick labels): retained SVG, redrawn on pan, zoom and resize. Not a canvas:
   * with software compositing (CI, GPU-less phones) every canvas on the page is produced and uploaded again at each
   * commit, changed or not, so a grid canvas cost every drag frame about a fifth of its time (issue 9).
   */
  drawStatic: DrawLayer;
  /** What the design changes (workspace, singular curves): retained SVG under the robot, redrawn on invalidateCurves. */
  drawCurves?: DrawLayer;
  /** What every input change moves (bars, joints, markers): retained SVG, redrawn on invalidateDynamic. */
  drawDynamic: DrawLayer;
  /** Called after the view transform or size changed (handles reposition). */
  onViewChange: () => void;
  /** A pointer pressed on the background of a non-zoomable panel (e.g. jump to a point in the θ1θ2 plane). */
  onBackgroundDrag?: (model: Vec2, phase: 'start' | 'move' | 'end') => void;
  /** The fit-view button's name (the catalogue's resetView): every zoomable panel passes it. */
  resetLabel?: string;
};

/** How far a handle's centre stays from a button (CSS px): its drawn disc (radius 8 to 10) stays clear too. */
const BUTTON_CLEARANCE = 12;

/** A drawn point that takes no input, as weighed by handleWeightIn: 64 of them weigh less than one handle that does. */
const INACTIVE_WEIGHT = 1 / 64;

/**
 * Every panel, so a layout change elsewhere on the page (a notice above the panels) can drop their cached rects, and
 * the path tool's PNG finds p2's panels (the 3RRR's complex plane and slice).
 */
export const allPanels = new Set<CanvasPanel>();
const SVG = 'http://www.w3.org/2000/svg';

/** Forgets every panel's cached page rectangle: call when something above or beside the panels changed size. */
export function forgetPanelRects(): void {
  for (const panel of allPanels) panel.forgetCachedRect();
}

export class CanvasPanel {
  readonly element: HTMLDivElement;
  readonly handleLayer: HTMLDivElement;
  readonly transform = new ViewTransform();
  width = 0;
  height = 0;
  /** Takes the background presses (pan, p2 jumps): the drawn layers above it let them through. */
  private readonly background: HTMLDivElement;
  private readonly grid: VectorSketch;
  private readonly vector: SVGSVGElement;
  /** The grid's own SVG root (rasters go right above it, see addUnderlay). */
  private readonly gridSvg: SVGSVGElement;
  private readonly curves: VectorSketch;
  private readonly dynamic: VectorSketch;
  private readonly pointers = new Map<number, Vec2>();
  private readonly handles: Handle[] = [];
  private pinchDistance = 0;
  private viewTouched = false;
  /** What fitHome fits instead of the home view, while showBounds runs. */
  private focus: Bounds | null = null;
  private cachedRect: DOMRect | null = null;
  /**
   * What the panel's own buttons cover (reset view, Legend, p2's switches) and the overlays added with addCover (the
   * dexterity scale), measured when the panel or one of them changes size.
   */
  private buttonBoxes: Box[] = [];
  private readonly covers: HTMLElement[] = [];
  /**
   * Parts of the panel held free by what found no place clear of the handles (an information notice, the first-visit
   * hint): the home view fits around them as around the buttons, so they never hide the robot (issue 20 §1, §4).
   */
  private readonly reserved = new Map<string, Box>();
  private readonly sizes: ResizeObserver;
  private readonly watched = new Set<Element>();
  private readonly redrawStatic = (): void => { this.drawVector(this.grid, this.options.drawStatic, this.buttonBoxes); };
  private readonly redrawCurves = (): void => { this.drawVector(this.curves, this.options.drawCurves, this.buttonBoxes); };
  private readonly redrawDynamic = (): void => { this.drawVector(this.dynamic, this.options.drawDynamic); };
  private readonly viewListeners: (() => void)[] = [];
  private readonly notifyView = (): void => {
    this.options.onViewChange();
    for (const listener of this.viewListeners) listener();
  };

  constructor(private readonly options: PanelOptions) {
    this.element = document.createElement('div');
    this.element.className = `panel ${options.className}`;
    this.element.setAttribute('role', 'group');
    this.element.setAttribute('aria-label', options.label);
    this.background = document.createElement('div');
    this.background.className = 'panel-back';
    this.vector = document.createElementNS(SVG, 'svg');
    this.vector.setAttribute('class', 'panel-vector');
    this.vector.setAttribute('aria-hidden', 'true');
    // The grid is an SVG of its own: a change of the moving layer does not repaint it.
    const gridSvg = (this.gridSvg = document.createElementNS(SVG, 'svg'));
    gridSvg.setAttribute('class', 'panel-vector panel-grid');
    gridSvg.setAttribute('aria-hidden', 'true');
    const grid = document.createElementNS(SVG, 'g');
    gridSvg.append(grid);
    const curves = document.createElementNS(SVG, 'g');
    const dynamic = document.createElementNS(SVG, 'g');
    this.vector.append(curves, dynamic);
    // The moving layer's labels are HTML over the drawing (see VectorSketch): they move on nearly every frame.
    const labels = document.createElement('div');
    labels.className = 'label-layer';
    labels.setAttribute('aria-hidden', 'true');
    this.grid = new VectorSketch(grid);
    this.curves = new VectorSketch(curves);
    this.dynamic = new VectorSketch(dynamic, labels);
    this.handleLayer = document.createElement('div');
    this.handleLayer.className = 'handle-layer';
    this.element.append(this.background, gridSvg, this.vector, labels, this.handleLayer);
    if (options.zoomable) {
      this.addResetButton(options.resetLabel ?? '');
      this.listenKeys();
    }
    this.listen();
    allPanels.add(this);
    // Its buttons too: one that appears, goes or changes its words moves what they leave free. Measured here, where
    // layout is fresh, never in a frame or an input handler.
    this.sizes = new ResizeObserver(() => {
      this.cachedRect = null;
      const moved = this.measureButtons();
      if (!this.resize() && moved) {
        if (this.viewTouched) this.viewChanged();
        else this.fitHome();
      }
    });
    this.sizes.observe(this.element);
    // A page scroll moves the panel even during a held drag (a mouse wheel over another part of the page).
    window.addEventListener(
      'scroll',
      () => {
        this.cachedRect = null;
      },
      { passive: true, capture: true },
    );
  }

  /** The layers in paint order (grid, curves, moving parts), to draw the panel again into a file (see DrawLayer). */
  get layers(): DrawLayer[] {
    const o = this.options;
    return o.drawCurves ? [o.drawStatic, o.drawCurves, o.drawDynamic] : [o.drawStatic, o.drawDynamic];
  }

  /** Puts a handle's target on this panel; presses on any of them are picked among all (see pickHandle). */
  addHandle(handle: Handle): void {
    this.handles.push(handle);
    this.handleLayer.append(handle.element);
  }

  /** Puts `el` over the grid and under the curves (a raster under the robot, e.g. a dexterity map); it takes no presses. */
  addUnderlay(el: Element): void {
    this.gridSvg.after(el);
  }

  /** The handle a press at this client point means: the drawn centre nearest to it among the targets that hold it. */
  pick(clientX: number, clientY: number): Handle | null {
    const r = this.rect();
    return pickHandle(this.handles, clientX - r.left, clientY - r.top);
  }

  /** Calls `listener` after every change of the view (pan, zoom, resize), once the handles have moved. */
  onViewChanged(listener: () => void): void {
    this.viewListeners.push(listener);
  }

  /**
   * What an overlay over the rectangle (CSS px, panel coordinates) would hide: 1 for every handle that takes input with
   * its centre inside, and INACTIVE_WEIGHT for every other drawn handle point (the gripper in forward mode, which the
   * student watches), so those only choose between places that hide as many handles that take input.
   */
  handleWeightIn(xMin: number, xMax: number, yMin: number, yMax: number): number {
    let n = 0;
    for (const h of this.handles) {
      const c = h.centre();
      if (c && c.x >= xMin && c.x <= xMax && c.y >= yMin && c.y <= yMax) n += h.spec.role() === 'inactive' ? INACTIVE_WEIGHT : 1;
    }
    return n;
  }

  invalidateStatic(): void {
    requestFrame(this.redrawStatic);
  }

  invalidateCurves(): void {
    requestFrame(this.redrawCurves);
  }

  invalidateDynamic(): void {
    requestFrame(this.redrawDynamic);
  }

  resetView(): void {
    this.viewTouched = false;
    this.fitHome();
  }

  /**
   * Fits `bounds` once as the home view is fitted (clear of the buttons), and leaves it as a view the student chose:
   * later refits (a resize, a notice's room) keep it, and the fit button goes home again. For a view brought to
   * something the student is to watch (the cusp loop).
   */
  showBounds(bounds: Bounds): void {
    this.focus = bounds;
    this.fitHome();
    this.focus = null;
    this.viewTouched = true;
  }

  /** Re-fits the default view if the user has not panned or zoomed (e.g. after the geometry grew). */
  refitIfUntouched(): void {
    if (!this.viewTouched) this.fitHome();
  }

  /** Pointer position in the panel, in model coordinates. */
  modelAt(clientX: number, clientY: number): Vec2 {
    const r = this.rect();
    return this.transform.toModel({ x: clientX - r.left, y: clientY - r.top });
  }

  /**
   * The model point moved inside the visible panel, `margin` px from its edges, and out from under the panel's buttons:
   * a dragged handle never leaves the view nor hides under a button (issue 20 §3).
   */
  keepInView(p: Vec2, margin: number): Vec2 {
    const v = this.transform.toView(p);
    const x = Math.min(Math.max(v.x, margin), Math.max(margin, this.width - margin));
    const y = Math.min(Math.max(v.y, margin), Math.max(margin, this.height - margin));
    const clear = clearOfButtons({ x, y }, this.buttonBoxes, BUTTON_CLEARANCE, this.height);
    return clear.x === v.x && clear.y === v.y ? p : this.transform.toModel(clear);
  }

  /** What the panel's own buttons and overlays cover, in panel px. */
  get buttons(): readonly Box[] {
    return this.buttonBoxes;
  }

  /**
   * Holds `box` (panel px) free for `owner`, or lets it go (null): the home view fits again around what is held, unless
   * the student has moved the view (then only the handles and labels keep clear of it), or `refit` is false: room let
   * go just after a drag stays until the next fit, so the robot does not jump away from under the student's eye.
   */
  reserve(owner: string, box: Box | null, refit = true): void {
    const held = this.reserved.get(owner);
    if (box ? held !== undefined && held.x0 === box.x0 && held.y0 === box.y0 && held.x1 === box.x1 && held.y1 === box.y1 : held === undefined) return;
    if (box) this.reserved.set(owner, box);
    else this.reserved.delete(owner);
    this.measureButtons();
    if (this.viewTouched || !refit) this.viewChanged();
    else this.fitHome();
  }

  /** An overlay of the panel (not a button) that handles, tick labels and the notice keep clear of, like its buttons. */
  addCover(el: HTMLElement): void {
    this.covers.push(el);
    this.sizes.observe(el);
  }

  /** Drops the cached rectangle even during a held drag: the panel has moved (see forgetPanelRects). */
  forgetCachedRect(): void {
    this.cachedRect = null;
  }

  private readonly forgetRect = (): void => {
    if (this.rectHolds === 0) this.cachedRect = null;
  };
  /** Handle gestures in progress: while one lasts the rectangle is kept (the panels do not move under a finger). */
  private rectHolds = 0;

  /**
   * Keeps the panel rectangle from one pointer event to the next for the length of a handle drag: re-reading it each
   * move would force a layout of the page (just changed by the last frame's readout) inside every input handler.
   */
  holdRect(hold: boolean): void {
    this.rectHolds = Math.max(0, this.rectHolds + (hold ? 1 : -1));
    if (!hold) this.forgetRect();
  }

  /** The panel's page rectangle, read at most once per frame: reading it mid-drag would force a layout on every move. */
  private rect(): DOMRect {
    if (!this.cachedRect) {
      this.cachedRect = this.element.getBoundingClientRect();
      // Forgotten at the page's next frame (sharing its one requestAnimationFrame), when layout may have moved.
      requestFrame(this.forgetRect);
    }
    return this.cachedRect;
  }

  /**
   * Fits the home view where the buttons leave room: a plot (with `room`) in the free part where it is biggest, its
   * labels included; p1 in the whole panel when no handle lands under a button there, else in the biggest free part
   * that has none under one.
   */
  private fitHome(): void {
    const { width, height } = this;
    if (width === 0 || height === 0) return;
    const home = this.focus ?? this.options.home();
    const room = this.options.room?.();
    const whole = { x0: 0, y0: 0, x1: width, y1: height };
    const free = freeAreas(width, height, this.buttonBoxes);
    const trial = new ViewTransform();
    let best: { scale: number; area: Box } | null = null;
    // A plot's labels are room enough around it: a narrower margin.
    const margin = room ? 8 : 16;
    for (const area of room ? free : [whole, ...free]) {
      trial.fit(home, area, margin, room);
      if (best && trial.scale <= best.scale) continue;
      if (!room && this.handles.some((h) => underButton(trial.toView(h.spec.position()), this.buttonBoxes, BUTTON_CLEARANCE))) continue;
      best = { scale: trial.scale, area };
      // The whole panel: nothing bigger follows.
      if (area === whole) break;
    }
    this.transform.fit(home, best?.area ?? whole, margin, room);
    this.viewChanged();
  }

  /** Measures the panel's buttons (and watches the new ones); true when what they cover changed. */
  private measureButtons(): boolean {
    const panel = this.element.getBoundingClientRect();
    const boxes: Box[] = [];
    for (const b of [...this.element.querySelectorAll<HTMLElement>(':scope > button, :scope > .legend > button'), ...this.covers]) {
      if (!this.watched.has(b)) {
        this.watched.add(b);
        this.sizes.observe(b);
      }
      const r = b.getBoundingClientRect();
      if (r.width > 0) boxes.push({ x0: r.left - panel.left, y0: r.top - panel.top, x1: r.right - panel.left, y1: r.bottom - panel.top });
    }
    boxes.push(...this.reserved.values());
    const moved = JSON.stringify(boxes) !== JSON.stringify(this.buttonBoxes);
    this.buttonBoxes = boxes;
    return moved;
  }

  private viewChanged(): void {
    this.invalidateStatic();
    this.invalidateCurves();
    this.invalidateDynamic();
    requestFrame(this.notifyView);
  }

  /** Takes the panel's new size; false when it did not change. */
  private resize(): boolean {
    const r = this.element.getBoundingClientRect();
    const w = Math.round(r.width);
    const h = Math.round(r.height);
    if (w === this.width && h === this.height) return false;
    const first = this.width === 0;
    if (!first && this.viewTouched) {
      // Keep the view centred on the same model point when the panel changes size.
      this.transform.pan((w - this.width) / 2, (h - this.height) / 2);
    }
    this.width = w;
    this.height = h;
    // Both SVG roots (the grid's, and the curves' and moving parts') in px, not 100 %: a percentage-sized SVG root is
    // laid out again (its texts too) whenever the page is, which a readout change did on every drag frame (issue 9).
    for (const svg of [this.gridSvg, this.vector]) {
      svg.style.width = `${String(w)}px`;
      svg.style.height = `${String(h)}px`;
    }
    if (first || !this.viewTouched) this.fitHome();
    else this.viewChanged();
    return true;
  }

  private drawVector(sketch: VectorSketch, layer: DrawLayer | undefined, buttons?: readonly Box[]): void {
    if (this.width === 0) return;
    sketch.begin();
    layer?.(sketch, this.transform, this.width, this.height, buttons);
    sketch.end();
  }

  private addResetButton(label: string): void {
    const button = document.createElement('button');
    button.type = 'button';
    button.className = 'reset-view';
    // An icon, not a text glyph: the name is only the aria-label, so the visible text cannot disagree with it (WCAG 2.5.3).
    // Four corner brackets around a dot: "fit to view" (issue 20 §4; the diagonal arrows it had read as "expand").
    button.innerHTML =
      '<svg width="18" height="18" viewBox="0 0 16 16" aria-hidden="true" focusable="false" fill="none" stroke="currentColor" stroke-width="1.6" stroke-linecap="round" stroke-linejoin="round"><path d="M2 6V2h4m4 0h4v4m0 4v4h-4m-4 0H2v-4m5.2-2.8h1.6v1.6H7.2z"/></svg>';
    button.setAttribute('aria-label', label);
    button.title = label;
    button.addEventListener('click', () => {
      this.resetView();
    });
    this.element.append(button);
  }

  /** Pan and zoom without a pointer: the panel itself is a tab stop (keys on its handles belong to the handles). */
  private listenKeys(): void {
    const el = this.element;
    el.tabIndex = 0;
    el.setAttribute('aria-description', a11yWords.panelKeys);
    el.addEventListener('keydown', (e) => {
      if (e.target !== el || e.altKey || e.ctrlKey || e.metaKey) return;
      const step = e.shiftKey ? 10 : 40;
      const pan = PAN_KEYS[e.key];
      if (pan) this.transform.pan(-pan[0] * step, -pan[1] * step);
      else if (e.key === '+' || e.key === '=') this.transform.zoomAt(this.width / 2, this.height / 2, 1.25);
      else if (e.key === '-' || e.key === '_') this.transform.zoomAt(this.width / 2, this.height / 2, 1 / 1.25);
      else if (e.key === '0' || e.key === 'Home') {
        e.preventDefault();
        this.resetView();
        return;
      } else return;
      e.preventDefault();
      this.viewTouched = true;
      this.viewChanged();
    });
  }

  private local(e: MouseEvent): Vec2 {
    const r = this.rect();
    return { x: e.clientX - r.left, y: e.clientY - r.top };
  }

  private listen(): void {
    const el = this.element;
    el.addEventListener('pointerdown', (e) => {
      if (e.target !== this.background && e.target !== this.handleLayer) return;
      // A press over a handle's drawn point picks it even where its target has not followed the point yet (targets
      // stay put during another finger's drag, see Handle.refresh).
      const picked = this.pick(e.clientX, e.clientY);
      if (picked) {
        picked.press(e);
        return;
      }
      el.setPointerCapture(e.pointerId);
      this.pointers.set(e.pointerId, this.local(e));
      if (this.pointers.size === 2) this.pinchDistance = this.pointerSpread();
      if (!this.options.zoomable && this.pointers.size === 1) {
        this.options.onBackgroundDrag?.(this.modelAt(e.clientX, e.clientY), 'start');
      }
      e.preventDefault();
    });
    el.addEventListener('pointermove', (e) => {
      const last = this.pointers.get(e.pointerId);
      if (!last) return;
      const now = this.local(e);
      if (!this.options.zoomable) {
        this.pointers.set(e.pointerId, now);
        this.options.onBackgroundDrag?.(this.modelAt(e.clientX, e.clientY), 'move');
        return;
      }
      if (this.pointers.size === 1) {
        this.transform.pan(now.x - last.x, now.y - last.y);
      } else if (this.pointers.size === 2) {
        const before = this.pointerCentre();
        this.pointers.set(e.pointerId, now);
        const spread = this.pointerSpread();
        const after = this.pointerCentre();
        if (this.pinchDistance > 0 && spread > 0) this.transform.zoomAt(after.x, after.y, spread / this.pinchDistance);
        this.transform.pan(after.x - before.x, after.y - before.y);
        this.pinchDistance = spread;
      }
      this.pointers.set(e.pointerId, now);
      this.viewTouched = true;
      this.viewChanged();
    });
    const end = (e: PointerEvent): void => {
      if (!this.pointers.delete(e.pointerId)) return;
      if (!this.options.zoomable && this.pointers.size === 0) {
        this.options.onBackgroundDrag?.(this.modelAt(e.clientX, e.clientY), 'end');
      }
      this.pinchDistance = this.pointers.size === 2 ? this.pointerSpread() : 0;
    };
    el.addEventListener('pointerup', end);
    el.addEventListener('pointercancel', end);
    el.addEventListener(
      'wheel',
      (e) => {
        if (!this.options.zoomable) return;
        e.preventDefault();
        const p = this.local(e);
        this.transform.zoomAt(p.x, p.y, Math.exp(-e.deltaY * (e.deltaMode === 1 ? 0.05 : 0.0015)));
        this.viewTouched = true;
        this.viewChanged();
      },
      { passive: false },
    );
  }

  private pointerSpread(): number {
    const [a, b] = [...this.pointers.values()];
    return a && b ? Math.hypot(a.x - b.x, a.y - b.y) : 0;
  }

  private pointerCentre(): Vec2 {
    const [a, b] = [...this.pointers.values()];
    return a && b ? { x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 } : { x: 0, y: 0 };
  }
}
