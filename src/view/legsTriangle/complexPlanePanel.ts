// Panel p2 (forward mode) of a legs-triangle robot (3RRR, 3-RPR): the complex plane of φ, Re φ over [−π, π] and Im φ, with the six roots as numbered coloured circles and the chosen one in a black square.
import { wrapAngle, type Vec2 } from '../../core';
import type { LegsTriangleModel, TrackedRoot } from '../../model/legsTriangleModel';
import type { LazyParts } from '../lazyParts';
import type { HandleTableOptions } from '../handleTable';
import type { HandleDecl, RobotModel } from '../robot';
import { CanvasPanel, Handle, handleSpec, loadPart, palette } from '../robotKit';
import { rootColour, rootName, type LegsTriangleText } from './rootStyle';
import type { Sketch } from '../vectorSketch';
import type { ViewTransform } from '../ViewTransform';

const PI = Math.PI;
/** Im φ shown over ±IM; roots beyond are pinned to the border with an arrow. */
export const IM_RANGE = PI / 2;
/** Re φ over [−π, π] and Im φ over ±IM_RANGE: the plot's box, and the room its tick labels take around it (CSS px). */
const BOX = { xMin: -PI, xMax: PI, yMin: -IM_RANGE, yMax: IM_RANGE };
const ROOM = { left: 44, right: 16, top: 4, bottom: 20 };
/** Text on the root discs (drawn by the root handles): black, except on the dark blue one. */
const NUMBER_INK = ['#000000', '#000000', '#000000', '#ffffff', '#000000', '#000000'] as const;

/** Where a root sits in the panel (model units = radians), and whether it was pinned to the border. */
export function rootPoint(root: TrackedRoot): Vec2 & { pinned: boolean } {
  const re = wrapAngle(root.phi.re);
  const im = Math.max(-IM_RANGE, Math.min(IM_RANGE, root.phi.im));
  return { x: re, y: im, pinned: im !== root.phi.im };
}

/** Discs closer than this (CSS px) would hide each other: they are fanned out sideways, each with a leader to its true place. */
const DISC_GAP_PX = 19;

type ShownRoot = Vec2 & { pinned: boolean; at: Vec2; moved: boolean };

/**
 * Where each root's disc is drawn (model units), by slot: at its point, except that roots nearer than a disc to each
 * other (a near-double complex pair, as in the default design) are spread side by side so all six stay visible.
 */
function shownRoots(roots: readonly TrackedRoot[], scale: number): ShownRoot[] {
  const shown = roots.map((r): ShownRoot => {
    const p = rootPoint(r);
    return { x: p.x, y: p.y, pinned: p.pinned, at: { x: p.x, y: p.y }, moved: false };
  });
  const gap = DISC_GAP_PX / scale;
  const near = (a: ShownRoot, b: ShownRoot): boolean => Math.abs(a.at.x - b.at.x) < gap && Math.abs(a.at.y - b.at.y) < gap;
  const grouped = shown.map(() => false);
  shown.forEach((_first, i) => {
    if (grouped[i]) return;
    // A chain of neighbours is one group (three roots each a little under a disc apart overlap as a whole).
    const group = [i];
    grouped[i] = true;
    for (let g = 0; g < group.length; g++) {
      const member = shown[group[g] ?? i];
      shown.forEach((q, j) => {
        if (!grouped[j] && member && near(member, q)) {
          grouped[j] = true;
          group.push(j);
        }
      });
    }
    // Side by side in the order of their true places (Re φ, then Im φ), so the discs read as the axis does and each
    // leader runs straight to its root; ties by slot.
    group.sort((a, b) => {
      const p = shown[a]?.at, q = shown[b]?.at;
      return p && q ? p.x - q.x || p.y - q.y || a - b : a - b;
    });
    if (group.length < 2) return;
    const cx = group.reduce((sum, j) => sum + (shown[j]?.at.x ?? 0), 0) / group.length;
    const cy = group.reduce((sum, j) => sum + (shown[j]?.at.y ?? 0), 0) / group.length;
    group.forEach((j, n) => {
      const q = shown[j];
      if (!q) return;
      q.x = cx + (n - (group.length - 1) / 2) * gap;
      q.y = cy;
      q.moved = true;
    });
  });
  return shown;
}

/** Marks drawn over the roots; `disc(slot)` is where that root's disc is drawn (view px, fanned out or not), null if none. */
export type RootOverlay = (ctx: Sketch, t: ViewTransform, disc: (slot: number) => Vec2 | null) => void;

/** While a drag runs, a root's spoken name is rebuilt at most this often (every change of its name costs accessibility work). */
const LABEL_INTERVAL_MS = 300;

