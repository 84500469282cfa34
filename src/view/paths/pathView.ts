// The path tool a lab composes on first use (issue 13): the path bar (shape, play, step, speed, scrubber, plots, files), the path's handles and drawing in p1 (and p2), playback through the page's frame scheduler, and the link value.
//
// Lives in a lazy part with its own copy of every module it imports, so whatever is shared with the page (the frame
// scheduler, the Handle class, the panels) comes in through PathDeps. The tracked path is computed once per path,
// design or branch change (the core does 1000 samples in a few ms); a frame of playback only looks a sample up and
// sets the model's input, as a drag would.
import type { PathEvent, PathSample, TrackedPath, Vec2 } from '../../core';
import { csvNoticeWords, pathWords, type PathWords } from '../../i18n/pathWords';
import type { LabChange } from '../../model/labTypes';
import { parsePathCsv, pathCsv, type PathCsvTable } from '../../model/pathCsv';
import { parsePathQuery, pathQueryValue, type PathDefinition } from '../../model/pathQuery';
import { advanceS, DRAFT_SAMPLES, eventNear, newJointPath, newTaskShape, PATH_SAMPLES, readEndPhi, sampleIndexAt, stepS } from '../../model/pathSession';
import type { HandleSpec } from '../Handle';
import { setData } from '../domWrites';
import type { Sketch } from '../vectorSketch';
import type { ViewTransform } from '../ViewTransform';
import { drawEvents, legendSample, pathPoints, strokePath, type SamplePoint } from './pathDraw';
import { download, panelsPng, panelSvg, showCopyDialog } from './pathFiles';
import { pathPlots } from './pathPlots';
import { PATH_STYLES } from './pathStyles';
import type { PathDeps, PathView } from './types';

const DEG = Math.PI / 180;
const NOWHERE: Vec2 = { x: Number.NaN, y: Number.NaN };
/** The scrubber's steps over s ∈ [0, 1]. */
const SCRUB_STEPS = 1000;
/** The path bar names an event while s is within this of it. */
const EVENT_WIDTH = 0.0015;

/** What the tool holds: a defined path (its link value) or an imported table, and the φ a forward 3RRR path starts from. */
type Session =
  | { kind: 'def'; def: PathDefinition; phi0: number }
  | { kind: 'table'; table: PathCsvTable; tableKind: 'pose' | 'angles'; phi0: number };

type Snapshot = { session: Session | null; s: number };

/** `template` with each {key} replaced by its word. */
const fillWords = (template: string, words: Readonly<Record<string, string>>): string => template.replace(/\{(\w+)\}/g, (whole, key: string) => words[key] ?? whole);

const sessionMode = (session: Session): 'ik' | 'fk' => (session.kind === 'def' ? session.def.mode : session.tableKind === 'pose' ? 'ik' : 'fk');

/** Icons of the playback buttons (text glyphs such as ⏮ are missing from many phone fonts). */
const ICONS = {
  back: 'M4 3v10M13 3 6 8l7 5Z',
  forward: 'M12 3v10M3 3l7 5-7 5Z',
  play: 'M4 2.5 13 8l-9 5.5Z',
  pause: 'M4.5 3v10M11.5 3v10',
} as const;
const icon = (d: string): string =>
  `<svg width="16" height="16" viewBox="0 0 16 16" aria-hidden="true" focusable="false" fill="currentColor" stroke="currentColor" stroke-width="2" stroke-linejoin="round"><path d="${d}"/></svg>`;

/** Sets an attribute only when it differs. */
const setAttr = (el: Element, name: string, value: string): void => {
  if (el.getAttribute(name) !== value) el.setAttribute(name, value);
};

function button(label: string, name: string, onClick: () => void, aria?: string): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.className = `path-${name}`;
  b.textContent = label;
  if (aria) b.setAttribute('aria-label', aria);
  b.addEventListener('click', onClick);
  return b;
}

