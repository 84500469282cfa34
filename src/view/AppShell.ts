// The page around the labs: title bar with the robot switcher (each lab keeps its own state), the tools row, and a dismissable notice for refused values.
import { fill, type Catalogue } from '../i18n/en';
import { LANGUAGE_NAMES } from '../i18n';
import { LANGUAGES, type Language } from '../model/pageOptions';
import { setA11yWords } from './a11yWords';
import { forgetPanelRects } from './CanvasPanel';
import type { LabController, RobotId } from './LabController';

/** A robot of the switcher: its label, and how to load it (at once for one in the first load, a lazy part for another) and get its lab's maker. */
export type LabFactory = { robot: RobotId; label: string; load: () => Promise<() => LabController> };

export type ShellActions = {
  undo: () => void;
  redo: () => void;
  copyLink: () => void;
  reset: () => void;
  preset: (id: string) => void;
  share: () => void;
  language: (lang: Language) => void;
  switched: (lab: LabController) => void;
  /** The switcher's robot could not be loaded (offline before its part was cached): the lab on screen stays. */
  loadFailed: (robot: RobotId) => void;
};

export class AppShell {
  readonly root: HTMLElement;
  /** The tools row, where features add their buttons (e.g. the parameter sheet). */
  readonly tools: HTMLElement;
  private readonly notices: HTMLElement;
  private readonly main: HTMLElement;
  private readonly presetSelect: HTMLSelectElement;
  private readonly undoButton: HTMLButtonElement;
  private readonly redoButton: HTMLButtonElement;
  private readonly labs = new Map<RobotId, LabController>();
  /** The robots loaded so far, each one's lab maker. */
  private readonly makers = new Map<RobotId, () => LabController>();
  private readonly switchInputs = new Map<RobotId, HTMLInputElement>();
  private current: LabController | null = null;
  /** Counts show() and open() calls: a robot that finishes loading after a later choice is not shown over it. */
  private choices = 0;

  constructor(
    private readonly text: Catalogue,
    private readonly factories: readonly LabFactory[],
    private readonly actions: ShellActions,
    language: Language,
    embed: boolean,
  ) {
    setA11yWords(text);
    this.root = document.createElement('div');
    this.root.className = embed ? 'app app-embed' : 'app';
    const header = document.createElement('div');
    header.className = 'app-header';
    const title = document.createElement('h1');
    const name = document.createElement('span');
    name.className = 'app-name';
    name.textContent = text.appTitle;
    const subtitle = document.createElement('span');
    subtitle.className = 'app-subtitle';
    subtitle.textContent = text.appSubtitle;
    title.append(name, subtitle);
    header.append(title, this.switcher());

    this.tools = document.createElement('div');
    this.tools.className = 'app-tools';
    this.tools.setAttribute('role', 'toolbar');
    this.tools.setAttribute('aria-label', text.toolbar);
    this.presetSelect = document.createElement('select');
    this.presetSelect.className = 'preset-select';
    this.presetSelect.setAttribute('aria-label', text.preset);
    this.presetSelect.addEventListener('change', () => {
      const id = this.presetSelect.value;
      this.presetSelect.value = '';
      if (id) actions.preset(id);
    });
    const languageSelect = document.createElement('select');
    languageSelect.className = 'language-select';
    languageSelect.setAttribute('aria-label', text.language);
    for (const lang of LANGUAGES) {
      const o = document.createElement('option');
      o.value = lang;
      o.lang = lang;
      o.textContent = LANGUAGE_NAMES[lang];
      languageSelect.append(o);
    }
    languageSelect.value = language;
    languageSelect.addEventListener('change', () => {
      actions.language(languageSelect.value as Language);
    });
    // Icons with the word as their name: two more words would push the language menu off a 360 px phone.
    this.undoButton = this.iconButton(text.undo, 'undo', 'M6 5 2 9l4 4M2.5 9H10a4 4 0 0 1 0 8H7', actions.undo);
    this.redoButton = this.iconButton(text.redo, 'redo', 'M12 5l4 4-4 4M15.5 9H8a4 4 0 0 0 0 8h3', actions.redo);
    this.setUndoable(false, false);
    this.tools.append(
      this.undoButton,
      this.redoButton,
      this.button(text.copyLink, 'copy-link', actions.copyLink),
      this.button(text.reset, 'reset', actions.reset),
      this.presetSelect,
      this.button(text.share, 'share', actions.share),
      languageSelect,
    );

    this.notices = document.createElement('div');
    this.notices.className = 'app-notices';
    this.notices.setAttribute('role', 'alert');
    this.notices.hidden = true;
    // The notices sit above the panels: when they appear, grow or go, the panels move (even under a finger).
    new ResizeObserver(forgetPanelRects).observe(this.notices);
    this.main = document.createElement('main');
    this.main.className = 'app-main';
    // The title bar and the tools row are the page's banner landmark (axe: every control inside a landmark).
    const banner = document.createElement('header');
    banner.className = 'app-top';
    banner.append(header, this.tools);
    if (embed) {
      header.hidden = true;
      this.tools.hidden = true;
      // The lab alone still has a heading for assistive technology to find.
      const heading = document.createElement('h1');
      heading.className = 'visually-hidden';
      heading.textContent = `${text.appTitle} — ${text.appSubtitle}`;
      this.main.append(heading);
    }
    this.root.append(banner, this.notices, this.main);
  }

  get active(): LabController | null {
    return this.current;
  }

  mount(container: HTMLElement): void {
    container.replaceChildren(this.root);
  }

  /** Loads `robot` (its part, once; a failed load is tried again next time). */
  async load(robot: RobotId): Promise<void> {
    if (this.makers.has(robot)) return;
    const factory = this.factories.find((f) => f.robot === robot);
    if (!factory) throw new Error(`no robot ${robot}`);
    this.makers.set(robot, await factory.load());
  }

