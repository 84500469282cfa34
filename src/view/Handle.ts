// One interactive handle: an invisible, focusable 44+ px target over its drawn point, whose role (drag or tap) comes from the mode.
import type { Vec2 } from '../core';
import type { CanvasPanel } from './CanvasPanel';
import { a11yWords } from './a11yWords';
import { timedInput } from './frameScheduler';

export type HandleRole = 'drag' | 'tap' | 'inactive';
/** What a handle stands for: an input (yellow), a design parameter (magenta) or a forward root (a disc in p2). */
export type HandleKind = 'input' | 'geometry' | 'root';

export type HandleSpec = {
  /** Accessible name, e.g. "θ1" or "B1"; also what tests look the handle up by. */
  name: string;
  /** Input by default; on a near tie under the finger an input wins over a geometry handle (issue 10). */
  kind?: HandleKind;
  /** Accessible name when it changes with the state (e.g. a root's φ); `name` stays the stable data-handle key. */
  label?: () => string;
  /** Where the handle sits, in the panel's model coordinates. */
  position: () => Vec2;
  role: () => HandleRole;
  /** What a drag or a tap does, said to assistive technology. */
  hint: () => string;
  /** The pointer moved to `p` (model coordinates, corrected for where on the handle it was grabbed). */
  drag?: (p: Vec2) => void;
  tap?: () => void;
  /** Keyboard nudge: dx, dy ∈ {−1, 0, 1}; fine for Shift. */
  nudge?: (dx: number, dy: number, fine: boolean) => void;
  /** Drag began or ended (for throttled announcements, history, etc.). */
  dragState?: (active: boolean) => void;
};

/** Pointer travel (CSS px) under which a press counts as a tap. */
const TAP_SLOP = 8;
/** Centres whose distances to the pointer differ by less than this (CSS px) are a tie, broken by kind. */
const TIE_PX = 4;
/** How far inside the panel's edges a dragged handle is held (CSS px): half a target, so it can still be grabbed. */
const KEEP_IN_VIEW_PX = 12;

/**
 * Of the handles whose target contains the point (view px), the one whose drawn centre is nearest; on a near tie an
 * input beats a geometry handle. Targets overlap (44 px discs around centres a few px apart on a phone), and the
 * element on top in DOM order is not what the finger meant: the drawn centre nearest to it is.
 */
export function pickHandle(handles: readonly Handle[], x: number, y: number): Handle | null {
  let best: Handle | null = null;
  let bestDistance = Infinity;
  const candidates: { handle: Handle; distance: number }[] = [];
  for (const h of handles) {
    const c = h.centre();
    if (!c || h.spec.role() === 'inactive') continue;
    const distance = Math.hypot(x - c.x, y - c.y);
    if (distance > h.targetRadius()) continue;
    candidates.push({ handle: h, distance });
    if (distance < bestDistance) {
      bestDistance = distance;
      best = h;
    }
  }
  if (!best || best.spec.kind !== 'geometry') return best;
  const input = candidates.filter((c) => c.handle.spec.kind !== 'geometry' && c.distance - bestDistance < TIE_PX).sort((a, b) => a.distance - b.distance)[0];
  return input ? input.handle : best;
}

/** Pointer drags in progress on any panel, and the handles whose target has not followed its point meanwhile. */
let dragsHeld = 0;
const stale = new Set<Handle>();

const KEY_STEPS: Record<string, [number, number]> = {
  ArrowLeft: [-1, 0],
  ArrowRight: [1, 0],
  ArrowUp: [0, 1],
  ArrowDown: [0, -1],
};

export class Handle {
  readonly element: HTMLDivElement;
  private grabOffset: Vec2 = { x: 0, y: 0 };
  private pressStart: Vec2 | null = null;
  private moved = false;
  private dragStarted = false;
  private activePointer: number | null = null;
  private radius: number | undefined;
  private readonly shown = { x: Number.NaN, y: Number.NaN, role: '', hint: '', label: '', tabbable: null as boolean | null };
  /** The position last written to the element's transform (tenths of a px); `shown` is where the point is drawn. */
  private readonly placed = { x: Number.NaN, y: Number.NaN };

  constructor(
    private readonly panel: CanvasPanel,
    readonly spec: HandleSpec,
  ) {
    const el = document.createElement('div');
    el.className = 'handle';
    el.setAttribute('role', 'button');
    el.setAttribute('aria-label', spec.name);
    el.dataset.handle = spec.name;
    if (spec.kind === 'geometry') el.classList.add('handle-geometry');
    else if (spec.kind === 'root') el.classList.add('handle-root');
    this.element = el;
    panel.addHandle(this);
    this.listen();
    this.refresh();
  }

  /** The drawn centre in view px, or null while the handle is off the panel. */
  centre(): Vec2 | null {
    if (this.shown.x <= -9000 || !Number.isFinite(this.shown.x)) return null;
    return { x: this.shown.x / 10, y: this.shown.y / 10 };
  }

  /** Half the target's size (44 px, 48 on coarse pointers: the CSS sets it). */
  targetRadius(): number {
    this.radius ??= this.element.offsetWidth / 2 || 22;
    return this.radius;
  }

