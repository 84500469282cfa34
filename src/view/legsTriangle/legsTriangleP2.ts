// p2 of a legs-triangle robot as its declaration builds it (3RRR, 3-RPR): the complex φ plane with its root rows, the switch to the robot's slice with Go around the cusp, and what they add to the lab — the cusp loop's notice, the `view` key, the short screen's tab name.
import type { LegsTriangleModel } from '../../model/legsTriangleModel';
import { parseP2View } from '../../model/p2View';
import type { Notice } from '../../model/notice';
import type { CuspNotice, SlicePartModule } from '../../lazy/legsTriangleSlice';
import type { HandleTableOptions } from '../handleTable';
import type { HandleDecl, RobotModel, RobotViewContext } from '../robot';
import { complexPlanePanel } from './complexPlanePanel';
import type { LegsTriangleText } from './rootStyle';
import { sliceSwitch } from './slicePanel';

export type LegsTriangleP2 = {
  readonly complex: ReturnType<typeof complexPlanePanel>;
  /** The last cusp loop's word while the lab is as it left it, else null. */
  readonly cuspNotice: () => CuspNotice | null;
  /** After every model change. */
  readonly update: () => void;
  readonly queryEntries: () => [string, string][];
  readonly applyQuery: (params: URLSearchParams, notices: Notice[]) => void;
};

/** `rows`: the robot's p2 rows (its six roots); `slicePart`: loads the robot's slice part (loadPart of its name). */
export function legsTriangleP2<G, M extends LegsTriangleModel<G> & RobotModel>(
  model: M,
  text: LegsTriangleText,
  context: RobotViewContext,
  rows: readonly HandleDecl<M>[],
  table: HandleTableOptions,
  slicePart: () => Promise<SlicePartModule<G>>,
): LegsTriangleP2 {
  let cuspNotice: CuspNotice | null = null;
  const complex = complexPlanePanel(model, text, context.format, context.dragging, rows, table);
  const slice = sliceSwitch(model, { load: slicePart, showSlice: text.showSlice }, text, complex.panel, {
    language: context.options.locale.startsWith('es') ? 'es' : 'en',
    setComplexOverlay: complex.setOverlay,
    onDrag: context.onDrag,
    onViewChange: () => {
      // A short screen's tab names the view p2 shows (issue 20 §2).
      const tab = context.labElement().querySelector('.side-tab[data-tab="p2"]');
      if (tab) tab.textContent = slice.view === 'slice' ? text.showSlice : text.tabComplexPlane;
      context.options.onStateChange();
    },
    onCuspRun: (notice) => {
      cuspNotice = notice;
      context.refresh();
    },
    pathLayer: context.pathP2,
  });
  return {
    complex,
    cuspNotice: () => (cuspNotice?.holds() ? cuspNotice : null),
    update: () => {
      slice.update();
    },
    queryEntries: () => (slice.view === 'slice' ? [['view', 'slice']] : []),
    applyQuery: (params, notices) => {
      const view = parseP2View(params, notices);
      if (view) slice.setView(view);
    },
  };
}
