// Panel p1 of every robot: the robot in the XY plane (zoomable, on the grid), with its rows of the interaction table as handles; the robot draws its curves and its posture.
import type { Catalogue } from '../i18n/en';
import { CanvasPanel, type DrawLayer } from './CanvasPanel';
import { grid } from './draw';
import { Handle } from './Handle';
import { handleSpec, type HandleTableOptions } from './handleTable';
import type { HandleDecl, RobotModel, RobotViewContext } from './robot';
import type { Bounds } from './ViewTransform';

/** What a robot's p1 takes from the shell: the geometry lock, the shared features' layers, its rows of the table. */
export type RobotCanvasOptions<M> = {
  readonly geometryLocked: () => boolean;
  /** Drawn over the robot in the moving layer (issue 12's ellipses, gauge and load). */
  readonly overlay: DrawLayer;
  /** Drawn over the curves (issue 13's path and its events: they change with the path, not with every frame). */
  readonly pathLayer: DrawLayer;
  /** Its rows of the interaction table (the p1 ones), and what they need to become handles. */
  readonly handles: readonly HandleDecl<M>[];
  readonly table: HandleTableOptions;
};

/** The options of a robot's p1 and p2 handles, from what the shell gives its views (`text`: the page's words, or the robot's with them). */
export function robotCanvasOptions<M>(context: RobotViewContext, rows: readonly HandleDecl<M>[], text: Catalogue): RobotCanvasOptions<M> {
  const geometryLocked = (): boolean => context.options.geometryLocked;
  return {
    geometryLocked,
    overlay: context.overlay,
    pathLayer: context.pathP1,
    handles: rows.filter((r) => r.panel === 'p1'),
    table: { text, geometryLocked, onDrag: context.onDrag },
  };
}

/** What the robot draws in p1: the rectangle to fit, its curves (redrawn with the design) and the robot (every frame). */
export type RobotCanvasLayers = { readonly home: () => Bounds; readonly drawCurves: DrawLayer; readonly drawDynamic: DrawLayer };

/** p1 with its handles, in table order (the panel's view changes move them). */
export function robotCanvas<M extends RobotModel>(model: M, text: Catalogue, options: RobotCanvasOptions<M>, layers: RobotCanvasLayers): { panel: CanvasPanel; handles: Handle[] } {
  const handles: Handle[] = [];
  const panel = new CanvasPanel({
    className: 'panel-robot',
    label: text.robotPanel,
    zoomable: true,
    resetLabel: text.resetView,
    home: layers.home,
    onViewChange: () => {
      for (const h of handles) h.refresh();
    },
    drawStatic: grid,
    drawCurves: layers.drawCurves,
    drawDynamic: layers.drawDynamic,
  });
  for (const row of options.handles) handles.push(new Handle(panel, handleSpec(row, model, options.table)));
  return { panel, handles };
}
