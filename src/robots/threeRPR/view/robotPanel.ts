// 3-RPR panel p1: the robot with prismatic legs (a sleeve at the base joint and a rod sliding out of it to the platform), each leg's stroke, the blue constant-orientation workspace at the current φ, and its handles (rows of the interaction table in ThreeRPRRobot.ts).
import type { Arc, Vec2 } from '../../../core';
import type { DrawLayer } from '../../../view/CanvasPanel';
import type { HandleTableOptions } from '../../../view/handleTable';
import type { HandleDecl } from '../../../view/robot';
import {
  addLegend, baseGrounds, BROKEN_DASH, CanvasPanel, geometryHandles, grid, Handle, handleSpec, inputHandles, joints, NO_DASH, openEnds, palette, strokeArcs, strokeSegments, loadPart,
} from '../../../view/robotKit';
import type { Bounds, ViewTransform } from '../../../view/ViewTransform';
import type { Sketch } from '../../../view/vectorSketch';
import type { ThreeRPRModel } from '../model/ThreeRPRModel';
import type { ThreeRPRText } from './words';
import { taskCurvesLayer, type TaskCurvesLayer } from '../../../view/legsTriangle/taskCurvesLayer';
import { drawPlatform, jointLabelStyle, labelAway } from '../../../view/legsTriangle/platformDrawing';

export type RobotPanelOptions = {
  geometryLocked: () => boolean;
  /** Its rows of the interaction table (ThreeRPRRobot.ts), and what they need to become handles. */
  handles: readonly HandleDecl<ThreeRPRModel>[];
  table: HandleTableOptions;
  /** Drawn over the robot in the moving layer (dexterity's ellipses, gauge and load). */
  overlay?: DrawLayer;
  /** Drawn over the curves (the path tool's layer). */
  pathLayer?: DrawLayer;
};

/** Points bounding an arc: its ends and the circle's extreme points that lie on it. */
function arcExtremes(arc: Arc, out: Vec2[]): void {
  const { center: c, radius: r } = arc;
  out.push({ x: c.x + r * Math.cos(arc.start), y: c.y + r * Math.sin(arc.start) });
  out.push({ x: c.x + r * Math.cos(arc.end), y: c.y + r * Math.sin(arc.end) });
  for (let k = Math.ceil(arc.start / (Math.PI / 2)); k * (Math.PI / 2) <= arc.end; k++) {
    out.push({ x: c.x + r * Math.cos((k * Math.PI) / 2), y: c.y + r * Math.sin((k * Math.PI) / 2) });
  }
}

/** The model rectangle holding the robot, every handle and the workspace of B1 at the current φ. */
function home(model: ThreeRPRModel): Bounds {
  const p = model.posture;
  const pts: Vec2[] = [p.A1, p.A2, p.A3, p.B1, p.B2, p.B3, ...p.ends];
  for (const arc of model.workspace) arcExtremes(arc, pts);
  const xs = pts.map((q) => q.x);
  const ys = pts.map((q) => q.y);
  const g = model.state.geometry;
  const pad = 0.15 * Math.max(g.d1, g.d2, g.d3);
  return { xMin: Math.min(...xs) - pad, xMax: Math.max(...xs) + pad, yMin: Math.min(...ys) - pad, yMax: Math.max(...ys) + pad };
}

/** The constant length of each leg's sleeve: the fully retracted leg, at least a sixth of the longest stroke so it shows. */
export const sleeveLength = (rmin: number, rmax: number): number => Math.max(rmin, rmax / 6);

/** Where a leg from `a` of length `length` towards `end` is at `at` from `a`. */
export const along = (a: Vec2, end: Vec2, length: number, at: number): Vec2 => {
  const k = length > 0 ? at / length : 0;
  return { x: a.x + (end.x - a.x) * k, y: a.y + (end.y - a.y) * k };
};

