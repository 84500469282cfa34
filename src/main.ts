// Entry point: reads the page options and language, builds the shell with its labs, restores the state from the URL, and keeps the URL, the live region and a parent page following the user's changes.
import './view/styles.css';
import { completeCatalogue, formatNotice, pickLanguage } from './i18n';
import { fill } from './i18n/en';
import { notice, type Notice } from './model/notice';
import { pageOptionEntries, parsePageOptions, type PageOptions } from './model/pageOptions';
import { buildQuery } from './model/queryValues';
import { keyNotices, PAGE_KEYS } from './model/queryKeys';
import { registerServiceWorker } from './registerServiceWorker';
import { warmUpSteps, type WarmUp } from './model/warmUp';
import { runWhenIdle } from './view/runWhenIdle';
import { UndoHistory, type Snapshot } from './model/undoHistory';
import { Announcer } from './view/Announcer';
import { AppShell, type LabFactory } from './view/AppShell';
import { copyText } from './view/clipboard';
import type { EmbedBridge } from './view/embedBridge';
import type { FirstHint } from './view/FirstHint';
import { onFrameWork } from './view/frameScheduler';
import type { LabController, LabViewOptions } from './view/LabController';
import { ParameterSheet } from './view/ParameterSheet';
import type { ShareChoice, ShareDialog } from './view/ShareDialog';
import { loadPart } from './view/lazyParts';
import { Lab } from './view/Lab';
import * as robotKit from './view/robotKit';
import { ROBOTS } from './robots';

// A robot part (a classic script) uses the page's own modules through this global (src/view/robotKit.ts).
(globalThis as unknown as Record<string, unknown>)[robotKit.ROBOT_KIT_GLOBAL] = robotKit;

const params = new URLSearchParams(window.location.search);
const page = parsePageOptions(params);
const options: PageOptions = page.options;
const language = pickLanguage(options.lang, navigator.languages);
// Only English is in the first load; a Spanish page waits for its catalogue (a lazy part; English where it cannot load).
const text = completeCatalogue(language === 'es' ? await loadPart('spanish').then((part) => part.es, () => ({})) : {});
document.documentElement.lang = language;
document.title = `${text.appTitle} — ${text.appSubtitle}`;
if (options.embed) document.documentElement.classList.add('embed');

const announcer = new Announcer();
let bridge: EmbedBridge | null = null;
let stateTimer: number | undefined;
let history: UndoHistory | null = null;
/** Issue 20 §4: the first-visit hint in p1 (a lazy part, loaded in idle time), and whether a drag came before it. */
let hint: FirstHint | null = null;
let draggedEarly = false;
/** Presets and resets applied so far: each is a discrete step even when it leaves the numbers as they were. */
let designLoads = 0;
/** The next URL write adds a browser history entry (a preset, reset, mode or robot switch), not replaces the current one. */
let pushEntry = false;

/**
 * Called whenever a lab's state changed; the parent page hears of it at most every 200 ms and the URL follows when a
 * drag ends (browsers warn about faster replaceState, and on a slow phone one replaceState costs more than a frame).
 */
function stateChanged(): void {
  const lab = shell.active;
  if (lab) announcer.changed(() => lab.describe(), lab.dragging);
  if (lab && hint) hint.changed(lab);
  else if (lab?.dragging) draggedEarly = true;
  if (lab) sheet.refresh(lab);
  if (history && lab && history.changed(lab.dragging) === 'discrete') pushEntry = true;
  if (history) shell.setUndoable(history.canUndo, history.canRedo);
  publishSoon();
}

/** The URL (and a parent page) hear of the state 200 ms after the first change of a burst. */
function publishSoon(): void {
  if (stateTimer === undefined) stateTimer = window.setTimeout(publishState, 200);
}

/** A correction (a link's path refused once its part loaded) is the state undo starts from, and the URL follows it. */
function stateCorrected(): void {
  const lab = shell.active;
  if (!lab || lab.dragging) {
    stateChanged();
    return;
  }
  history?.corrected();
  publishSoon();
}

let publishedQuery = '';
/** Only a lab in a frame has a parent page to tell during a drag; on its own page nothing needs the query until the finger lifts. */
const embeddedInFrame = window.parent !== window;

