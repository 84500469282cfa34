// 3RRR panel p1: the robot in the XY plane, the blue constant-orientation workspace at the current φ, the singularity aid, and its eleven handles (rows of the interaction table in ThreeRRRRobot.ts).
import type { Arc, Vec2 } from '../../../core';
import type { ThreeRRRModel } from '../model/ThreeRRRModel';
import type { CanvasPanel } from '../../../view/CanvasPanel';
import type { Handle } from '../../../view/Handle';
import type { RobotCanvasOptions } from '../../../view/robotCanvas';
import {
  addLegend, AID_DASH, baseGrounds, BROKEN_DASH, geometryHandles, inputHandles, joints, NO_DASH, openEnds, palette, robotCanvas, strokeArcs,
  strokeSegments, loadPart,
} from '../../../view/robotKit';
import type { Bounds, ViewTransform } from '../../../view/ViewTransform';
import type { Sketch } from '../../../view/vectorSketch';
import type { ThreeRRRText } from './words';
import { taskCurvesLayer, type TaskCurvesLayer } from '../../../view/legsTriangle/taskCurvesLayer';
import { drawPlatform, jointLabelStyle, labelAway } from '../../../view/legsTriangle/platformDrawing';

const mid = (a: Vec2, b: Vec2): Vec2 => ({ x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 });


/** Points bounding an arc: its ends and the circle's extreme points that lie on it. */
function arcExtremes(arc: Arc, out: Vec2[]): void {
  const { center: c, radius: r } = arc;
  out.push({ x: c.x + r * Math.cos(arc.start), y: c.y + r * Math.sin(arc.start) });
  out.push({ x: c.x + r * Math.cos(arc.end), y: c.y + r * Math.sin(arc.end) });
  for (let k = Math.ceil(arc.start / (Math.PI / 2)); k * (Math.PI / 2) <= arc.end; k++) {
    out.push({ x: c.x + r * Math.cos((k * Math.PI) / 2), y: c.y + r * Math.sin((k * Math.PI) / 2) });
  }
}

/** The model rectangle holding the robot, every handle and its workspace at the current φ. */
function home(model: ThreeRRRModel): Bounds {
  const p = model.posture;
  // Every handle: the pose's G may sit outside the workspace in inverse mode (the robot drawn broken).
  const pts: Vec2[] = [p.P, p.Q, p.R, p.D, p.E, p.F, p.A, p.B, p.C, p.G, ...p.ends];
  for (const arc of model.workspace) arcExtremes(arc, pts);
  const xs = pts.map((q) => q.x);
  const ys = pts.map((q) => q.y);
  const pad = 0.15 * Math.max(model.state.geometry.a1, model.state.geometry.a2, model.state.geometry.a3);
  return { xMin: Math.min(...xs) - pad, xMax: Math.max(...xs) + pad, yMin: Math.min(...ys) - pad, yMax: Math.max(...ys) + pad };
}

/** A label a little outside the robot, away from `centre` (15 px). */
const label = (ctx: Sketch, t: ViewTransform, p: Vec2, centre: Vec2, text: string): void => {
  labelAway(ctx, t, p, centre, text, 15);
};