export function complexPlanePanel<M extends LegsTriangleModel<unknown> & RobotModel>(
  model: M,
  text: LegsTriangleText,
  format: (v: number, digits: number) => string,
  dragging: () => boolean,
  /** The six root rows of the robot's interaction table (its <Robot>Robot.ts), by slot. */
  rows: readonly HandleDecl<M>[],
  table: HandleTableOptions,
): { panel: CanvasPanel; handles: Handle[]; setOverlay: (layer: RootOverlay | null) => void } {
  const handles: Handle[] = [];
  /** The plot's box, grid, axes and tick labels (a lazy part: the ticks adapt to the zoom, issue 20 §2), drawn once it has loaded. */
  let plot: LazyParts['ticks']['complexPlanePlot'] | null = null;
  /** Drawn over the roots when set (the slice part's before/after marks of the cusp loop). */
  let overlay: RootOverlay | null = null;
  // The shown places, recomputed when the roots or the zoom change (the six handles and the drawing share them).
  let shownCache: { roots: readonly TrackedRoot[] | null; scale: number; shown: ShownRoot[] } = { roots: null, scale: 0, shown: [] };
  const shown = (scale: number): ShownRoot[] => {
    const roots = model.roots;
    if (shownCache.roots !== roots || shownCache.scale !== scale) shownCache = { roots, scale, shown: shownRoots(roots, scale) };
    return shownCache.shown;
  };
  const names = ['', '', '', '', '', ''];
  /** The root handles' elements, which draw the discs (styles.css: .handle-root .root-disc). */
  const discs: HTMLElement[] = [];
  let chosenShown: number | null = null;
  const namedAt = [0, 0, 0, 0, 0, 0];
  const panel = new CanvasPanel({
    className: 'panel-complex',
    label: text.complexPanel,
    // Zooms and pans like p1: near-double roots (1e-4 apart at a singularity) can only be told apart zoomed in.
    zoomable: true,
    resetLabel: text.resetView,
    home: () => BOX,
    // The tick labels' room around the box (its buttons never cover them, issue 20 §2), for 14 px labels (a phone's are 12).
    room: () => ROOM,
    onViewChange: () => {
      for (const h of handles) h.refresh();
    },
    drawStatic: (ctx, t, w, h, buttons) => {
      ctx.fillStyle = palette.background;
      ctx.fillRect(0, 0, w, h);
      plot?.(ctx, t, w, h, buttons, BOX, { x: text.reAxis, y: text.imAxis });
    },
    drawDynamic: (ctx, t) => {
      const roots = model.roots;
      const chosen = model.chosenSlot;
      ctx.lineWidth = 1.5;
      const places = shown(t.scale);
      // Fanned out roots: a leader from each disc to a dot at the root's true place, all leaders one path and all dots
      // another (one element each to lay out per frame, not two per root).
      const fanned = roots.map((root) => places[root.slot]).filter((q): q is ShownRoot => q?.moved === true);
      if (fanned.length > 0) {
        ctx.strokeStyle = palette.bar;
        ctx.beginPath();
        for (const q of fanned) {
          const v = t.toView(q), at = t.toView(q.at);
          ctx.moveTo(v.x, v.y);
          ctx.lineTo(at.x, at.y);
        }
        ctx.stroke();
        ctx.fillStyle = palette.bar;
        ctx.beginPath();
        for (const q of fanned) {
          const at = t.toView(q.at);
          ctx.moveTo(at.x + 2, at.y);
          ctx.arc(at.x, at.y, 2, 0, 2 * PI);
        }
        ctx.fill();
      }
      for (const root of roots) {
        const q: ShownRoot = places[root.slot] ?? { ...rootPoint(root), at: rootPoint(root), moved: false };
        const v = t.toView(q);
        if (q.pinned) {
          // An arrow on the border: this root's Im φ is off the scale in that direction.
          const dir = root.phi.im > 0 ? -1 : 1;
          ctx.beginPath();
          ctx.moveTo(v.x - 6, v.y + dir * 10);
          ctx.lineTo(v.x + 6, v.y + dir * 10);
          ctx.lineTo(v.x, v.y + dir * 17);
          ctx.closePath();
          ctx.fillStyle = rootColour(root.slot);
          ctx.fill();
        }
      }
      // The discs, their numbers and the chosen root's square are the root handles themselves (HTML moved by a
      // transform, as the handles already were): six paths and six texts less to lay out and paint per frame (issue 9).
      // The path tool's PNG draws them from these elements (pathFiles.ts, drawRootDiscs).
      if (chosen !== chosenShown) {
        if (chosenShown !== null) delete discs[chosenShown]?.dataset.chosen;
        const disc = discs[chosen];
        if (disc) disc.dataset.chosen = '';
        chosenShown = chosen;
      }
      overlay?.(ctx, t, (slot) => {
        const root = roots[slot];
        return root ? t.toView(places[slot] ?? rootPoint(root)) : null;
      });
    },
  });
  rows.forEach((row, slot) => {
    const root = (): TrackedRoot | undefined => model.roots[slot];
    handles.push(
      new Handle(
        panel,
        handleSpec(row, model, table, {
          label: () => {
            const now = performance.now();
            if (dragging() && names[slot] !== '' && now - (namedAt[slot] ?? 0) < LABEL_INTERVAL_MS) return names[slot] ?? '';
            const r = root();
            const name = r ? rootName(text, r, format) : `root ${slot + 1}`;
            names[slot] = name;
            namedAt[slot] = now;
            return name;
          },
          // Fanned out from its neighbours where they would hide each other.
          position: () => {
            const r = root();
            return r ? (shown(panel.transform.scale)[r.slot] ?? rootPoint(r)) : { x: Number.NaN, y: Number.NaN };
          },
        }),
      ),
    );
    const element = (handles[slot] as Handle).element;
    const disc = document.createElement('span');
    disc.className = 'root-disc';
    disc.setAttribute('aria-hidden', 'true');
    disc.textContent = String(slot + 1);
    disc.style.setProperty('--disc', rootColour(slot));
    disc.style.color = NUMBER_INK[slot] ?? '#000000';
    element.append(disc);
    discs.push(element);
  });
  void loadPart('ticks').then(
    (part) => {
      plot = part.complexPlanePlot;
      panel.invalidateStatic();
    },
    () => {
      // Offline before a first visit cached it: the roots show on a bare plane.
    },
  );
  const setOverlay = (layer: RootOverlay | null): void => {
    overlay = layer;
    panel.invalidateDynamic();
  };
  return { panel, handles, setOverlay };
}