  /** True when `robot` is loaded, so show() builds or shows its lab at once. */
  isLoaded(robot: RobotId): boolean {
    return this.makers.has(robot);
  }

  /**
   * Shows the lab of a loaded `robot`, creating it the first time; the others stay, hidden, with their state. A robot
   * not loaded yet shows the lab on screen (or the first loaded robot's) instead: load() it first.
   */
  show(robot: RobotId): LabController {
    this.choices++;
    let lab = this.labs.get(robot);
    if (!lab) {
      const id = this.makers.has(robot) ? robot : (this.current?.robot ?? [...this.makers.keys()][0]);
      const make = id === undefined ? undefined : this.makers.get(id);
      if (id === undefined || !make) throw new Error('no lab loaded');
      lab = this.labs.get(id) ?? make();
      this.labs.set(id, lab);
      if (!lab.element.isConnected) this.main.append(lab.element);
    }
    for (const other of this.labs.values()) other.element.hidden = other !== lab;
    const input = this.switchInputs.get(lab.robot);
    if (input) input.checked = true;
    if (this.current !== lab) {
      this.current = lab;
      this.refreshPresets(lab);
      this.actions.switched(lab);
    }
    return lab;
  }

  /** Loads `robot` if need be, then shows it; null (the lab on screen stays, its radio checked again) when it cannot load. */
  async open(robot: RobotId): Promise<LabController | null> {
    const choice = ++this.choices;
    try {
      await this.load(robot);
      if (choice !== this.choices) return null;
    } catch {
      if (choice !== this.choices) return null;
      const current = this.current;
      const input = current ? this.switchInputs.get(current.robot) : undefined;
      if (input) input.checked = true;
      this.actions.loadFailed(robot);
      return null;
    }
    return this.show(robot);
  }

  showNotices(list: readonly string[]): void {
    if (list.length === 0) return;
    this.showMessage(fill(this.text.urlIgnored, { list: list.join('; ') }));
  }

  /** A message that stays until dismissed (refused values, a link to copy by hand). */
  showMessage(text: string, extra?: HTMLElement): void {
    this.notices.replaceChildren();
    const message = document.createElement('p');
    message.textContent = text;
    if (extra) message.append(' ', extra);
    const close = document.createElement('button');
    close.type = 'button';
    close.textContent = this.text.dismiss;
    close.addEventListener('click', () => {
      // Hiding the focused button would drop keyboard focus to the page start; the tools row is where it came from.
      const hadFocus = document.activeElement === close;
      this.notices.hidden = true;
      if (hadFocus) (this.tools.hidden ? this.main : this.tools).querySelector<HTMLElement>('button, select, [tabindex="0"]')?.focus();
    });
    this.notices.append(message, close);
    this.notices.hidden = false;
  }

  /** A short confirmation near the tools that fades by itself (the live region says it too). */
  flash(message: string): void {
    let toast = this.root.querySelector<HTMLElement>('.toast');
    if (!toast) {
      toast = document.createElement('p');
      toast.className = 'toast';
      toast.setAttribute('aria-hidden', 'true');
      this.root.append(toast);
    }
    toast.textContent = message;
    toast.hidden = false;
    const shown = toast;
    window.setTimeout(() => {
      shown.hidden = true;
    }, 2000);
  }

  /** Enables the undo and redo buttons as the history allows. */
  setUndoable(canUndo: boolean, canRedo: boolean): void {
    if (this.undoButton.disabled === canUndo) this.undoButton.disabled = !canUndo;
    if (this.redoButton.disabled === canRedo) this.redoButton.disabled = !canRedo;
  }

  private refreshPresets(lab: LabController): void {
    const choose = document.createElement('option');
    choose.value = '';
    choose.textContent = this.text.presetChoose;
    const options = lab.presets.map((p) => {
      const o = document.createElement('option');
      o.value = p.id;
      o.textContent = p.label;
      return o;
    });
    this.presetSelect.replaceChildren(choose, ...options);
    this.presetSelect.value = '';
  }

  private button(label: string, name: string, onClick: () => void): HTMLButtonElement {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = `tool tool-${name}`;
    b.textContent = label;
    b.addEventListener('click', onClick);
    return b;
  }

  private iconButton(label: string, name: string, path: string, onClick: () => void): HTMLButtonElement {
    const b = this.button('', name, onClick);
    b.classList.add('tool-icon');
    b.setAttribute('aria-label', label);
    b.title = label;
    b.innerHTML = `<svg width="18" height="18" viewBox="0 0 18 20" aria-hidden="true" focusable="false" fill="none" stroke="currentColor" stroke-width="1.8" stroke-linecap="round" stroke-linejoin="round"><path d="${path}"/></svg>`;
    return b;
  }

  private switcher(): HTMLElement {
    const group = document.createElement('fieldset');
    group.className = 'robot-switcher';
    const legend = document.createElement('legend');
    legend.textContent = this.text.robotSwitcher;
    group.append(legend);
    for (const f of this.factories) {
      const label = document.createElement('label');
      const input = document.createElement('input');
      input.type = 'radio';
      input.name = 'robot';
      input.value = f.robot;
      input.addEventListener('change', () => {
        if (!input.checked) return;
        // A loaded robot shows at once; another loads first (its part), the lab on screen staying meanwhile.
        if (this.makers.has(f.robot)) this.show(f.robot);
        else void this.open(f.robot);
      });
      const span = document.createElement('span');
      span.textContent = f.label;
      label.append(input, span);
      group.append(label);
      this.switchInputs.set(f.robot, input);
    }
    if (this.factories.length < 2) group.hidden = true;
    return group;
  }
}
