// Panel p4: a read-only table of design parameters and inputs/outputs; each value carries data-param and its exact data-value.

export type ReadoutField = {
  /** data-param key, e.g. "L1" or "theta1". */
  param: string;
  /** Visible label, e.g. "L₁" or "θ₁". */
  label: string;
  /** A ratio (κ, the GCI) and a torque (length × force) are plain numbers, like lengths. */
  kind: 'length' | 'angle' | 'position' | 'ratio' | 'torque';
  /** Text for ±Infinity (κ at a singularity: "∞"; an unbounded torque: "→ ∞"); without it, "—". */
  infinite?: string;
  /** Current value (radians for angles) or null when undefined (the loop does not close). */
  value: () => number | null;
  group: 'design' | 'posture';
};

const DEGREE = 180 / Math.PI;
/** The narrowest value box, in characters (a box never shrinks, so it settles after a few values). */
const MIN_ROOM = 4;

export class Readout {
  readonly element: HTMLElement;
  private readonly cells: { field: ReadoutField; value: HTMLElement; unit: HTMLElement; textNode: Text; text: string; exact: number | null | undefined; room: number }[] = [];

  constructor(title: string, fields: readonly ReadoutField[], private readonly format: (v: number, digits: number) => string) {
    this.element = document.createElement('section');
    this.element.className = 'readout';
    this.element.setAttribute('aria-label', title);
    for (const group of ['design', 'posture'] as const) {
      const list = document.createElement('dl');
      list.className = `readout-${group}`;
      for (const field of fields.filter((f) => f.group === group)) {
        const row = document.createElement('div');
        row.className = 'readout-row';
        const dt = document.createElement('dt');
        dt.textContent = field.label;
        const dd = document.createElement('dd');
        const value = document.createElement('span');
        value.className = 'value';
        value.dataset.param = field.param;
        // One text node, rewritten in place: cheaper per frame than textContent, which replaces the node.
        const textNode = document.createTextNode('');
        value.append(textNode);
        const unit = document.createElement('span');
        unit.className = 'unit';
        unit.textContent = field.kind === 'angle' ? '°' : '';
        dd.append(value, unit);
        row.append(dt, dd);
        list.append(row);
        this.cells.push({ field, value, unit, textNode, text: '', exact: undefined, room: 0 });
      }
      this.element.append(list);
    }
  }

  refresh(): void {
    for (const cell of this.cells) {
      const v = cell.field.value();
      const infinite = cell.field.infinite !== undefined && (v === Infinity || v === -Infinity);
      const shown = infinite ? v : v === null || !Number.isFinite(v) ? null : cell.field.kind === 'angle' ? v * DEGREE : v;
      if (shown === cell.exact) continue;
      // A missing value reads "—", not "—°": its unit is hidden, written only when a value goes missing or comes back.
      if ((shown === null) !== (cell.exact === null)) cell.unit.hidden = shown === null;
      cell.exact = shown;
      // The exact value (degrees for angles) lets tests and scripts check the kinematics without rounding; it must follow
      // every change, even one too small to change the rounded text.
      if (shown === null) cell.value.removeAttribute('data-value');
      else cell.value.setAttribute('data-value', String(shown));
      const text = shown === null ? '—' : infinite ? (cell.field.infinite as string) : this.format(shown, cell.field.kind === 'angle' ? 1 : 3);
      if (text === cell.text) continue;
      cell.text = text;
      cell.textNode.data = text;
      // Each value is a box of fixed size and contained layout (styles.css): a changed number lays out only its box, not
      // the page, which it did on every drag frame (issue 9). The box grows, in whole characters, when a text needs it.
      if (text.length > cell.room) {
        cell.room = Math.max(text.length, MIN_ROOM);
        cell.value.style.width = `${String(cell.room + 0.5)}ch`;
      }
    }
  }
}
