// Five-bar panel p1: the robot in the XY plane, the blue workspace boundary, the red task-space singular curves (inverse mode), and its six handles (rows of the interaction table in FiveBarRobot.ts).
import type { Vec2 } from '../../../core';
import type { FiveBarModel } from '../model/FiveBarModel';
import type { DrawLayer } from '../../../view/CanvasPanel';
import type { HandleTableOptions } from '../../../view/handleTable';
import type { HandleDecl } from '../../../view/robot';
import {
  addLegend, baseGrounds, BROKEN_DASH, CanvasPanel, geometryHandles, grid, Handle, handleSpec, inputHandles, joints, NO_DASH, openEnds, palette,
  SINGULAR_DASH, strokeArcs, strokePolylines, strokeSegments,
} from '../../../view/robotKit';
import type { Bounds } from '../../../view/ViewTransform';
import type { Catalogue } from '../../../i18n/en';

const mid = (a: Vec2, b: Vec2): Vec2 => ({ x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 });
/** The base line A1A2 is dashed: it is the frame, not a bar. */
const BASE_DASH = [4, 4];

export type RobotPanelOptions = {
  geometryLocked: () => boolean;
  /** Its rows of the interaction table (FiveBarRobot.ts), and what they need to become handles. */
  handles: readonly HandleDecl<FiveBarModel>[];
  table: HandleTableOptions;
  /** Drawn over the robot in the moving layer (issue 12's ellipses and load). */
  overlay?: DrawLayer;
  /** Drawn over the curves (issue 13's path and its events: they change with the path, not with every frame). */
  pathLayer?: DrawLayer;
};

/** Where the P handle sits: the gripper, or the target / the gap's middle when the loop is open. */
export function gripper(model: FiveBarModel): Vec2 {
  const p = model.posture;
  if (p.P) return p.P;
  return model.state.mode === 'ik' ? model.state.target : mid(p.ends[0], p.ends[1]);
}

/** The model rectangle that holds the reachable workspace, the robot and every handle (the gripper target too, when outside). */
function fiveBarHome(model: FiveBarModel): Bounds {
  const g = model.state.geometry;
  const r1 = g.L1 + g.L2;
  const r2 = g.L3 + g.L4;
  const p = model.posture;
  const target = model.state.mode === 'ik' ? model.state.target : p.ends[0];
  const xs = [Math.max(-r1, g.b - r2), Math.min(r1, g.b + r2), 0, g.b, p.B1.x, p.B2.x, p.ends[0].x, p.ends[1].x, target.x];
  const ry = Math.min(r1, r2);
  const ys = [-ry, ry, 0, p.B1.y, p.B2.y, p.ends[0].y, p.ends[1].y, target.y];
  return { xMin: Math.min(...xs), xMax: Math.max(...xs), yMin: Math.min(...ys), yMax: Math.max(...ys) };
}

export function fiveBarRobotPanel(model: FiveBarModel, text: Catalogue, options: RobotPanelOptions): { panel: CanvasPanel; handles: Handle[]; legend: HTMLElement } {
  const handles: Handle[] = [];
  const panel = new CanvasPanel({
    className: 'panel-robot',
    label: text.robotPanel,
    zoomable: true,
    resetLabel: text.resetView,
    home: () => fiveBarHome(model),
    onViewChange: () => {
      for (const h of handles) h.refresh();
    },
    drawStatic: grid,
    drawCurves: (ctx, t, w, h) => {
      ctx.lineWidth = 2.5;
      ctx.strokeStyle = palette.workspace;
      ctx.setLineDash(NO_DASH);
      strokeArcs(ctx, t, model.workspace);
      if (model.state.mode === 'ik') {
        ctx.lineWidth = 2;
        ctx.strokeStyle = palette.singular;
        ctx.setLineDash(SINGULAR_DASH);
        strokePolylines(ctx, t, model.taskSingularCurves.map((c) => c.points));
        ctx.setLineDash(NO_DASH);
      }
      options.pathLayer?.(ctx, t, w, h);
    },
    drawDynamic: (ctx, t, w, h) => {
      const p = model.posture;
      const ik = model.state.mode === 'ik';
      const [end1, end2] = p.ends;
      const grip = gripper(model);
      // Grouped by style, each group one path: style changes and strokes are most of a phone's frame.
      ctx.lineCap = 'round';
      strokeSegments(ctx, t, [[p.A1, p.A2]], palette.axis, 2, BASE_DASH);
      strokeSegments(ctx, t, [[p.A1, p.B1], [p.A2, p.B2]], palette.bar, 6);
      if (p.closed) strokeSegments(ctx, t, [[p.B1, end1], [p.B2, end2]], palette.distal, 5);
      else {
        // An open loop is dotted; in inverse mode a chain that reaches P keeps the bar colour, the others (and every chain in forward mode) are red.
        const reaches = (chain: 0 | 1): boolean => ik && p.chainReaches[chain];
        const distal: [Vec2, Vec2][] = [[p.B1, end1], [p.B2, end2]];
        strokeSegments(ctx, t, distal.filter((_, i) => reaches(i as 0 | 1)), palette.distal, 5, BROKEN_DASH);
        strokeSegments(ctx, t, distal.filter((_, i) => !reaches(i as 0 | 1)), palette.broken, 5, BROKEN_DASH);
      }
      baseGrounds(ctx, t, [p.A1, p.A2]);
      // One path per style (the fewer moving elements, the cheaper the frame): pivots and elbows, then the handles.
      joints(ctx, t, [p.A1, p.A2, p.B1, p.B2], [4, 4, 4.5]);
      if (!p.closed) openEnds(ctx, t, [end1, end2]);
      inputHandles(ctx, t, [mid(p.A1, p.B1), mid(p.A2, p.B2), grip], [7, 7, 9]);
      if (!options.geometryLocked()) geometryHandles(ctx, t, [p.A2, p.B1, p.B2], [8, 7]);
      options.overlay?.(ctx, t, w, h);
    },
  });

  for (const row of options.handles) handles.push(new Handle(panel, handleSpec(row, model, options.table)));
  const legend = addLegend(panel, text, [
    { kind: 'workspace' },
    { kind: 'singular', only: 'ik' },
    { kind: 'input' },
    ...(options.geometryLocked() ? [] : [{ kind: 'geometry' } as const]),
    { kind: 'broken' },
  ]);
  return { panel, handles, legend };
}
