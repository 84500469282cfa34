// The parameter sheet: type any design parameter or input of the current mode as a number or an expression; mathjs loads the first time it opens.
// No <form>: a frame sandboxed without allow-forms blocks every form submission, so Enter and Set are plain listeners.
import { fill, type Catalogue } from '../i18n/en';
import { formatNotice } from '../i18n';
import type { Evaluated } from '../model/mathEvaluator';
import { loadPart } from './lazyParts';
import { relabelled } from '../model/notice';
import { readTypedValue } from '../model/typedValue';
import { formatQueryNumber } from '../model/queryValues';
import type { LabController, ParameterSpec } from './LabController';
import { formatFixed } from './formatNumber';

type Row = { element: HTMLElement; spec: ParameterSpec; input: HTMLInputElement; message: HTMLElement };

/** Without mathjs (it failed to load, e.g. in a sandboxed frame) plain numbers and "N deg" still work. */
function plainEvaluate(text: string): Evaluated {
  const deg = /^(-?[\d.]+(?:e-?\d+)?)\s*deg$/i.exec(text);
  if (deg) return { kind: 'angle', degrees: Number(deg[1]) };
  const v = Number(text);
  if (Number.isNaN(v)) throw new Error('only plain numbers without the expression parser');
  return { kind: 'number', value: v };
}

export class ParameterSheet {
  readonly element: HTMLElement;
  private readonly list: HTMLElement;
  private readonly status: HTMLElement;
  /** What the sheet reads (the expression part's words: shown once expressions work). */
  private readonly hint: HTMLElement;
  private evaluate: ((text: string) => Evaluated) | null = null;
  private loading: Promise<void> | null = null;
  private rows: Row[] = [];
  private lab: LabController | null = null;
  private rowKeys = '';

  constructor(
    private readonly text: Catalogue,
    private readonly locale: string,
  ) {
    const el = document.createElement('section');
    el.className = 'parameter-sheet';
    el.setAttribute('role', 'region');
    el.setAttribute('aria-labelledby', 'sheet-title');
    el.hidden = true;
    const head = document.createElement('div');
    head.className = 'sheet-head';
    const title = document.createElement('h2');
    title.id = 'sheet-title';
    title.textContent = text.sheetTitle;
    const close = document.createElement('button');
    close.type = 'button';
    close.className = 'sheet-close';
    close.textContent = text.close;
    close.addEventListener('click', () => {
      this.close();
    });
    head.append(title, close);
    const hint = (this.hint = document.createElement('p'));
    hint.className = 'sheet-hint';
    this.status = document.createElement('p');
    this.status.className = 'sheet-status';
    this.status.setAttribute('role', 'status');
    this.list = document.createElement('div');
    this.list.className = 'sheet-rows';
    el.append(head, hint, this.status, this.list);
    el.addEventListener('keydown', (e) => {
      if (e.key === 'Escape') this.close();
    });
    this.element = el;
  }

  get isOpen(): boolean {
    return !this.element.hidden;
  }

  open(lab: LabController): void {
    this.lab = lab;
    this.element.hidden = false;
    this.rowKeys = '';
    this.refresh();
    this.rows[0]?.input.focus();
    if (!this.evaluate && !this.loading) {
      this.status.textContent = this.text.sheetLoading;
      // mathjs is a lazy part of its own, fetched only now.
      this.loading = loadPart('expression')
        .then((m) => {
          this.evaluate = m.evaluateTyped;
          this.hint.textContent = m.sheetHint(this.locale);
          this.status.textContent = '';
        })
        .catch(() => {
          this.evaluate = plainEvaluate;
          this.status.textContent = this.text.sheetLoadFailed;
        });
    }
  }

  close(): void {
    this.element.hidden = true;
    this.element.dispatchEvent(new Event('sheetclose'));
  }

  /** Follows the lab: rebuilds the rows when the mode's inputs change, and updates values the student is not editing. */
  refresh(lab: LabController | null = this.lab): void {
    if (!lab || !this.isOpen) return;
    this.lab = lab;
    const specs = lab.parameters;
    const keys = specs.map((s) => s.key).join(',');
    if (keys !== this.rowKeys) this.build(specs, keys);
    for (const row of this.rows) {
      if (document.activeElement === row.input || row.input.dataset.dirty === 'true') continue;
      const v = row.spec.value();
      // Every digit the link keeps, with the language's decimal mark (3,1415926536): the sheet reads it back either way.
      row.input.value = v === null ? '' : formatQueryNumber(v).replace('.', this.text.decimalMark);
    }
  }

