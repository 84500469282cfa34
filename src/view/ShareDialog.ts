// The share/embed dialog: every page-level URL option (embed, hint, lock, modes, panels, parent) as a control, with the link and a copy-ready iframe snippet.
import { fill, shareEn, type Catalogue, type ShareWords } from '../i18n/en';
import { shareEs } from '../i18n/es';
import { isOrigin, PANEL_IDS, type Language, type PageOptions, type PanelId } from '../model/pageOptions';
import { copyText } from './clipboard';

export type ShareChoice = Pick<PageOptions, 'embed' | 'hint' | 'lockGeometry' | 'fixedMode' | 'panels' | 'parents'>;

/** The dialog's styles, added with it (a lazy part's: kept out of the first load's stylesheet). */
const SHARE_CSS =
  '.share-dialog{max-width:min(36rem,calc(100vw - 24px));border:1px solid var(--line);border-radius:10px;padding:14px 16px;color:var(--ink)}' +
  '.share-dialog::backdrop{background:rgb(20 33 61/.45)}.share-dialog h2{margin:0 0 8px;font-size:1.05rem}' +
  '.share-dialog form{display:flex;flex-direction:column;gap:8px;font-size:.85rem}.share-row{display:flex;align-items:center;gap:6px;min-height:32px}' +
  '.share-column{flex-direction:column;align-items:stretch}.share-row input[type=checkbox]{width:20px;height:20px;margin:0}' +
  '.share-panels{border:1px solid var(--line);border-radius:6px;padding:2px 8px}' +
  '.share-output{display:grid;grid-template-columns:1fr auto;gap:4px 6px;align-items:center}.share-output label{grid-column:1/-1;color:var(--muted)}' +
  // Control boundaries at 3:1 (WCAG 1.4.11), as the page's other controls (styles.css).
  '.share-output input,.share-output textarea,.share-row input[type=text],.share-row select{font:inherit;font-size:.8rem;min-height:32px;padding:4px 6px;border:1px solid #767f92;border-radius:6px}' +
  '.share-output textarea{resize:vertical;font-family:ui-monospace,monospace}' +
  '.share-dialog button{min-height:36px;padding:0 12px;border:1px solid #767f92;border-radius:6px;background:#fff;color:var(--ink);font:inherit;cursor:pointer}' +
  // The note naming parent origins left out of the link (issue 10 §4).
  '.share-close{align-self:flex-end}.share-warning{margin:0;color:#8f2412;font-size:.8rem;overflow-wrap:anywhere}.share-warning[hidden]{display:none}';

export class ShareDialog {
  readonly element: HTMLDialogElement;
  private readonly link: HTMLInputElement;
  private readonly snippet: HTMLTextAreaElement;
  private readonly embed: HTMLInputElement;
  /** hint=1: the embedded lab shows the first-visit hint too (only with embed). */
  private readonly hint: HTMLInputElement;
  private readonly lock: HTMLInputElement;
  private readonly modes: HTMLSelectElement;
  private readonly panels = new Map<PanelId, HTMLInputElement>();
  private readonly parent: HTMLInputElement;
  /** Names what the parent field holds that is not an origin (left out of the link). */
  private readonly parentWarning: HTMLElement;
  /** The dialog's own words (its lazy part carries them; the page's catalogue has the shared ones). */
  private readonly words: ShareWords;