/** The platform's centroid, where the rotation handle sits. */
export const centroid = (a: Vec2, b: Vec2, c: Vec2): Vec2 => ({ x: (a.x + b.x + c.x) / 3, y: (a.y + b.y + c.y) / 3 });

/** A label a little outside the robot, away from `centre` (16 px: clear of the sleeves' width). */
const label = (ctx: Sketch, t: ViewTransform, p: Vec2, centre: Vec2, text: string): void => {
  labelAway(ctx, t, p, centre, text, 16);
};

export function threeRPRRobotPanel(model: ThreeRPRModel, text: ThreeRPRText, options: RobotPanelOptions): { panel: CanvasPanel; handles: Handle[]; legend: HTMLElement; taskCurves: TaskCurvesLayer } {
  const handles: Handle[] = [];
  let taskCurves: TaskCurvesLayer | null = null;
  const panel = new CanvasPanel({
    className: 'panel-robot',
    label: text.robotPanel,
    zoomable: true,
    resetLabel: text.resetView,
    home: () => home(model),
    onViewChange: () => {
      for (const h of handles) h.refresh();
    },
    drawStatic: grid,
    // The base triangle A1A2A3 and its labels only move with the design: the curves layer.
    drawCurves: (ctx, t, w, h) => {
      taskCurves?.draw(ctx, t);
      const p = model.posture;
      strokeSegments(ctx, t, [[p.A1, p.A2], [p.A2, p.A3], [p.A3, p.A1]], palette.axis, 2, [4, 4]);
      ctx.setLineDash(NO_DASH);
      const centre = centroid(p.A1, p.A2, p.A3);
      jointLabelStyle(ctx);
      label(ctx, t, p.A1, centre, 'A1');
      label(ctx, t, p.A2, centre, 'A2');
      label(ctx, t, p.A3, centre, 'A3');
      options.pathLayer?.(ctx, t, w, h);
    },
    // The workspace depends on φ, which changes on nearly every frame, so it is drawn with the robot.
    drawDynamic: (ctx, t, w, h) => {
      const p = model.posture;
      const g = model.state.geometry;
      const ik = model.state.mode === 'ik';
      ctx.lineWidth = 2.5;
      ctx.strokeStyle = palette.workspace;
      ctx.setLineDash(NO_DASH);
      strokeArcs(ctx, t, model.workspace);

      const bases = [p.A1, p.A2, p.A3] as const;
      const sleeve = sleeveLength(g.rmin, g.rmax);
      // Grouped by style, each group one path: the stroke's reach (to rmax, dotted), the rods, the sleeves, the ends.
      const reach: [Vec2, Vec2][] = [];
      const ticks: [Vec2, Vec2][] = [];
      const rods: [Vec2, Vec2][] = [];
      const broken: [Vec2, Vec2][] = [];
      const sleeves: [Vec2, Vec2][] = [];
      for (let i = 0; i < 3; i++) {
        const a = bases[i] as Vec2;
        const end = p.ends[i] as Vec2;
        const rho = p.rho[i] as number;
        const far = along(a, end, rho, g.rmax);
        reach.push([end, far]);
        // A short cross-bar at each end of the stroke, 6 px either side of the leg's line.
        const v = t.toView(a), e = t.toView(far);
        const n = Math.hypot(e.x - v.x, e.y - v.y) || 1;
        const nx = (-(e.y - v.y) / n) * 6, ny = ((e.x - v.x) / n) * 6;
        for (const at of [g.rmin, g.rmax]) {
          const q = t.toView(along(a, end, rho, at));
          ticks.push([t.toModel({ x: q.x - nx, y: q.y - ny }), t.toModel({ x: q.x + nx, y: q.y + ny })]);
        }
        (p.legReaches[i] ? rods : broken).push([a, end]);
        sleeves.push([a, along(a, end, rho, Math.min(sleeve, rho))]);
      }
      ctx.lineCap = 'butt';
      strokeSegments(ctx, t, reach, palette.axis, 1.5, [2, 4]);
      strokeSegments(ctx, t, ticks, palette.muted, 2);
      ctx.lineCap = 'round';
      strokeSegments(ctx, t, rods, palette.distal, 3.5);
      strokeSegments(ctx, t, broken, palette.broken, 3.5, BROKEN_DASH);
      ctx.lineCap = 'butt';
      strokeSegments(ctx, t, sleeves, palette.bar, 10);
      ctx.lineCap = 'round';
      drawPlatform(ctx, t, p.B1, p.B2, p.B3, p.closed || ik);
      baseGrounds(ctx, t, bases);
      openEnds(ctx, t, p.ends.filter((_, i) => !p.legReaches[i]));
      joints(ctx, t, [...bases, p.B1, p.B2, p.B3], [4, 4, 4, 4.5]);

      const legs = [0, 1, 2].map((i) => along(bases[i] as Vec2, p.ends[i] as Vec2, 1, 0.5));
      if (ik) inputHandles(ctx, t, [p.B1, centroid(p.B1, p.B2, p.B3)], [9, 7]);
      else inputHandles(ctx, t, legs, 7);
      if (!options.geometryLocked()) geometryHandles(ctx, t, [p.A2, p.A3, p.B2, p.B3], [8, 8, 7, 7]);

      jointLabelStyle(ctx);
      const c = centroid(p.B1, p.B2, p.B3);
      label(ctx, t, p.B1, c, 'B1');
      label(ctx, t, p.B2, c, 'B2');
      label(ctx, t, p.B3, c, 'B3');
      options.overlay?.(ctx, t, w, h);
    },
  });

  for (const row of options.handles) handles.push(new Handle(panel, handleSpec(row, model, options.table)));
  const curves = taskCurvesLayer(model, panel, () => loadPart('threeRPRTaskCurves'));
  taskCurves = curves;
  const showCurves = { pressed: () => curves.shownInForward, set: curves.setShownInForward };
  const legend = addLegend(panel, text, [
    { kind: 'input', label: text.legendLeg, sample: legSample },
    { kind: 'input', label: text.legendStroke, sample: strokeSample },
    { kind: 'workspace' },
    { kind: 'singular', only: 'ik' },
    { kind: 'singular', only: 'fk', label: text.legendTaskCurvesShow, toggle: showCurves },
    { kind: 'input' },
    ...(options.geometryLocked() ? [] : [{ kind: 'geometry' } as const]),
    { kind: 'broken' },
  ]);
  return { panel, handles, legend, taskCurves: curves };
}