  private build(specs: readonly ParameterSpec[], keys: string): void {
    this.rowKeys = keys;
    this.rows = specs.map((spec) => {
      const element = document.createElement('div');
      element.className = 'sheet-row';
      const id = `sheet-${spec.key}`;
      const label = document.createElement('label');
      label.htmlFor = id;
      label.textContent = spec.kind === 'angle' ? `${spec.label} (°)` : spec.label;
      const input = document.createElement('input');
      input.id = id;
      input.type = 'text';
      input.autocomplete = 'off';
      input.spellcheck = false;
      input.enterKeyHint = 'done';
      input.dataset.param = spec.key;
      const message = document.createElement('p');
      message.className = 'sheet-message';
      message.id = `${id}-message`;
      // The row's message is said where it is shown, once: a live region of its own, not a copy in the sheet's status.
      message.setAttribute('role', 'status');
      input.setAttribute('aria-describedby', message.id);
      const set = document.createElement('button');
      set.type = 'button';
      set.textContent = this.text.sheetSet;
      set.setAttribute('aria-label', `${this.text.sheetSet} ${spec.label}`);
      input.addEventListener('input', () => {
        input.dataset.dirty = 'true';
      });
      const row: Row = { element, spec, input, message };
      input.addEventListener('keydown', (e) => {
        if (e.key !== 'Enter' || e.isComposing) return;
        e.preventDefault();
        void this.apply(row);
      });
      set.addEventListener('click', () => {
        void this.apply(row);
      });
      element.append(label, input, set, message);
      return row;
    });
    this.list.replaceChildren(...this.rows.map((r) => r.element));
  }

  private async apply(row: Row): Promise<void> {
    if (this.loading) await this.loading;
    const lab = this.lab;
    if (!lab) return;
    const result = readTypedValue(row.input.value, row.spec.kind, this.evaluate ?? plainEvaluate);
    if (!result.ok) {
      this.report(row, formatNotice(this.text, result.notice), false);
      return;
    }
    const restore = lab.checkpoint();
    // Read through a function: TypeScript would otherwise narrow lab.closed to its first value.
    const isClosed = (): boolean => lab.closed;
    const wasClosed = isClosed();
    // The same validation as a URL: ranges, reachability, and a notice for anything refused.
    // String() is the shortest exact decimal: a typed sqrt(2)/2 keeps every digit.
    const notices = lab.applyQuery(new URLSearchParams([[row.spec.key, String(result.value)]]));
    const angle = row.spec.kind === 'angle';
    const shown = `${formatFixed(this.locale, result.value, angle ? 2 : 4)}${angle ? '°' : ''}`;
    if (notices.length > 0) {
      // Nothing was taken, but applying the query re-solved the lab (3RRR roots numbered afresh): put it back as it was.
      restore();
      // Said with the row's name (θ2, φ), not the link key (t2, phi) the value went through.
      const reason = notices.map((n) => formatNotice(this.text, relabelled(n, row.spec.key, row.spec.label, row.input.value.trim()))).join('; ');
      this.report(row, fill(this.text.sheetRefused, { reason }), false);
    } else if (wasClosed && !isClosed()) {
      // The robot's own words for why, where it has them (the 3-RPR: which legs a new stroke leaves out), read before the restore.
      const cause = lab.openCause;
      restore();
      lab.resetView();
      const words = { key: row.spec.label, value: shown, cause };
      this.report(row, fill(cause ? this.text.sheetImpossibleCause : this.text.sheetImpossible, words), false);
    } else {
      row.input.dataset.dirty = 'false';
      this.report(row, fill(this.text.sheetDone, { key: row.spec.label, value: shown }), true);
      this.refresh();
    }
  }

  private report(row: Row, message: string, ok: boolean): void {
    row.message.textContent = message;
    row.message.dataset.ok = String(ok);
    row.input.setAttribute('aria-invalid', String(!ok));
  }
}