  constructor(
    text: Catalogue,
    language: Language,
    /** Builds the URL of the current state with these page options. */
    private readonly urlFor: (choice: ShareChoice) => string,
  ) {
    const words = (this.words = language === 'es' ? shareEs : shareEn);
    const style = document.createElement('style');
    style.textContent = SHARE_CSS;
    document.head.append(style);
    const d = document.createElement('dialog');
    d.className = 'share-dialog';
    d.setAttribute('aria-labelledby', 'share-title');
    const title = document.createElement('h2');
    title.id = 'share-title';
    title.textContent = words.shareTitle;
    const form = document.createElement('form');
    // Enter in the text field would submit the form (and close the dialog); nothing here is submitted.
    form.addEventListener('submit', (e) => {
      e.preventDefault();
    });
    this.embed = this.checkbox(form, words.shareEmbedOnly, 'share-embed');
    this.hint = this.checkbox(form, words.shareHint, 'share-hint');
    this.lock = this.checkbox(form, words.shareLock, 'share-lock');
    const modesLabel = document.createElement('label');
    modesLabel.className = 'share-row';
    modesLabel.textContent = `${words.shareModes} `;
    this.modes = document.createElement('select');
    for (const [value, label] of [['both', words.shareModesBoth], ['fk', words.shareModesFk], ['ik', words.shareModesIk]] as const) {
      const o = document.createElement('option');
      o.value = value;
      o.textContent = label;
      this.modes.append(o);
    }
    modesLabel.append(this.modes);
    form.append(modesLabel);
    const panels = document.createElement('fieldset');
    panels.className = 'share-panels';
    const legend = document.createElement('legend');
    legend.textContent = words.sharePanels;
    panels.append(legend);
    const panelNames: Record<PanelId, string> = { p1: 'p1', p2: words.panelP2, p3: words.panelP3, p4: words.panelP4 };
    for (const id of PANEL_IDS.filter((p) => p !== 'p1')) {
      this.panels.set(id, this.checkbox(panels, panelNames[id], `share-${id}`, true));
    }
    form.append(panels);
    const parentLabel = document.createElement('label');
    parentLabel.className = 'share-row share-column';
    parentLabel.textContent = words.shareParent;
    this.parent = document.createElement('input');
    this.parent.type = 'text';
    this.parent.placeholder = 'https://course.example.edu';
    this.parent.autocomplete = 'off';
    parentLabel.append(this.parent);
    this.parentWarning = document.createElement('p');
    this.parentWarning.className = 'share-warning';
    this.parentWarning.id = 'share-parent-warning';
    this.parentWarning.setAttribute('role', 'status');
    this.parent.setAttribute('aria-describedby', this.parentWarning.id);
    form.append(parentLabel, this.parentWarning);
    this.link = document.createElement('input');
    this.link.readOnly = true;
    this.snippet = document.createElement('textarea');
    this.snippet.readOnly = true;
    this.snippet.rows = 3;
    form.append(this.output(text.shareLink, this.link), this.output(words.shareEmbed, this.snippet));
    // A plain button, not a form submission: a frame sandboxed without allow-forms blocks even method="dialog".
    const close = document.createElement('button');
    close.type = 'button';
    close.textContent = text.close;
    close.className = 'share-close';
    close.addEventListener('click', () => {
      if (typeof d.close === 'function') d.close();
      else d.removeAttribute('open');
    });
    form.append(close);
    form.addEventListener('input', () => {
      this.update();
    });
    d.append(title, form);
    this.element = d;
  }

  open(): void {
    this.update();
    if (typeof this.element.showModal === 'function') this.element.showModal();
    else this.element.setAttribute('open', '');
  }

  /** The parent field's entries: the origins the link takes, and the rest, which it leaves out. */
  private parentEntries(): { origins: string[]; dropped: string[] } {
    const entries = this.parent.value.split(',').map((s) => s.trim()).filter((s) => s !== '');
    return { origins: entries.filter(isOrigin), dropped: entries.filter((s) => !isOrigin(s)) };
  }

  private choice(): ShareChoice {
    const mode = this.modes.value;
    return {
      embed: this.embed.checked,
      hint: this.embed.checked && this.hint.checked,
      lockGeometry: this.lock.checked,
      fixedMode: mode === 'fk' || mode === 'ik' ? mode : null,
      panels: new Set(['p1', ...[...this.panels].filter(([, box]) => box.checked).map(([id]) => id)] as PanelId[]),
      parents: this.parentEntries().origins,
    };
  }

  private update(): void {
    const { dropped } = this.parentEntries();
    const warning = dropped.length > 0 ? fill(this.words.shareParentDropped, { list: dropped.join(', ') }) : '';
    if (this.parentWarning.textContent !== warning) this.parentWarning.textContent = warning;
    this.parentWarning.hidden = warning === '';
    // A page of its own always shows the hint: hint=1 asks only a lab alone in a frame.
    this.hint.disabled = !this.embed.checked;
    const url = this.urlFor(this.choice());
    this.link.value = url;
    this.snippet.value = `<iframe src="${url.replace(/&/g, '&amp;').replace(/"/g, '&quot;')}" title="m-PaRoLa" width="800" height="600" style="border:0;max-width:100%" allow="clipboard-write"></iframe>`;
  }

  private checkbox(parent: HTMLElement, label: string, id: string, checked = false): HTMLInputElement {
    const row = document.createElement('label');
    row.className = 'share-row';
    const box = document.createElement('input');
    box.type = 'checkbox';
    box.id = id;
    box.checked = checked;
    row.append(box, document.createTextNode(` ${label}`));
    parent.append(row);
    return box;
  }

  private output(label: string, field: HTMLInputElement | HTMLTextAreaElement): HTMLElement {
    const wrap = document.createElement('div');
    wrap.className = 'share-output';
    const l = document.createElement('label');
    l.textContent = label;
    const id = `share-out-${label.replace(/\W+/g, '-').toLowerCase()}`;
    field.id = id;
    l.htmlFor = id;
    const copy = document.createElement('button');
    copy.type = 'button';
    copy.textContent = this.words.copy;
    copy.addEventListener('click', () => {
      void copyText(field.value).then((ok) => {
        copy.textContent = ok ? this.words.copied : this.words.copy;
        if (!ok) field.select();
      });
    });
    wrap.append(l, field, copy);
    return wrap;
  }
}