function publishState(): void {
  stateTimer = undefined;
  if (shell.active?.dragging && !embeddedInFrame) {
    publishSoon();
    return;
  }
  const query = `?${currentQuery()}`;
  if (query !== publishedQuery) {
    publishedQuery = query;
    bridge?.stateChanged();
  }
  if (shell.active?.dragging) {
    // Look again shortly: the URL is written once the finger lifts.
    publishSoon();
    return;
  }
  try {
    // Back and Forward move between designs, modes and robots; an embedded lab never adds entries (Back is the host page's).
    if (pushEntry && !options.embed && query !== window.location.search) window.history.pushState(null, '', `${query}${window.location.hash}`);
    else if (query !== window.location.search) window.history.replaceState(null, '', `${query}${window.location.hash}`);
    pushEntry = false;
  } catch {
    // A sandboxed frame (opaque origin) may not rewrite its URL; the state still reaches the parent by message.
  }
}

/** The active lab's state plus the page options in force (so a copied link reproduces the page as seen). */
function currentQuery(choice: Partial<ShareChoice> = {}): string {
  const lab = shell.active;
  const linked = { ...options, ...choice, lang: options.lang };
  // A link fixed to one mode is written in that mode, so it opens without "mode=… is not available here".
  const labQuery = lab?.query(linked.fixedMode ?? undefined) ?? '';
  return [labQuery, buildQuery(pageOptionEntries(linked))].filter((s) => s !== '').join('&');
}

const baseUrl = (): string => `${window.location.origin}${window.location.pathname}`;

const viewOptions: LabViewOptions = {
  locale: language,
  geometryLocked: options.lockGeometry,
  fixedMode: options.fixedMode,
  panels: options.panels,
  onStateChange: stateChanged,
  onStateCorrected: stateCorrected,
  notify: (messages) => {
    shell.showNotices(messages);
  },
};

/** The warm-up rounds of the robots loaded so far (run in idle time: see the end of this file). */
const warmUps: WarmUp[] = [];
/** Set once the first warm-up is scheduled: a robot loaded after it warms up on its own. */
let warmingStarted = false;
const factories: LabFactory[] = ROBOTS.map((r) => ({
  robot: r.id,
  label: text[r.label],
  load: () =>
    r.load().then((robot) =>
      robot.use<() => LabController>((declaration) => {
        const warmUp = declaration.capabilities.warmUp;
        if (warmUp && warmingStarted) runWhenIdle(warmUpSteps([warmUp]));
        else if (warmUp) warmUps.push(warmUp);
        return () => new Lab(declaration, declaration.createModel(), text, viewOptions);
      }),
    ),
}));

const sheet = new ParameterSheet(text, language);
/** The Share dialog's code loads on first use (a classic script, so also in sandboxed frames): the first load stays small. */
let share: ShareDialog | null = null;
function openShare(): void {
  loadPart('share')
    .then(({ ShareDialog: Dialog }) => {
      if (!share) {
        share = new Dialog(text, language, (choice) => `${baseUrl()}?${currentQuery(choice)}`);
        shell.root.append(share.element);
      }
      share.open();
    })
    .catch(() => {
      shell.showMessage(text.linkCopyFailed, linkField(`${baseUrl()}?${currentQuery()}`));
    });
}

/** A read-only field holding a link, for copying by hand. */
function linkField(url: string): HTMLInputElement {
  const field = document.createElement('input');
  field.readOnly = true;
  field.value = url;
  field.setAttribute('aria-label', text.shareLink);
  return field;
}