export function threeRRRRobotPanel(
  model: ThreeRRRModel,
  text: ThreeRRRText,
  options: RobotCanvasOptions<ThreeRRRModel>,
): { panel: CanvasPanel; handles: Handle[]; legend: HTMLElement; taskCurves: TaskCurvesLayer } {
  let taskCurves: TaskCurvesLayer | null = null;
  const { panel, handles } = robotCanvas(model, text, options, {
    home: () => home(model),
    // The base (triangle PQR and its labels) only moves with the design: the curves layer.
    drawCurves: (ctx, t, w, h) => {
      taskCurves?.draw(ctx, t);
      const p = model.posture;
      strokeSegments(ctx, t, [[p.P, p.Q], [p.Q, p.R], [p.R, p.P]], palette.axis, 2, [4, 4]);
      ctx.setLineDash(NO_DASH);
      const centre = { x: (p.P.x + p.Q.x + p.R.x) / 3, y: (p.P.y + p.Q.y + p.R.y) / 3 };
      jointLabelStyle(ctx);
      label(ctx, t, p.P, centre, 'P');
      label(ctx, t, p.Q, centre, 'Q');
      label(ctx, t, p.R, centre, 'R');
      options.pathLayer(ctx, t, w, h);
    },
    // The workspace depends on φ, which changes on nearly every frame, so it is drawn with the robot (cleared by dirty rect).
    drawDynamic: (ctx, t, w, h) => {
      const p = model.posture;
      const ik = model.state.mode === 'ik';
      const arcs = model.workspace;
      ctx.lineWidth = 2.5;
      ctx.strokeStyle = palette.workspace;
      ctx.setLineDash(NO_DASH);
      strokeArcs(ctx, t, arcs);

      const aid = model.singularityAid;
      if (aid) drawAid(ctx, t, aid.lines, aid.point, w, h);

      const elbows = [p.D, p.E, p.F] as const;
      const bases = [p.P, p.Q, p.R] as const;
      // Grouped by style, each group one path: style changes and strokes are most of a phone's frame.
      ctx.lineCap = 'round';
      strokeSegments(ctx, t, [[p.P, p.D], [p.Q, p.E], [p.R, p.F]], palette.bar, 6);
      const reaching: [Vec2, Vec2][] = [];
      const broken: [Vec2, Vec2][] = [];
      for (let i = 0; i < 3; i++) (p.chainReaches[i] ? reaching : broken).push([elbows[i] as Vec2, p.ends[i] as Vec2]);
      strokeSegments(ctx, t, reaching, palette.distal, 5);
      strokeSegments(ctx, t, broken, palette.broken, 5, BROKEN_DASH);
      drawPlatform(ctx, t, p.A, p.B, p.C, p.closed || ik);
      baseGrounds(ctx, t, bases);
      openEnds(ctx, t, p.ends.filter((_, i) => !p.chainReaches[i]));
      // Every joint of one style in one path (the fewer moving elements, the cheaper the frame): pivots, elbows, A B C, G.
      if (ik) joints(ctx, t, [...bases, ...elbows, p.A, p.B, p.C], [4, 4, 4, 4.5, 4.5, 4.5, 4]);
      else joints(ctx, t, [...bases, ...elbows, p.A, p.B, p.C, p.G], [4, 4, 4, 4.5, 4.5, 4.5, 4, 4, 4, 3]);

      const cranks = [mid(p.P, p.D), mid(p.Q, p.E), mid(p.R, p.F)];
      if (ik) inputHandles(ctx, t, [...cranks, p.G, p.B], [7, 7, 7, 9, 7]);
      else inputHandles(ctx, t, cranks, 7);
      if (!options.geometryLocked()) geometryHandles(ctx, t, [p.Q, p.R, p.D, p.E, p.F, p.A], [8, 8, 7]);

      jointLabelStyle(ctx);
      label(ctx, t, p.D, p.G, 'D');
      label(ctx, t, p.E, p.G, 'E');
      label(ctx, t, p.F, p.G, 'F');
      label(ctx, t, p.A, p.G, 'A');
      label(ctx, t, p.B, p.G, 'B');
      label(ctx, t, p.C, p.G, 'C');
      options.overlay(ctx, t, w, h);
    },
  });
  const curves = taskCurvesLayer(model, panel, () => loadPart('taskCurves'));
  taskCurves = curves;
  const showCurves = { pressed: () => curves.shownInForward, set: curves.setShownInForward };
  const legend = addLegend(panel, text, [
    { kind: 'workspace' },
    { kind: 'singular', only: 'ik' },
    { kind: 'singular', only: 'fk', label: text.legendTaskCurvesShow, toggle: showCurves },
    { kind: 'input' }, ...(options.geometryLocked() ? [] : [{ kind: 'geometry' } as const]), { kind: 'broken' }, { kind: 'aid' }]);
  return { panel, handles, legend, taskCurves: curves };
}

/** Lines DA, EB, FC extended across the panel, and a ring where they (nearly) meet. */
function drawAid(ctx: Sketch, t: ViewTransform, lines: readonly (readonly [Vec2, Vec2])[], point: Vec2 | null, w: number, h: number): void {
  const reach = 2 * Math.hypot(w, h);
  ctx.save();
  ctx.strokeStyle = palette.singularAid;
  ctx.lineWidth = 1.5;
  ctx.setLineDash(AID_DASH);
  ctx.beginPath();
  for (const [from, to] of lines) {
    const a = t.toView(from);
    const b = t.toView(to);
    const n = Math.hypot(b.x - a.x, b.y - a.y);
    if (n === 0) continue;
    const ux = (b.x - a.x) / n;
    const uy = (b.y - a.y) / n;
    ctx.moveTo(a.x - ux * reach, a.y - uy * reach);
    ctx.lineTo(a.x + ux * reach, a.y + uy * reach);
  }
  ctx.stroke();
  if (point) {
    const v = t.toView(point);
    ctx.setLineDash(NO_DASH);
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.arc(v.x, v.y, 7, 0, 2 * Math.PI);
    ctx.moveTo(v.x - 11, v.y);
    ctx.lineTo(v.x + 11, v.y);
    ctx.moveTo(v.x, v.y - 11);
    ctx.lineTo(v.x, v.y + 11);
    ctx.stroke();
  }
  ctx.restore();
}
