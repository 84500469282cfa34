// The dexterity view a lab composes when first needed (issue 12): the 1/κ maps under p1 (and p2 where the robot has a joint panel), their colour scale, κ and the GCI for the readout, the velocity and force ellipses at the gripper, and the load with its actuator efforts.
//
// Lives in a lazy part with its own copy of every module it imports, so whatever is shared with the page (the frame
// scheduler, the Handle class, the options) comes in through DexterityDeps; what it knows of the robot comes through
// the robot's DexterityAdapter (issue 21: no robot is named here).
import { wrapAngle, type Vec2 } from '../../core';
import { fill } from '../../i18n/en';
import type { ViewTransform } from '../ViewTransform';
import type { Sketch } from '../vectorSketch';
import { ColourScale } from './colourScale';
import { DIAL_PX, drawArrow, drawDial, drawEllipse, drawGauge } from './gripperMarks';
import { MapClient, type MapTarget } from './mapClient';
import type { MapResult } from './mapJob';
import { RasterLayer } from './rasterLayer';
import type { DexterityDeps, DexterityView } from './types';
import type { DexterityOptions } from '../../model/dexterityQuery';
import { dexterityEn, type DexterityWords } from '../../i18n/en';
import { dexterityEs } from '../../i18n/es';

/** Longer side of a map in cells: exact when still, a draft during a drag that changes it. */
const FINE_SIZE = 256;
const DRAFT_SIZE = 64;
/**
 * Longer side while the map is hidden, when only the GCI is wanted: 64² is within 1 % of the 1024² index for the
 * tested designs (tests/view/dexterityMapJob.test.ts: at most 0.51 % apart), a sixteenth of the 256² map's work.
 */
const HIDDEN_SIZE = 64;
/**
 * During a drag that changes the map, at most one draft per target every this many ms, and none while the last is
 * still being computed: most drag frames leave the raster untouched (issue 12: the map may lag during a drag).
 */
export const DRAFT_INTERVAL_MS = 150;
/** A draft that arrived while the finger rests (no frame to join) is drawn after this long. */
const DRAFT_REST_MS = 250;
/** The velocity ellipse is where the gripper goes for joint steps ‖δθ‖ ≤ this (radians). */
export const VELOCITY_STEP = 0.25;
/** Drawn size of a force: one force unit is this many characteristic lengths ℓ. */
export const FORCE_DRAWN = 0.5;
/** Largest |M|/ℓ the dial takes (¾ turn of the dial each way). */
const MOMENT_MAX = 3;
const COLOUR = { velocity: '#d35400', force: '#00796b', load: '#263238' } as const;

/** What a request depends on, without its resolution. */
const keyOf = (r: object): string => JSON.stringify({ ...r, size: 0 });