const shell: AppShell = new AppShell(
  text,
  factories,
  {
    undo: () => {
      stepHistory('undo');
    },
    redo: () => {
      stepHistory('redo');
    },
    copyLink: () => {
      const url = `${baseUrl()}?${currentQuery()}`;
      void copyText(url).then((ok) => {
        if (ok) {
          announcer.say(text.linkCopied);
          shell.flash(text.linkCopied);
        } else {
          const field = linkField(url);
          shell.showMessage(text.linkCopyFailed, field);
          field.select();
        }
      });
    },
    reset: () => {
      designLoads++;
      shell.active?.applyPreset('default');
      announcer.say(text.resetDone);
    },
    preset: (id) => {
      designLoads++;
      const lab = shell.active;
      if (lab?.applyPreset(id)) announcer.say(fill(text.presetApplied, { name: lab.presets.find((p) => p.id === id)?.label ?? id }));
    },
    share: () => {
      openShare();
    },
    language: (lang) => {
      // The whole state is in the URL, so a reload in the new language loses nothing of the lab on screen.
      const next = new URLSearchParams(currentQuery());
      next.set('lang', lang);
      window.location.search = `?${next.toString()}`;
    },
    switched: (lab) => {
      if (sheet.isOpen) sheet.open(lab);
      showPathState();
      stateChanged();
    },
    loadFailed: (robot) => {
      shell.showMessage(formatNotice(text, notice('noticeRobotUnavailable', { raw: robot })));
    },
  },
  language,
  options.embed,
);
shell.mount(document.getElementById('app') ?? document.body);
shell.root.append(announcer.element, sheet.element);
const sheetButton = document.createElement('button');
sheetButton.type = 'button';
sheetButton.className = 'tool tool-values';
sheetButton.textContent = text.openSheet;
sheetButton.setAttribute('aria-expanded', 'false');
sheetButton.addEventListener('click', () => {
  const lab = shell.active;
  if (sheet.isOpen) sheet.close();
  else if (lab) sheet.open(lab);
  sheetButton.setAttribute('aria-expanded', String(sheet.isOpen));
});
sheet.element.addEventListener('sheetclose', () => {
  sheetButton.setAttribute('aria-expanded', 'false');
  sheetButton.focus();
});
shell.tools.insertBefore(sheetButton, shell.tools.querySelector('.tool-share'));
// Issue 13's path tool: its bar, playback, plots and files load on first use (the lazy part "paths").
const pathButton = document.createElement('button');
pathButton.type = 'button';
pathButton.className = 'tool tool-path';
pathButton.textContent = text.pathTool;
pathButton.addEventListener('click', () => {
  shell.active?.togglePath();
});
// aria-expanded: whether the shown lab's path bar is open (the part says when it opens or closes one; a switch shows another lab's).
function showPathState(): void {
  pathButton.setAttribute('aria-expanded', String(shell.active?.element.classList.contains('path-open') === true));
}
showPathState();
shell.root.addEventListener('pathbar', showPathState);
shell.tools.insertBefore(pathButton, shell.tools.querySelector('.tool-share'));

/**
 * Applies a whole query (URL on load, or a trusted parent's message): robot, preset, then the lab's own keys; any other
 * key, and a key given twice, gets a notice. A message may not set page options other than robot and preset.
 */
function applyQuery(query: URLSearchParams, fromLink: boolean): Notice[] {
  const notices: Notice[] = [];
  const requested = query.get('robot');
  const known = factories.some((f) => f.robot === requested);
  if (requested !== null && !known) notices.push(notice('noticeUnknownRobot', { raw: requested, choices: factories.map((f) => f.robot).join(', ') }));
  // Offline before the robot's part was cached: said, and the lab on screen stays.
  const loaded = requested !== null && known && shell.isLoaded(requested);
  if (requested !== null && known && !loaded) notices.push(notice('noticeRobotUnavailable', { raw: requested }));
  const lab: LabController = loaded ? shell.show(requested) : (shell.active ?? shell.show(ROBOTS[0]?.id ?? ''));
  const preset = query.get('preset');
  if (preset !== null && !lab.applyPreset(preset)) {
    notices.push(notice('noticeUnknownPreset', { raw: preset, choices: lab.presets.map((p) => p.id).join(', ') }));
  }
  const keys = keyNotices(query, lab.robot, lab.linkKeys, fromLink ? PAGE_KEYS : ['robot', 'preset']);
  return [...notices, ...keys, ...lab.applyQuery(query)];
}

/** applyQuery once the robot the query names is loaded: at once when it is (or is no robot of the lab), else after its part loads. */
function applyQueryLoaded(query: URLSearchParams, fromLink: boolean): Notice[] | Promise<Notice[]> {
  const requested = query.get('robot');
  if (requested === null || shell.isLoaded(requested) || !factories.some((f) => f.robot === requested)) return applyQuery(query, fromLink);
  return shell.load(requested).then(
    () => applyQuery(query, fromLink),
    () => applyQuery(query, fromLink),
  );
}
/** Calls `then` with the value, at once when it is not a promise. */
function whenDone<T>(value: T | Promise<T>, then: (v: T) => void): void {
  if (value instanceof Promise) void value.then(then);
  else then(value);
}

