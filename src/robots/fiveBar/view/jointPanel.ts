// Five-bar panel p2: the (θ1, θ2) square [−π, π]² with the red joint-space singular curves and the yellow point of the current angles.
import { wrapAngle, type Vec2 } from '../../../core';
import type { FiveBarModel } from '../model/FiveBarModel';
import type { DrawLayer } from '../../../view/CanvasPanel';
import type { HandleTableOptions } from '../../../view/handleTable';
import type { HandleDecl } from '../../../view/robot';
import { axisFont, CanvasPanel, Handle, handleSpec, inputHandles, palette, SINGULAR_DASH, strokePolylines } from '../../../view/robotKit';
import type { Catalogue } from '../../../i18n/en';

const PI = Math.PI;
const DEG = PI / 180;
const clampAngle = (a: number): number => Math.max(-PI, Math.min(PI, a));

/**
 * In inverse mode outside the workspace there are no angles to show: the chains keep their last ones (p1 draws them
 * broken), and a point at those would claim a solution. No point then, and the handle leaves the panel.
 */
export const jointSolved = (model: FiveBarModel): boolean => model.state.mode === 'fk' || model.posture.closed;

/** The current angles as a point of the square [−π, π]². */
export function jointPoint(model: FiveBarModel): Vec2 {
  const [t1, t2] = model.posture.theta;
  return { x: wrapAngle(t1), y: wrapAngle(t2) };
}

export function fiveBarJointPanel(
  model: FiveBarModel,
  text: Catalogue,
  onDrag: (active: boolean) => void,
  pathLayer: DrawLayer | undefined,
  rows: readonly HandleDecl<FiveBarModel>[],
  table: HandleTableOptions,
): { panel: CanvasPanel; handles: Handle[] } {
  const handles: Handle[] = [];
  const setFromPointer = (q: Vec2): void => {
    if (model.state.mode === 'fk') model.setTheta(clampAngle(q.x), clampAngle(q.y));
  };
  const panel = new CanvasPanel({
    className: 'panel-joint',
    label: text.jointPanel,
    zoomable: false,
    home: () => ({ xMin: -PI * 1.34, xMax: PI * 1.06, yMin: -PI * 1.2, yMax: PI * 1.06 }),
    onViewChange: () => {
      for (const h of handles) h.refresh();
    },
    onBackgroundDrag: (q, phase) => {
      if (model.state.mode !== 'fk' || Math.abs(q.x) > PI * 1.02 || Math.abs(q.y) > PI * 1.02) return;
      if (phase === 'start') onDrag(true);
      setFromPointer(q);
      if (phase === 'end') onDrag(false);
    },
    drawStatic: (ctx, t, w, h) => {
      ctx.fillStyle = palette.background;
      ctx.fillRect(0, 0, w, h);
      const a = t.toView({ x: -PI, y: PI });
      const b = t.toView({ x: PI, y: -PI });
      ctx.fillStyle = '#ffffff';
      ctx.fillRect(a.x, a.y, b.x - a.x, b.y - a.y);
      ctx.strokeStyle = palette.grid;
      ctx.lineWidth = 1;
      ctx.beginPath();
      for (const v of [-PI / 2, 0, PI / 2]) {
        const p = t.toView({ x: v, y: v });
        ctx.moveTo(p.x, a.y);
        ctx.lineTo(p.x, b.y);
        ctx.moveTo(a.x, p.y);
        ctx.lineTo(b.x, p.y);
      }
      ctx.stroke();
      ctx.strokeStyle = palette.axis;
      ctx.strokeRect(a.x, a.y, b.x - a.x, b.y - a.y);
      ctx.fillStyle = palette.text;
      ctx.font = axisFont();
      ctx.textAlign = 'center';
      ctx.textBaseline = 'top';
      for (const v of [-180, 0, 180]) ctx.fillText(`${v}°`, t.toView({ x: v * DEG, y: 0 }).x, b.y + 3);
      ctx.textAlign = 'right';
      ctx.textBaseline = 'middle';
      for (const v of [-180, 0, 180]) ctx.fillText(`${v}°`, a.x - 3, t.toView({ x: 0, y: v * DEG }).y);
      ctx.textAlign = 'center';
      ctx.textBaseline = 'top';
      ctx.fillText('θ1', t.toView({ x: PI / 2, y: 0 }).x, b.y + 3);
      ctx.textAlign = 'right';
      ctx.textBaseline = 'middle';
      ctx.fillText('θ2', a.x - 3, t.toView({ x: 0, y: PI / 2 }).y);
    },
    // The curves lie in the square [−π, π]² (the core splits them at ±π), so they need no clip.
    drawCurves: (ctx, t, w, h) => {
      ctx.strokeStyle = palette.singular;
      ctx.lineWidth = 2;
      ctx.setLineDash(SINGULAR_DASH);
      strokePolylines(ctx, t, model.jointSingularCurves.map((c) => c.points));
      pathLayer?.(ctx, t, w, h);
    },
    drawDynamic: (ctx, t) => {
      if (model.state.mode === 'ik' && model.posture.closed) {
        // The other inverse solutions of the same P, as hollow rings: the student sees all four branches. One path
        // for the four (one element to lay out per frame of an inverse drag, not four).
        ctx.lineWidth = 1.5;
        ctx.strokeStyle = palette.inputEdge;
        ctx.beginPath();
        for (const [t1, t2] of model.inverseSolutions) {
          const v = t.toView({ x: t1, y: t2 });
          ctx.moveTo(v.x + 4.5, v.y);
          ctx.arc(v.x, v.y, 4.5, 0, 2 * PI);
        }
        ctx.stroke();
      }
      if (!jointSolved(model)) return;
      inputHandles(ctx, t, [jointPoint(model)], 8);
    },
  });
  for (const row of rows) handles.push(new Handle(panel, handleSpec(row, model, table)));
  return { panel, handles };
}