const SVG = 'http://www.w3.org/2000/svg';

/** A 28×14 legend sample of SVG lines `[x1, y1, x2, y2, colour, width, dash]`, drawn as p1 draws them. */
function sampleOf(lines: readonly [number, number, number, number, string, number, string][]): SVGElement {
  const box = document.createElementNS(SVG, 'svg');
  for (const [k, v] of Object.entries({ width: '28', height: '14', viewBox: '0 0 28 14', 'aria-hidden': 'true', focusable: 'false' })) box.setAttribute(k, v);
  for (const [x1, y1, x2, y2, stroke, width, dash] of lines) {
    const line = document.createElementNS(SVG, 'line');
    for (const [k, v] of Object.entries({ x1, y1, x2, y2, stroke, 'stroke-width': width, 'stroke-dasharray': dash || 'none' })) line.setAttribute(k, String(v));
    box.append(line);
  }
  return box;
}

/** The leg: the wide sleeve at the base and the rod out of it. */
const legSample = (): SVGElement => sampleOf([[2, 7, 26, 7, palette.distal, 3.5, ''], [2, 7, 12, 7, palette.bar, 8, '']]);
/** The stroke: the dotted reach and the ticks at its ends. */
const strokeSample = (): SVGElement => sampleOf([[4, 7, 24, 7, palette.axis, 1.5, '2 4'], [4, 2, 4, 12, palette.muted, 2, ''], [24, 2, 24, 12, palette.muted, 2, '']]);