export function createDexterityView(deps: DexterityDeps): DexterityView {
  const { robotPanel, jointPanel, robot } = deps;
  /** ℓ and the gripper (P, G…; null while the loop is open), read from the robot now. */
  const characteristicLength = (): number => robot.characteristicLength();
  const gripper = (): Vec2 | null => robot.gripper();
  const text = wordsFor(deps.language);
  const opt = deps.options;
  const layers: Record<MapTarget, RasterLayer | null> = { task: new RasterLayer(robotPanel), joint: jointPanel ? new RasterLayer(jointPanel) : null };
  const scale = new ColourScale(text, deps.format);
  robotPanel.element.append(scale.element);
  // Handles, tick labels and the notice stay clear of it (issue 20 §3, §5).
  robotPanel.addCover(scale.element);
  // The scales of the ellipses and the arrow, said in the legend (ℓ follows the design).
  const note = document.createElement('li');
  note.className = 'legend-note';
  note.dataset.legend = 'dex-scales';
  deps.legend.querySelector('ul')?.append(note);
  const refreshNote = (): void => {
    const o = opt();
    note.hidden = !(o.velocity || o.force || o.load);
    const t = fill(robot.legs === true ? text.dexScalesLegs : text.dexScales, { l: deps.format(characteristicLength(), 2) });
    if (note.textContent !== t) note.textContent = t;
  };
  const asked: Record<MapTarget, { key: string; size: number }> = { task: { key: '', size: 0 }, joint: { key: '', size: 0 } };
  let gci: number | null = null;

  /**
   * The maps that arrived and are not drawn yet. The worker's reply only keeps them: they are drawn in a frame, and
   * during a drag in the next frame the drag makes anyway (a draft adds a small bitmap to that frame, not a frame of its
   * own with its own layout and paint); if the finger rests, after DRAFT_REST_MS.
   */
  const arrived = new Map<MapTarget, MapResult | null>();
  let restTimer: ReturnType<typeof setTimeout> | null = null;
  const paintArrived = (): void => {
    if (restTimer !== null) {
      clearTimeout(restTimer);
      restTimer = null;
    }
    for (const target of ['task', 'joint'] as const) {
      if (!arrived.has(target)) continue;
      const result = arrived.get(target) ?? null;
      arrived.delete(target);
      if (target === 'task') {
        // For tests: the grid the GCI comes from (64 cells while the map is hidden, the map's own when shown).
        const cells = result ? `${String(result.grid.columns)}x${String(result.grid.rows)}` : '';
        if (robotPanel.element.dataset.gciCells !== cells) robotPanel.element.dataset.gciCells = cells;
        const next = result ? result.gci : null;
        if (next !== gci) {
          gci = next;
          scale.setGci(gci);
          // During a drag the lab refreshes its readout with every move; else it is asked for here.
          if (!deps.dragging()) deps.schedule(deps.refreshReadout);
        }
      }
      const layer = layers[target];
      // Hidden, only the GCI was wanted: the raster is cleared rather than left with an older design's map.
      if (!result || !opt().map) {
        layer?.clear();
        // Shown again later, it asks for its exact map (this one was not drawn).
        if (result) asked[target].size = Math.min(asked[target].size, HIDDEN_SIZE);
        continue;
      }
      if (!layer) continue;
      layer.show(result);
      // For tests and the benchmark: the resolution and cost of the map on screen.
      const panel = target === 'task' ? robotPanel : jointPanel;
      if (panel) {
        const data = panel.element.dataset;
        const cells = `${String(result.grid.columns)}x${String(result.grid.rows)}`;
        if (data.mapCells !== cells) data.mapCells = cells;
        if (data.mapWorker !== String(client.inWorker)) data.mapWorker = String(client.inWorker);
        if (!deps.dragging()) data.mapMs = result.ms.toFixed(2);
      }
    }
  };
  const hasArrived = (): boolean => arrived.size > 0;

  const client = new MapClient(robot.mapWorker, robot.mapKernels, (target: MapTarget, result: MapResult | null) => {
    arrived.set(target, result);
    // A draft was refused while this one was computed: ask for it now (outside a frame: no DOM is touched).
    if (owed) {
      owed = false;
      refreshMaps();
    }
    if (!deps.dragging()) {
      deps.schedule(paintArrived);
      return;
    }
    restTimer ??= setTimeout(() => {
      restTimer = null;
      deps.schedule(paintArrived);
    }, DRAFT_REST_MS);
  });

  /** When the last drafts were asked for (performance.now()), and the one timer that asks again. */
  let lastDraft = -Infinity;
  let retry: ReturnType<typeof setTimeout> | null = null;
  /** A draft was wanted while the last one was still being computed. */
  let owed = false;
  const retryLater = (ms: number): void => {
    if (retry !== null) return;
    // Outside a frame: asking the worker touches no DOM, so it needs no frame of its own.
    retry = setTimeout(() => {
      retry = null;
      refreshMaps();
    }, ms);
  };
  const cancelRetry = (): void => {
    if (retry === null) return;
    clearTimeout(retry);
    retry = null;
  };

  /**
   * Asks for the maps the state needs: the task map always (it gives the GCI; coarse while the map is hidden), drafts
   * only while dragging with the map shown, paced by DRAFT_INTERVAL_MS.
   */
  const refreshMaps = (): void => {
    const dragging = deps.dragging();
    const shown = opt().map;
    const now = performance.now();
    if (dragging) {
      // Nothing is drawn from a draft while the map is hidden (the GCI waits for the lift).
      if (!shown) return;
      // One draft at a time, asked again when the worker answers.
      if (client.busy('task') || client.busy('joint')) {
        owed = true;
        return;
      }
      // The map lags a little; it catches up even if the finger rests, and is exact at the lift.
      // The next move's frame usually asks in time; the timer serves when the finger rests.
      const wait = lastDraft + DRAFT_INTERVAL_MS - now;
      if (wait > 0) {
        retryLater(wait + DRAFT_REST_MS);
        return;
      }
      cancelRetry();
    }
    const size = dragging ? DRAFT_SIZE : shown ? FINE_SIZE : HIDDEN_SIZE;
    const wanted = robot.mapRequests(size);
    for (const target of ['task', 'joint'] as const) {
      const request = wanted[target];
      if (!request) continue;
      // p2's map only while it is shown (panels= may hide p2).
      if (target === 'joint' && (!shown || !jointPanel || jointPanel.element.hidden)) continue;
      const key = keyOf(request);
      const last = asked[target];
      if (key === last.key && size <= last.size) continue;
      if (dragging) lastDraft = now;
      asked[target] = { key, size };
      client.request(target, request);
    }
  };

  const refreshShown = (): void => {
    refreshNote();
    switches.refresh();
    layers.task?.setVisible(opt().map);
    layers.joint?.setVisible(opt().map);
    scale.setVisible(opt().map);
  };

  /** Everything that follows the options: layers, maps, handles, the moving layer, the readout. */
  const optionsChanged = (): void => {
    refreshShown();
    deps.schedule(refreshMaps);
    deps.schedule(refreshHandles);
    robotPanel.invalidateDynamic();
    deps.schedule(deps.refreshReadout);
  };
  const setOptions = (o: DexterityOptions): void => {
    deps.setOptions(o);
    optionsChanged();
  };
  const setLoad = (Fx: number, Fy: number, M: number): void => {
    setOptions({ ...opt(), Fx, Fy, M });
  };
  const switches = legendSwitches(deps, text, setOptions);
  // The scales' line under the switches.
  deps.legend.querySelector('ul')?.append(note);

  const ell = (): number => characteristicLength();
  const loadHandle = deps.addHandle({
    name: 'load F',
    position: () => {
      const p = gripper();
      if (!opt().load || !p) return { x: Number.NaN, y: Number.NaN };
      const k = FORCE_DRAWN * characteristicLength();
      return { x: p.x + k * opt().Fx, y: p.y + k * opt().Fy };
    },
    role: () => (opt().load && gripper() ? 'drag' : 'inactive'),
    hint: () => text.hintDragLoad,
    drag: (q) => {
      const p = gripper();
      if (!p) return;
      const k = FORCE_DRAWN * characteristicLength();
      setLoad(clampForce((q.x - p.x) / k), clampForce((q.y - p.y) / k), opt().M);
    },
    nudge: (dx, dy, fine) => {
      const step = fine ? 0.01 : 0.1;
      setLoad(clampForce(opt().Fx + dx * step), clampForce(opt().Fy + dy * step), opt().M);
    },
    dragState: deps.onDrag,
  });
  const momentHandles: { refresh: () => void }[] = [];
  if (deps.withMoment) {
    const dialAngle = (): number => Math.PI / 2 + (opt().M / ell()) * (Math.PI / 4);
    momentHandles.push(
      deps.addHandle({
        name: 'load M',
        position: () => {
          const p = gripper();
          if (!opt().load || !p) return { x: Number.NaN, y: Number.NaN };
          const r = DIAL_PX / robotPanel.transform.scale;
          const a = dialAngle();
          return { x: p.x + r * Math.cos(a), y: p.y + r * Math.sin(a) };
        },
        role: () => (opt().load && gripper() ? 'drag' : 'inactive'),
        hint: () => text.hintDragMoment,
        drag: (q) => {
          const p = gripper();
          if (!p || (q.x === p.x && q.y === p.y)) return;
          const turns = wrapAngle(Math.atan2(q.y - p.y, q.x - p.x) - Math.PI / 2) / (Math.PI / 4);
          setLoad(opt().Fx, opt().Fy, ell() * Math.max(-MOMENT_MAX, Math.min(MOMENT_MAX, turns)));
        },
        nudge: (dx, dy, fine) => {
          const m = opt().M + (dx + dy) * (fine ? 0.01 : 0.1) * ell();
          setLoad(opt().Fx, opt().Fy, Math.max(-MOMENT_MAX * ell(), Math.min(MOMENT_MAX * ell(), m)));
        },
        dragState: deps.onDrag,
      }),
    );
  }
  const refreshHandles = (): void => {
    loadHandle.refresh();
    for (const h of momentHandles) h.refresh();
  };
  robotPanel.onViewChanged(refreshHandles);

  const kappa = (): number | null => {
    try {
      return robot.kappa();
    } catch {
      return null;
    }
  };

  const efforts = (): readonly number[] | null => {
    if (!opt().load) return null;
    try {
      // A robot without a moment is handed M = 0 whatever the options hold (its link never sets one).
      return robot.efforts({ Fx: opt().Fx, Fy: opt().Fy, M: deps.withMoment ? opt().M : 0 });
    } catch {
      return null;
    }
  };

  const drawOverlay = (ctx: Sketch, t: ViewTransform, w: number, h: number): void => {
    if (!opt().velocity && !opt().force && !opt().load) return;
    const p = gripper();
    if (!p) return;
    const l = characteristicLength();
    const at = t.toView(p);
    const reach = 2 * Math.hypot(w, h);
    let e: ReturnType<typeof robot.ellipses>;
    try {
      e = robot.ellipses();
    } catch {
      return;
    }
    ctx.save();
    ctx.font = '600 12px system-ui, sans-serif';
    ctx.textBaseline = 'middle';
    ctx.textAlign = 'left';
    if (opt().velocity) {
      drawEllipse(ctx, at, e.velocity, VELOCITY_STEP * t.scale, reach, COLOUR.velocity, [], 'v');
      if (e.rotationGain !== null) drawGauge(ctx, at, e.rotationGain * VELOCITY_STEP, COLOUR.velocity);
    }
    if (opt().force) drawEllipse(ctx, at, e.force, l * l * FORCE_DRAWN * t.scale, reach, COLOUR.force, [6, 4], 'f');
    if (opt().load) {
      const k = FORCE_DRAWN * l * t.scale;
      drawArrow(ctx, at, { x: at.x + k * opt().Fx, y: at.y - k * opt().Fy }, COLOUR.load);
      if (deps.withMoment) drawDial(ctx, at, opt().M / l, COLOUR.load);
    }
    ctx.restore();
  };

  addStyles();
  refreshShown();
  refreshMaps();
  robotPanel.invalidateDynamic();
  deps.schedule(deps.refreshReadout);
  return {
    update: (design) => {
      // A posture change may change the map where it follows the posture (the 3RRR's φ in forward mode): the key comparison decides.
      if (design || robot.mapsFollowPosture) deps.schedule(refreshMaps);
      // A frame is coming for this change: the maps that arrived meanwhile are drawn in it.
      if (hasArrived()) deps.schedule(paintArrived);
      if (design) deps.schedule(refreshNote);
      deps.schedule(refreshHandles);
    },
    optionsChanged,
    drawOverlay,
    kappa,
    gci: () => gci,
    torque: (i) => efforts()?.[i] ?? null,
  };
}