  /** Moves the target over its point and updates its role (called once per frame when something changed). */
  refresh(): void {
    const v = this.panel.transform.toView(this.spec.position());
    const inside = Number.isFinite(v.x) && Number.isFinite(v.y) && v.x > -40 && v.y > -40 && v.x < this.panel.width + 40 && v.y < this.panel.height + 40;
    // Tenths of a pixel, compared as numbers first: most handles stand still in a drag, and building the string costs.
    const x = Math.round((inside ? v.x : -1000) * 10);
    const y = Math.round((inside ? v.y : -1000) * 10);
    // Writes only what changed: this runs every frame of a drag, and every DOM write costs style work.
    this.shown.x = x;
    this.shown.y = y;
    // While a finger drags, the invisible targets stay where they were (the dragged one holds the pointer capture, and
    // picking uses the drawn centres): moving eleven transformed elements cost every drag frame style, paint and layer
    // work (issue 9). They follow when the drag ends. A root disc is drawn by its target and a focused one shows a ring,
    // so those always move.
    if (dragsHeld > 0 && this.spec.kind !== 'root' && document.activeElement !== this.element) stale.add(this);
    else this.place();
    const role = this.spec.role();
    if (role !== this.shown.role) {
      this.shown.role = role;
      this.element.dataset.role = role;
      this.element.setAttribute('aria-disabled', String(role === 'inactive'));
      this.element.setAttribute('aria-roledescription', a11yWords[role]);
    }
    // A handle whose point is off the panel (zoomed or panned away) leaves the tab order: Tab should not land on
    // something the student cannot see. Reset view brings it back. Focus already on it stays, so arrows keep working.
    const onPanel = inside && v.x >= 0 && v.y >= 0 && v.x <= this.panel.width && v.y <= this.panel.height;
    const tabbable = role !== 'inactive' && onPanel;
    if (tabbable !== this.shown.tabbable) {
      this.shown.tabbable = tabbable;
      this.element.tabIndex = tabbable ? 0 : -1;
    }
    const label = this.spec.label?.() ?? this.spec.name;
    if (label !== this.shown.label) {
      this.shown.label = label;
      this.element.setAttribute('aria-label', label);
    }
    const hint = this.spec.hint();
    if (hint !== this.shown.hint) {
      this.shown.hint = hint;
      this.element.title = hint;
      this.element.setAttribute('aria-description', hint);
    }
  }

  private place(): void {
    const { x, y } = this.shown;
    if (x === this.placed.x && y === this.placed.y) return;
    this.placed.x = x;
    this.placed.y = y;
    this.element.style.transform = `translate(${(x / 10).toFixed(1)}px, ${(y / 10).toFixed(1)}px)`;
  }

  /** A press picked for this handle (by the panel: maybe on another handle's element). */
  press(e: PointerEvent): void {
    const role = this.spec.role();
    if (role === 'inactive' || this.activePointer !== null) return;
    e.preventDefault();
    e.stopPropagation();
    this.element.setPointerCapture(e.pointerId);
    this.activePointer = e.pointerId;
    this.pressStart = { x: e.clientX, y: e.clientY };
    this.moved = false;
    this.panel.holdRect(true);
    const at = this.panel.modelAt(e.clientX, e.clientY);
    const p = this.spec.position();
    this.grabOffset = { x: p.x - at.x, y: p.y - at.y };
    this.dragStarted = role === 'drag';
    if (this.dragStarted) {
      dragsHeld++;
      this.spec.dragState?.(true);
    }
    this.element.classList.add('active');
  }

  private listen(): void {
    const el = this.element;
    el.addEventListener('pointerdown', (e) => {
      // The press goes to the handle drawn nearest under the finger, which may be another than the element hit.
      const picked = this.panel.pick(e.clientX, e.clientY) ?? this;
      picked.press(e);
    });
    el.addEventListener('pointermove', (e) => {
      if (e.pointerId !== this.activePointer || !this.pressStart) return;
      if (Math.hypot(e.clientX - this.pressStart.x, e.clientY - this.pressStart.y) > TAP_SLOP) this.moved = true;
      if (this.spec.role() !== 'drag') return;
      timedInput(() => {
        const at = this.panel.modelAt(e.clientX, e.clientY);
        // Held inside the visible panel: a handle dragged past the edge would be lost off-screen (issue 10 §3).
        this.spec.drag?.(this.panel.keepInView({ x: at.x + this.grabOffset.x, y: at.y + this.grabOffset.y }, KEEP_IN_VIEW_PX));
      });
    });
    const finish = (e: PointerEvent, cancelled: boolean): void => {
      if (e.pointerId !== this.activePointer) return;
      this.activePointer = null;
      this.panel.holdRect(false);
      el.classList.remove('active');
      const role = this.spec.role();
      // Ends the drag that started, even if the role changed meanwhile: the lab must never stay "dragging".
      if (this.dragStarted) {
        dragsHeld--;
        if (dragsHeld === 0) {
          for (const h of stale) h.place();
          stale.clear();
        }
        this.spec.dragState?.(false);
      }
      else if (role === 'tap' && !cancelled && !this.moved) this.spec.tap?.();
      this.dragStarted = false;
      this.pressStart = null;
    };
    el.addEventListener('pointerup', (e) => {
      finish(e, false);
    });
    el.addEventListener('pointercancel', (e) => {
      finish(e, true);
    });
    el.addEventListener('lostpointercapture', (e) => {
      finish(e, true);
    });
    el.addEventListener('keydown', (e) => {
      const role = this.spec.role();
      const step = KEY_STEPS[e.key];
      if (role === 'drag' && step) {
        e.preventDefault();
        this.spec.nudge?.(step[0], step[1], e.shiftKey);
      } else if (role === 'tap' && (e.key === 'Enter' || e.key === ' ')) {
        e.preventDefault();
        this.spec.tap?.();
      }
    });
  }
}
