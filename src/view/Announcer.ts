// The screen-reader live region: says in words what changed, at most once a second while a drag goes on and once when it settles.

const DRAG_INTERVAL_MS = 1500;
const SETTLE_MS = 400;

export class Announcer {
  readonly element: HTMLElement;
  private lastSpoken = 0;
  private timer: number | undefined;
  private settleAt = 0;
  private pending: () => string = () => '';

  constructor() {
    this.element = document.createElement('div');
    this.element.className = 'visually-hidden';
    this.element.setAttribute('aria-live', 'polite');
    this.element.setAttribute('aria-atomic', 'true');
    this.element.dataset.testid = 'announcer';
  }

  /** Schedules a description; `describe` is called only when it is actually spoken, so drags cost nothing per frame. */
  changed(describe: () => string, dragging: boolean): void {
    this.pending = describe;
    const now = performance.now();
    if (dragging && now - this.lastSpoken > DRAG_INTERVAL_MS) {
      this.speak();
      return;
    }
    // Debounced by a deadline rather than by re-arming a timer on every change: one timer per SETTLE_MS during a
    // drag instead of a clearTimeout and a setTimeout per frame.
    this.settleAt = now + SETTLE_MS;
    if (this.timer === undefined) this.timer = window.setTimeout(this.settle, SETTLE_MS);
  }

  private readonly settle = (): void => {
    const wait = this.settleAt - performance.now();
    if (wait > 1) {
      this.timer = window.setTimeout(this.settle, wait);
      return;
    }
    this.timer = undefined;
    this.speak();
  };

  /** Says something right away (e.g. "Link copied"). */
  say(message: string): void {
    window.clearTimeout(this.timer);
    this.timer = undefined;
    this.element.textContent = message;
    this.lastSpoken = performance.now();
  }

  private speak(): void {
    this.lastSpoken = performance.now();
    const text = this.pending();
    if (text !== this.element.textContent) this.element.textContent = text;
  }
}