/** A force component within what the link accepts. */
const clampForce = (v: number): number => Math.max(-100, Math.min(100, Math.round(v * 1000) / 1000));

const wordsFor = (language: string): DexterityWords => (language === 'es' ? dexterityEs : dexterityEn);

type SwitchKey = 'map' | 'velocity' | 'force' | 'load';
const SWITCHES: readonly [SwitchKey, keyof DexterityWords][] = [['map', 'dexMap'], ['velocity', 'dexVelocity'], ['force', 'dexForce'], ['load', 'dexLoad']];

/** The on/off switches in p1's legend (aria-pressed buttons; the open list lets pointers through, these take them). */
function legendSwitches(deps: DexterityDeps, text: DexterityWords, set: (o: DexterityOptions) => void): { refresh: () => void } {
  const row = document.createElement('li');
  row.className = 'legend-switches';
  const buttons = SWITCHES.map(([key, label]) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'legend-switch';
    b.dataset.switch = key;
    b.textContent = text[label];
    b.addEventListener('click', () => {
      const o = deps.options();
      set({ ...o, [key]: !o[key] });
    });
    row.append(b);
    return { key, b };
  });
  deps.legend.querySelector('ul')?.append(row);
  return {
    refresh: () => {
      const o = deps.options();
      for (const { key, b } of buttons) if (b.getAttribute('aria-pressed') !== String(o[key])) b.setAttribute('aria-pressed', String(o[key]));
    },
  };
}