// The default robot, and the one a link asks for, are loaded before the first lab is built: no flash of another robot.
const firstRobots = [...new Set([ROBOTS[0]?.id, params.get('robot')])].filter((id): id is string => id !== undefined && id !== null && factories.some((f) => f.robot === id));
await Promise.all(firstRobots.map((id) => shell.load(id).catch(() => undefined)));
shell.showNotices([...page.notices, ...applyQuery(params, true)].map((n) => formatNotice(text, n)));
// Only a lab in a frame has a course page to talk to: the bridge is a lazy part (it loads in sandboxed frames too).
if (embeddedInFrame) {
  void loadPart('embed').then(
    (part) => {
      bridge = new part.EmbedBridge(options.parents, {
        current: () => ({ robot: shell.active?.robot ?? '', query: currentQuery() }),
        apply: (query) => {
          const said = (notices: Notice[]): string[] => notices.map((n) => formatNotice(text, n));
          const notices = applyQueryLoaded(query, false);
          return notices instanceof Promise ? notices.then(said) : said(notices);
        },
        reachable: () => shell.active?.closed ?? false,
      });
      // The bridge has just posted "ready" with this query: a first "state" would only repeat it.
      publishedQuery = `?${currentQuery()}`;
    },
    // Offline before the part was cached: the lab works, unheard by its page.
    () => undefined,
  );
}

// The first-visit hint: on a page of its own, and in a frame when its host asks (hint=1).
if (!options.embed || options.hint) {
  runWhenIdle([
    () =>
      loadPart('hint').then(
        (part) => {
          hint = part.createFirstHint({ language, planeShown: options.panels.has('p2'), draggedEarly });
          if (shell.active) hint.changed(shell.active);
        },
        () => undefined,
      ),
  ]);
}

/** What undo goes back to: the lab on screen, exactly (its checkpoint), keyed by its link. */
function snapshot(): Snapshot {
  const lab = shell.active;
  const robot = lab?.robot ?? 'five-bar';
  const query = lab?.query() ?? '';
  const restore = lab?.checkpoint();
  return {
    key: `${robot}?${query}`,
    discrete: `${robot}|${new URLSearchParams(query).get('mode') ?? ''}|${String(designLoads)}`,
    restore: () => {
      shell.show(robot);
      restore?.();
    },
  };
}
history = new UndoHistory(snapshot);

function stepHistory(direction: 'undo' | 'redo'): void {
  const lab = shell.active;
  if (!history || !lab) return;
  const moved = direction === 'undo' ? history.undo(lab.dragging) : history.redo(lab.dragging);
  if (moved) {
    pushEntry = false;
    announcer.say(direction === 'undo' ? text.undone : text.redone);
  }
  shell.setUndoable(history.canUndo, history.canRedo);
}

/** Input types that hold no typed text, so no undo of their own: Ctrl+Z on a focused mode radio is the lab's. */
const NO_TEXT_INPUTS: ReadonlySet<string> = new Set(['radio', 'checkbox', 'button', 'submit', 'reset', 'range', 'color', 'file', 'image']);

// Ctrl/Cmd+Z undoes, Shift+Ctrl/Cmd+Z (or Ctrl+Y) redoes; in a text field the field's own undo is left alone.
document.addEventListener('keydown', (e) => {
  if (!(e.ctrlKey || e.metaKey) || e.altKey) return;
  const target = e.target as HTMLElement | null;
  const textField = target instanceof HTMLInputElement ? !NO_TEXT_INPUTS.has(target.type) : target?.tagName === 'TEXTAREA';
  if (target && (target.isContentEditable || textField)) return;
  const key = e.key.toLowerCase();
  if (key === 'z' || key === 'y') {
    e.preventDefault();
    stepHistory(key === 'y' || e.shiftKey ? 'redo' : 'undo');
  }
});

// Back and Forward: the entry's link is applied (designs, modes and robots the student moved between).
window.addEventListener('popstate', () => {
  whenDone(applyQueryLoaded(new URLSearchParams(window.location.search), true), (notices) => {
    shell.showNotices(notices.map((n) => formatNotice(text, n)));
    publishedQuery = `?${currentQuery()}`;
    // Recorded now (an undo step), so the frame's change report does not take it for a new discrete step to push.
    history.changed(false);
    pushEntry = false;
  });
});

// ?bench collects each frame's main-thread work for `npm run bench:browser`.
if (params.has('bench')) {
  const frames: number[] = [];
  (window as unknown as { __frameWork: number[] }).__frameWork = frames;
  onFrameWork((ms) => frames.push(ms));
}

registerServiceWorker();
// Compile the drag paths in idle time, so a student's first drag is as fluid as the rest (src/model/warmUp.ts).
// (Warming the drawing code too, by redrawing the panels in idle time, was measured and made drags slower.)
// The robots the page opened with (the default one, and the one a link named); a robot loaded later warms up then.
warmingStarted = true;
runWhenIdle(warmUpSteps(warmUps), () => {
  // ?bench: the browser benchmark starts its drags once this idle work is done, as a student's first drag comes after load.
  if (params.has('bench')) (window as unknown as { __idleWorkDone: boolean }).__idleWorkDone = true;
});