export function createPathView(deps: PathDeps): PathView {
  const spanish = deps.language.startsWith('es');
  const text: PathWords = spanish ? pathWords.es : pathWords.en;
  const adapter = deps.robot;
  const spec = adapter.spec;
  /** The joint values the link writes as lengths (prismatic inputs), not degrees. */
  const lengths = spec.joints.map((j) => j.unit === 'length');
  /** The end φ (degrees) as the field shows it: to 0.1°, with the page's decimal mark. */
  const endPhiText = (degrees: number): string => {
    const v = Math.round(degrees * 10) / 10;
    return deps.format(v, Number.isInteger(v) ? 0 : 1);
  };
  const { robotPanel, jointPanel } = deps;
  if (!document.getElementById('path-styles')) {
    const style = document.createElement('style');
    style.id = 'path-styles';
    style.textContent = PATH_STYLES;
    document.head.append(style);
  }

  let session: Session | null = null;
  let tracked: TrackedPath | null = null;
  let trackedKey: unknown[] = [];
  let s = 0;
  let playing = false;
  let speed = 1;
  let lastTime = 0;
  /** True while the tool itself sets the model (a sample shown): those changes are not the student's. */
  let applying = false;
  /** 3RRR forward: the cranks set the path's end while this is on. */
  let editingEnd = false;
  /** Freehand: null when not armed, else the points drawn so far (model units). */
  let freehand: Vec2[] | null = null;
  let freehandPointer: number | null = null;
  let scrubbing = false;
  let message = '';

  // ——— The bar ———
  const bar = document.createElement('div');
  bar.className = 'path-bar';
  bar.setAttribute('role', 'group');
  bar.setAttribute('aria-label', text.pathBar);
  bar.hidden = true;
  const shape = document.createElement('select');
  shape.className = 'path-shape';
  shape.setAttribute('aria-label', text.newPath);
  const back = button('', 'step-back', () => { step(-1); }, text.stepBack);
  back.innerHTML = icon(ICONS.back);
  const play = button('', 'play', () => { if (playing) pause(); else start(); }, text.play);
  const forward = button('', 'step-forward', () => { step(1); }, text.stepForward);
  forward.innerHTML = icon(ICONS.forward);
  const speedSelect = document.createElement('select');
  speedSelect.className = 'path-speed';
  speedSelect.setAttribute('aria-label', text.speed);
  for (const v of [0.25, 1, 4]) {
    const o = document.createElement('option');
    o.value = String(v);
    o.textContent = `${deps.format(v, v === 0.25 ? 2 : 0)}×`;
    speedSelect.append(o);
  }
  speedSelect.value = '1';
  speedSelect.addEventListener('change', () => {
    speed = Number(speedSelect.value) || 1;
  });
  const scrub = document.createElement('input');
  scrub.type = 'range';
  scrub.className = 'path-scrub';
  scrub.min = '0';
  scrub.max = String(SCRUB_STEPS);
  scrub.step = '1';
  scrub.value = '0';
  scrub.setAttribute('aria-label', text.scrubber);
  const plotsButton = button(text.plots, 'plots-toggle', () => { setPlotsOpen(!plots.open); });
  plotsButton.setAttribute('aria-pressed', 'false');
  const csvButton = button(text.exportCsvName, 'export-csv', exportCsv);
  const pngButton = button(text.exportPngName, 'export-png', () => { void exportPng(); });
  const svgButton = button(text.exportSvgName, 'export-svg', exportSvg);
  const fileInput = document.createElement('input');
  fileInput.type = 'file';
  fileInput.accept = '.csv,text/csv,text/plain';
  fileInput.hidden = true;
  fileInput.className = 'path-file';
  fileInput.setAttribute('aria-label', text.importCsvName);
  const importButton = button(text.importCsvName, 'import', () => { fileInput.click(); });
  const clearButton = button(text.clear, 'clear', () => { setSession(null); });
  // A text field, not type=number: that shows and reads the browser's decimal mark, not the page's (12.5 on a Spanish
  // page in an English browser); this one shows the page's and reads either (a Spanish phone keyboard types ',').
  const endPhi = document.createElement('input');
  endPhi.type = 'text';
  endPhi.inputMode = 'decimal';
  endPhi.autocomplete = 'off';
  endPhi.spellcheck = false;
  endPhi.className = 'path-end-phi';
  endPhi.setAttribute('aria-label', text.endPhiName);
  const endPhiLabel = document.createElement('label');
  endPhiLabel.className = 'path-end-phi-label';
  endPhiLabel.append(text.endPhi, ' ', endPhi);
  const setEnd = button(text.setEnd, 'set-end', () => { toggleEditingEnd(); });
  setEnd.setAttribute('aria-pressed', 'false');
  setEnd.title = text.setEndHint;
  const status = document.createElement('p');
  status.className = 'path-status';
  status.setAttribute('role', 'status');
  // Files and Clear sit in a menu, so the bar keeps to two rows on a phone and p1 keeps its room.
  const files = document.createElement('details');
  files.className = 'path-files';
  const filesSummary = document.createElement('summary');
  filesSummary.textContent = text.files;
  const filesMenu = document.createElement('div');
  filesMenu.className = 'path-files-menu';
  filesMenu.append(csvButton, pngButton, svgButton, importButton, fileInput, clearButton);
  files.append(filesSummary, filesMenu);
  // The menu opens towards the middle of the screen, so it never runs off the edge its button is near.
  files.addEventListener('toggle', () => {
    if (!files.open) return;
    const r = filesSummary.getBoundingClientRect();
    files.classList.toggle('path-files-end', r.left + r.width / 2 > window.innerWidth / 2);
  });
  filesMenu.addEventListener('click', (e) => {
    if ((e.target as HTMLElement).closest('button')) files.open = false;
  });
  const row1 = document.createElement('div');
  row1.className = 'path-row';
  row1.append(shape, back, play, forward, speedSelect, files);
  const row2 = document.createElement('div');
  row2.className = 'path-row';
  row2.append(scrub, plotsButton);
  // The end φ of a task path for a robot with an orientation; the end of a joint path set by moving the robot where
  // no joint panel holds its handles.
  if (spec.orientation) row2.append(endPhiLabel);
  if (!jointPanel) row2.append(setEnd);
  bar.append(row1, row2, status);
  const main = deps.labElement.querySelector('.lab-main');
  main?.prepend(bar);
  // The lab's notice is placed from p1's top edge (labLayout's placeNotice): the bar above p1 shifts that edge down.
  new ResizeObserver(() => {
    deps.labElement.style.setProperty('--path-bar-h', `${String(bar.offsetHeight)}px`);
  }).observe(bar);

  const plots = pathPlots(text, spec, deps.format, (v) => {
    pause();
    setS(v, true);
  });
  const side = deps.labElement.querySelector('.lab-side');
  side?.querySelector('.side-tabs')?.after(plots.element);
  if (side && !plots.element.isConnected) side.prepend(plots.element);

  // ——— Legend lines ———
  const legendList = deps.legend.querySelector('ul');
  const legendRow = (kind: 'path' | 'events', label: string): HTMLLIElement => {
    const li = document.createElement('li');
    li.dataset.legend = kind === 'path' ? 'path' : 'path-events';
    const span = document.createElement('span');
    span.textContent = label;
    li.append(legendSample(kind), span);
    li.hidden = true;
    legendList?.append(li);
    return li;
  };
  const legendRows = [legendRow('path', text.legendPath), legendRow('events', text.legendEvents)];

  // ——— Session and tracking ———
  const refreshShapes = (): void => {
    const options: [string, string][] = adapter.mode() === 'ik'
      ? [['segment', text.shapeSegment], ['circle', text.shapeCircle], ['freehand', text.shapeFreehand]]
      : [['joint', text.shapeJoint]];
    shape.replaceChildren(...[['', text.newPath] as [string, string], ...options].map(([value, label]) => {
      const o = document.createElement('option');
      o.value = value;
      o.textContent = label;
      return o;
    }));
    shape.value = '';
    endPhiLabel.hidden = !spec.orientation || adapter.mode() !== 'ik';
    setEnd.hidden = jointPanel !== null || adapter.mode() !== 'fk';
  };

  const valueOf = (x: Session | null): string | null => (x?.kind === 'def' ? pathQueryValue(x.def, undefined, lengths) : null);

  /**
   * A new path (or none): s goes back to 0, the tracked path is recomputed, the robot goes to its start (`andShow`),
   * and then the link value follows, so the page records path and posture as one step (undo).
   */
  function setSession(next: Session | null, andShow = false): void {
    pause();
    session = next;
    trackedKey = [];
    s = 0;
    if (!next) {
      freehand = null;
      if (editingEnd) toggleEditingEnd();
    }
    refresh();
    if (andShow) show();
    deps.setValue(valueOf(next));
  }

  /** A moved path point: tracked, shown and published in one frame (one undo step with the robot it moves). */
  const publishDef = (): void => {
    refresh();
    show();
    deps.setValue(valueOf(session));
  };
  const changeDef = (def: PathDefinition): void => {
    if (session?.kind !== 'def') return;
    session = { ...session, def };
    deps.schedule(publishDef);
  };

  const compute = (): void => {
    if (!session) {
      tracked = null;
      trackedKey = [];
      return;
    }
    // A drag of a path handle or of the design tracks a draft each frame; the exact path comes when the gesture ends.
    const count = deps.dragging() && !playing && !scrubbing ? DRAFT_SAMPLES : PATH_SAMPLES;
    const key = [session, count, ...adapter.key()];
    if (key.length === trackedKey.length && key.every((k, i) => k === trackedKey[i])) return;
    trackedKey = key;
    try {
      const start = performance.now();
      tracked = session.kind === 'def' ? adapter.track(session.def, count, session.phi0) : adapter.trackTable(session.table, session.tableKind, session.phi0);
      bar.dataset.trackMs = (performance.now() - start).toFixed(2);
    } catch (e) {
      tracked = null;
      message = e instanceof Error ? e.message : String(e);
    }
    plots.setPath(tracked, sessionMode(session));
  };

  /** Everything that follows the path: tracking, drawings, handles, plots, the bar. */
  function refresh(): void {
    compute();
    if (!tracked) plots.setPath(null, adapter.mode());
    robotPanel.invalidateCurves();
    jointPanel?.invalidateCurves();
    for (const h of handles) h.refresh();
    for (const li of legendRows) li.hidden = tracked === null;
    refreshBar();
  }

  /** The sample the scrubber's s stands for: the event's own when s is at an event, else the nearest sample. */
  const sampleAt = (at: number): PathSample | null => {
    if (!tracked) return null;
    const e = tracked.events.find((ev) => ev.s === at);
    if (e) return e.sample;
    const i = sampleIndexAt(tracked.samples, at);
    return i < 0 ? null : (tracked.samples[i] ?? null);
  };

  /** Sets the model to the sample at s, as a drag would. */
  function show(): void {
    const sample = sampleAt(s);
    if (!sample) return;
    applying = true;
    try {
      adapter.show(sample);
    } finally {
      applying = false;
    }
  }

  function setS(next: number, apply: boolean): void {
    s = Math.min(1, Math.max(0, next));
    if (apply) show();
    refreshBar();
  }

  const eventWords = (e: PathEvent): string => {
    const fk = session ? sessionMode(session) === 'fk' : false;
    if (e.kind === 'exit') return fk ? text.eventExitFk : text.eventExit;
    if (e.kind === 'entry') return fk ? text.eventEntryFk : text.eventEntry;
    if (e.kind === 'type1') return text.eventType1.replace('{chain}', String((e.chain ?? 0) + 1));
    return text.eventType2;
  };

  function refreshBar(): void {
    const has = tracked !== null;
    // Run on every frame of a playback: only what changed is written (each write is a mutation, equal or not).
    for (const el of [back, play, forward, scrub, csvButton, plotsButton]) if (el.disabled === has) el.disabled = !has;
    const playIcon = playing ? ICONS.pause : ICONS.play;
    if (play.dataset.icon !== playIcon) {
      play.dataset.icon = playIcon;
      play.innerHTML = icon(playIcon);
    }
    setAttr(play, 'aria-label', playing ? text.pause : text.play);
    const value = String(Math.round(s * SCRUB_STEPS));
    if (scrub.value !== value) scrub.value = value;
    const e = tracked ? eventNear(tracked.events, s, EVENT_WIDTH) : null;
    const sText = text.status.replace('{s}', deps.format(s, 3));
    setAttr(scrub, 'aria-valuetext', e ? `${sText}, ${eventWords(e)}` : sText);
    let line = message;
    if (!line) line = freehand ? text.freehandArmed : !session ? text.noPath : e ? `${sText} · ${eventWords(e)}` : sText;
    if (status.textContent !== line) status.textContent = line;
    setData(bar, 's', s.toFixed(4));
    setData(bar, 'event', e ? e.kind : '');
    setData(bar, 'events', tracked ? String(tracked.events.length) : '');
    setData(bar, 'samples', tracked ? String(tracked.samples.length) : '');
    if (spec.orientation && session?.kind === 'def' && session.def.mode === 'ik') {
      const phi = session.def.path.phi?.[1] ?? 0;
      const v = endPhiText(phi / DEG);
      if (document.activeElement !== endPhi && endPhi.value !== v) endPhi.value = v;
    }
    const phiOff = !(session?.kind === 'def' && session.def.mode === 'ik');
    if (endPhi.disabled !== phiOff) endPhi.disabled = phiOff;
    plots.setS(s);
  }

  // ——— Playback ———
  const tick = (): void => {
    if (!playing) return;
    const now = performance.now();
    const next = advanceS(s, now - lastTime, speed);
    lastTime = now;
    setS(next.s, true);
    if (next.done) pause();
    else deps.schedule(tick);
  };
  function start(): void {
    if (!tracked || playing) return;
    message = '';
    if (s >= 1) setS(0, true);
    playing = true;
    // The whole playback is one gesture (undo records it as one step; the URL is written when it stops).
    deps.onDrag(true);
    lastTime = performance.now();
    deps.schedule(tick);
    refreshBar();
  }
  function pause(): void {
    if (!playing) return;
    playing = false;
    deps.onDrag(false);
    refreshBar();
  }
  function step(direction: 1 | -1): void {
    pause();
    if (tracked) setS(stepS(s, direction, tracked.events), true);
  }
  scrub.addEventListener('input', () => {
    pause();
    if (!scrubbing) {
      scrubbing = true;
      deps.onDrag(true);
    }
    setS(Number(scrub.value) / SCRUB_STEPS, true);
  });
  scrub.addEventListener('change', () => {
    if (scrubbing) {
      scrubbing = false;
      deps.onDrag(false);
    }
  });

  // ——— New paths ———
  shape.addEventListener('change', () => {
    const kind = shape.value;
    shape.value = '';
    message = '';
    if (kind === 'segment' || kind === 'circle') {
      const at = adapter.gripper();
      const phi = adapter.phi();
      const def: PathDefinition = { mode: 'ik', path: spec.orientation ? { shape: newTaskShape(kind, at, adapter.size()), phi: [phi, phi] } : { shape: newTaskShape(kind, at, adapter.size()) } };
      setSession({ kind: 'def', def, phi0: phi });
    } else if (kind === 'freehand') {
      setSession(null);
      freehand = [];
      refreshBar();
    } else if (kind === 'joint') {
      setSession({ kind: 'def', def: newJointPath(adapter.theta(), spec.jointDelta), phi0: adapter.phi() });
    }
  });
  const setEndPhi = (v: number): void => {
    if (session?.kind !== 'def' || session.def.mode !== 'ik' || !Number.isFinite(v) || Math.abs(v) > 3600) return;
    const path = session.def.path;
    const phi0 = path.phi?.[0] ?? adapter.phi();
    changeDef({ mode: 'ik', path: { ...path, phi: [phi0, v * DEG] } });
  };
  endPhi.addEventListener('change', () => {
    const v = readEndPhi(endPhi.value);
    // Not a number (or empty): the field shows the path's end φ again, and nothing changes.
    if (v === null) endPhi.value = session?.kind === 'def' && session.def.mode === 'ik' ? endPhiText((session.def.path.phi?.[1] ?? 0) / DEG) : '';
    else setEndPhi(v);
  });
  // The arrow keys step by 5°, as the number field they replace did.
  endPhi.addEventListener('keydown', (e) => {
    if (e.key !== 'ArrowUp' && e.key !== 'ArrowDown') return;
    e.preventDefault();
    const now = session?.kind === 'def' && session.def.mode === 'ik' ? (session.def.path.phi?.[1] ?? 0) / DEG : 0;
    setEndPhi(Math.round(now / 5) * 5 + (e.key === 'ArrowUp' ? 5 : -5));
    endPhi.value = endPhiText(session?.kind === 'def' && session.def.mode === 'ik' ? (session.def.path.phi?.[1] ?? 0) / DEG : 0);
  });
  function toggleEditingEnd(): void {
    editingEnd = !editingEnd;
    setEnd.setAttribute('aria-pressed', String(editingEnd));
    if (editingEnd) {
      if (session?.kind !== 'def' || session.def.mode !== 'fk') {
        const theta = adapter.theta();
        setSession({ kind: 'def', def: { mode: 'fk', path: { from: theta, to: [...theta] } }, phi0: adapter.phi() });
      }
    } else if (session) {
      // The robot stands at the end it set: that is s = 1.
      s = 1;
      refresh();
    }
  }

  // Freehand: a press on p1's background while armed draws instead of panning (captured before the panel's own listener).
  const panelEl = robotPanel.element;
  panelEl.addEventListener('pointerdown', (e) => {
    if (!freehand || freehandPointer !== null) return;
    const target = e.target as HTMLElement;
    if (target.closest('button, .handle, .legend, select, input')) return;
    e.stopPropagation();
    e.preventDefault();
    panelEl.setPointerCapture(e.pointerId);
    freehandPointer = e.pointerId;
    freehand = [robotPanel.modelAt(e.clientX, e.clientY)];
    deps.schedule(() => { robotPanel.invalidateCurves(); });
  }, { capture: true });
  panelEl.addEventListener('pointermove', (e) => {
    if (e.pointerId !== freehandPointer || !freehand) return;
    e.stopPropagation();
    const q = robotPanel.modelAt(e.clientX, e.clientY);
    const last = freehand[freehand.length - 1];
    // A vertex every 2 px or more: a finger's jitter is not part of the path.
    if (last && Math.hypot(q.x - last.x, q.y - last.y) * robotPanel.transform.scale < 2) return;
    freehand.push(q);
    robotPanel.invalidateCurves();
  }, { capture: true });
  const endFreehand = (e: PointerEvent): void => {
    if (e.pointerId !== freehandPointer || !freehand) return;
    e.stopPropagation();
    freehandPointer = null;
    const points = [adapter.gripper(), ...freehand];
    freehand = null;
    if (points.length < 3) {
      refresh();
      return;
    }
    const phi = adapter.phi();
    const def: PathDefinition = { mode: 'ik', path: spec.orientation ? { shape: { kind: 'polyline', points }, phi: [phi, phi] } : { shape: { kind: 'polyline', points } } };
    setSession({ kind: 'def', def, phi0: phi });
  };
  panelEl.addEventListener('pointerup', endFreehand, { capture: true });
  panelEl.addEventListener('pointercancel', endFreehand, { capture: true });

  // ——— Handles ———
  const taskShape = (): PathDefinition | null => (session?.kind === 'def' && session.def.mode === 'ik' && adapter.mode() === 'ik' ? session.def : null);
  const jointDef = (): PathDefinition | null => (session?.kind === 'def' && session.def.mode === 'fk' && adapter.mode() === 'fk' ? session.def : null);
  const pointStep = (fine: boolean): number => (fine ? 0.002 : 0.02);
  /** A handle on a point of the path being defined (`get` null: no such point now), dragged or nudged by `step(fine)`. */
  const pointHandle = (name: string, label: string, get: () => Vec2 | null, set: (q: Vec2) => void, step: (fine: boolean) => number): HandleSpec => ({
    name,
    label: () => label,
    position: () => get() ?? NOWHERE,
    role: () => (get() ? 'drag' : 'inactive'),
    hint: () => text.hintPathHandle,
    drag: set,
    nudge: (dx, dy, fine) => {
      const p = get();
      if (p) set({ x: p.x + dx * step(fine), y: p.y + dy * step(fine) });
    },
    dragState: deps.onDrag,
  });
  const taskHandle = (name: string, label: string, role: 'from' | 'to' | 'centre'): HandleSpec => {
    const get = (): Vec2 | null => {
      const def = taskShape();
      if (def?.mode !== 'ik') return null;
      const sh = def.path.shape;
      if (sh.kind === 'segment') return role === 'from' ? sh.from : role === 'to' ? sh.to : null;
      if (sh.kind === 'circle') return role === 'from' ? sh.start : role === 'centre' ? sh.centre : null;
      return null;
    };
    const set = (q: Vec2): void => {
      const def = taskShape();
      if (def?.mode !== 'ik' || !Number.isFinite(q.x) || !Number.isFinite(q.y)) return;
      const sh = def.path.shape;
      let next = sh;
      if (sh.kind === 'segment') next = role === 'from' ? { ...sh, from: q } : { ...sh, to: q };
      else if (sh.kind === 'circle') {
        const circle = role === 'from' ? { ...sh, start: q } : { ...sh, centre: q };
        // A circle of radius 0 is no path: the handle stops short of the other one.
        if (circle.start.x === circle.centre.x && circle.start.y === circle.centre.y) return;
        next = circle;
      }
      changeDef({ mode: 'ik', path: { ...def.path, shape: next } });
    };
    return pointHandle(name, label, get, set, pointStep);
  };
  const jointHandle = (name: string, label: string, end: 'from' | 'to'): HandleSpec => {
    const get = (): Vec2 | null => {
      const def = jointDef();
      if (def?.mode !== 'fk') return null;
      const t = def.path[end];
      return { x: t[0] as number, y: t[1] as number };
    };
    const set = (q: Vec2): void => {
      const def = jointDef();
      if (def?.mode !== 'fk' || !Number.isFinite(q.x) || !Number.isFinite(q.y)) return;
      const clamp = (a: number): number => Math.max(-Math.PI, Math.min(Math.PI, a));
      const t = [...def.path[end]];
      t[0] = clamp(q.x);
      t[1] = clamp(q.y);
      changeDef({ mode: 'fk', path: { ...def.path, [end]: t } });
    };
    return pointHandle(name, label, get, set, (fine) => (fine ? 0.1 : 1) * DEG);
  };
  const handles: { refresh: () => void }[] = [
    new deps.Handle(robotPanel, taskHandle('path start', text.handleStart, 'from')),
    new deps.Handle(robotPanel, taskHandle('path end', text.handleEnd, 'to')),
    new deps.Handle(robotPanel, taskHandle('path centre', text.handleCentre, 'centre')),
  ];
  if (jointPanel) {
    handles.push(new deps.Handle(jointPanel, jointHandle('path start', text.handleStart, 'from')), new deps.Handle(jointPanel, jointHandle('path end', text.handleEnd, 'to')));
    jointPanel.onViewChanged(() => {
      for (const h of handles) h.refresh();
    });
  }
  robotPanel.onViewChanged(() => {
    for (const h of handles) h.refresh();
  });

  // ——— Files ———
  const fileName = (ext: string): string => `m-parola-${adapter.id}-path.${ext}`;
  function exportCsv(): void {
    if (!tracked) return;
    const csv = pathCsv(spec, tracked);
    if (!download(fileName('csv'), new Blob([csv], { type: 'text/csv' }))) showCopyDialog(text, text.copyTitle, { text: csv });
  }
  function exportSvg(): void {
    const svg = panelSvg(robotPanel);
    if (!download(fileName('svg'), new Blob([svg], { type: 'image/svg+xml' }))) showCopyDialog(text, text.copyTitle, { text: svg });
  }
  async function exportPng(): Promise<void> {
    // p1, and beside it p2 as the side column shows it: the five-bar's (θ1, θ2) plane, the 3RRR's complex φ plane and/or slice.
    const side = deps.labElement.querySelector('.lab-side');
    const p2 = [...deps.panels]
      .filter((p) => p !== robotPanel && p.element.isConnected && side?.contains(p.element) === true)
      .sort((a, b) => (a.element.compareDocumentPosition(b.element) & Node.DOCUMENT_POSITION_FOLLOWING ? -1 : 1));
    const { blob, dataUrl } = await panelsPng([[robotPanel], p2]);
    if (!blob || !download(fileName('png'), blob)) showCopyDialog(text, text.pngTitle, { image: dataUrl });
  }
  fileInput.addEventListener('change', () => {
    const file = fileInput.files?.[0];
    fileInput.value = '';
    if (!file) return;
    void file.text().then((content) => {
      importCsv(content);
    });
  });
  const modeName = (mode: 'fk' | 'ik'): string => (mode === 'fk' ? text.modeFk : text.modeIk);
  function importCsv(content: string): void {
    const result = parsePathCsv(content, spec);
    if (!result.ok) {
      message = text.csvRefused.replace('{notice}', deps.formatNotice(result.notice, spanish ? csvNoticeWords.es : csvNoticeWords.en));
      status.setAttribute('role', 'alert');
      refreshBar();
      return;
    }
    status.setAttribute('role', 'status');
    const table = result.table;
    const mode = adapter.mode();
    const tableKind: 'pose' | 'angles' = mode === 'ik' ? (table.poses ? 'pose' : 'angles') : table.angles ? 'angles' : 'pose';
    const wanted = tableKind === 'pose' ? 'ik' : 'fk';
    if (wanted !== mode && deps.fixedMode !== null) {
      // modes= fixes the page's mode: the file is not played in the other one behind the instructor's back.
      message = fillWords(text.otherModeFile, { mode: modeName(deps.fixedMode), other: modeName(wanted), kind: tableKind === 'pose' ? text.kindPose : text.kindAngles });
      status.setAttribute('role', 'alert');
      refreshBar();
      return;
    }
    if (wanted !== mode) {
      applying = true;
      adapter.setMode(wanted);
      applying = false;
      refreshShapes();
    }
    message = '';
    setSession({ kind: 'table', table, tableKind, phi0: adapter.phi() }, true);
    message = text.imported.replace('{rows}', String(table.s.length));
    refreshBar();
  }

  // ——— Drawing ———
  const p1Point: SamplePoint = (p) => (session && sessionMode(session) === 'ik' ? p.pose : p.reachable ? p.pose : null);
  const p2Point: SamplePoint = (p) => (session && sessionMode(session) === 'fk' ? { x: p.theta[0] as number, y: p.theta[1] as number } : p.reachable ? { x: p.theta[0] as number, y: p.theta[1] as number } : null);
  const drawP1 = (ctx: Sketch, t: ViewTransform): void => {
    if (freehand && freehand.length > 0) {
      ctx.beginPath();
      freehand.forEach((q, i) => {
        const v = t.toView(q);
        if (i === 0) ctx.moveTo(v.x, v.y);
        else ctx.lineTo(v.x, v.y);
      });
      ctx.strokeStyle = '#7b1fa2';
      ctx.lineWidth = 2.5;
      ctx.stroke();
    }
    if (!tracked) return;
    strokePath(ctx, t, tracked.samples, p1Point);
    drawEvents(ctx, t, tracked.events, p1Point);
    const def = taskShape();
    if (def?.mode === 'ik') {
      const sh = def.path.shape;
      pathPoints(ctx, t, sh.kind === 'segment' ? [sh.from, sh.to] : sh.kind === 'circle' ? [sh.start, sh.centre] : []);
    }
  };
  const drawP2 = (ctx: Sketch, t: ViewTransform): void => {
    if (!tracked) return;
    strokePath(ctx, t, tracked.samples, p2Point, Math.PI);
    drawEvents(ctx, t, tracked.events, p2Point);
    const def = jointDef();
    if (def?.mode === 'fk') pathPoints(ctx, t, [{ x: def.path.from[0] as number, y: def.path.from[1] as number }, { x: def.path.to[0] as number, y: def.path.to[1] as number }]);
  };

  function setBarOpen(open: boolean): void {
    bar.hidden = !open;
    deps.labElement.classList.toggle('path-open', open);
    // The page's Path button follows (aria-expanded), whoever opened or closed the bar: the button or a link.
    deps.labElement.dispatchEvent(new Event('pathbar', { bubbles: true }));
  }

  function setPlotsOpen(open: boolean): void {
    plots.setOpen(open);
    plotsButton.setAttribute('aria-pressed', String(open));
    deps.labElement.classList.toggle('path-plots-open', open);
  }

  refreshShapes();
  refreshBar();

  return {
    toggle: () => {
      setBarOpen(bar.hidden !== false);
      if (!bar.hidden) shape.focus();
      else if (plots.open) setPlotsOpen(false);
    },
    modelChanged: (change: LabChange) => {
      if (applying) return;
      if (change.mode) refreshShapes();
      if (session && sessionMode(session) !== adapter.mode()) {
        // A path of the other mode has nothing to drive here.
        setSession(null);
        return;
      }
      if (editingEnd && session?.kind === 'def' && session.def.mode === 'fk') {
        const theta = adapter.theta();
        const path = session.def.path;
        if (theta.some((v, i) => v !== path.to[i])) {
          session = { ...session, def: { mode: 'fk', path: { ...path, to: theta } } };
          deps.setValue(pathQueryValue(session.def, undefined, lengths));
        }
      }
      if (session && (change.geometry || change.mode || editingEnd)) deps.schedule(refresh);
    },
    dragEnded: () => {
      if (session && !playing) deps.schedule(refresh);
    },
    drawP1,
    drawP2,
    get at() {
      return session ? s : 0;
    },
    applyValue: (raw, at) => {
      const parsed = parsePathQuery(raw, spec);
      if (!parsed.ok) {
        deps.notify([deps.formatNotice(parsed.notice)]);
        // The page took the value at once (so undo starts from it): the path kept is the link's value again.
        deps.setValue(valueOf(session), true);
        return;
      }
      const def = parsed.value;
      if (def.mode !== adapter.mode() && deps.fixedMode !== null) {
        deps.notify([fillWords(text.otherModeLink, { mode: modeName(deps.fixedMode), other: modeName(def.mode) })]);
        deps.setValue(valueOf(session), true);
        return;
      }
      if (def.mode !== adapter.mode()) {
        applying = true;
        adapter.setMode(def.mode);
        applying = false;
        refreshShapes();
      }
      setBarOpen(true);
      setSession({ kind: 'def', def, phi0: adapter.phi() });
      // The scrubber where the link was made; the robot is not moved (the link's posture is that sample's).
      if (at !== undefined && at > 0) setS(at, false);
    },
    snapshot: (): Snapshot => ({ session, s }),
    restore: (state) => {
      const snap = state as Snapshot | null;
      pause();
      session = snap?.session ?? null;
      s = snap?.s ?? 0;
      trackedKey = [];
      refresh();
    },
  };
}