/** The part's styles, added once with the part (so they stay out of the first load). */
function addStyles(): void {
  if (document.getElementById('dex-styles')) return;
  const style = document.createElement('style');
  style.id = 'dex-styles';
  style.textContent = STYLES;
  document.head.append(style);
}

const STYLES = `
.panel .dex-raster { position: absolute; inset: auto; left: 0; top: 0; display: block; transform-origin: 0 0; pointer-events: none; }
.panel .dex-raster[hidden], .dex-scale[hidden], .legend-note[hidden] { display: none; }
.dex-scale {
  position: absolute; right: 8px; top: 60px; display: flex; flex-direction: column; align-items: center; gap: 3px;
  padding: 4px 6px; border: 1px solid #767f92; border-radius: 6px; background: rgb(255 255 255 / 0.92); color: var(--ink);
  font-size: 12px; line-height: 1.1; pointer-events: none;
}
.dex-scale-title, .dex-scale-gci { font-weight: 600; white-space: pre; text-align: center; }
.dex-scale-gci-value { display: block; width: 4ch; height: 1.1em; margin: 0 auto; contain: strict; }
.dex-scale-body { display: flex; gap: 4px; height: 96px; }
.dex-scale-bar { position: relative; width: 12px; border: 1px solid #2a2f3a; }
.dex-scale-marker { position: absolute; left: -5px; right: -5px; bottom: 0; height: 0; border-top: 2px solid #fff; outline: 1px solid #2a2f3a; }
.dex-scale-ticks { display: flex; flex-direction: column; justify-content: space-between; }
.legend-switches { display: flex; flex-wrap: wrap; gap: 4px; padding: 4px 0 2px; pointer-events: auto; }
.legend-switch { min-height: 32px; padding: 0 8px; border: 1px solid #767f92; border-radius: 6px; background: #fff; color: var(--ink); font: inherit; cursor: pointer; }
.legend-switch[aria-pressed='true'] { background: #1f2a44; border-color: #1f2a44; color: #fff; }
@media (pointer: coarse) { .legend-switch { min-height: 36px; } }
.legend-note { max-width: 30em; color: #5a6275; }
`;
