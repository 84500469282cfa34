// p2's switch between the complex φ plane and the 3RRR's joint-space slice (θ1, θ2) at θ3: the shared switch (src/view/slicePanel.ts) on the lazy part "slice".
import type { Catalogue } from '../../../i18n/en';
import type { ThreeRRRModel } from '../model/ThreeRRRModel';
import type { CanvasPanel } from '../../../view/CanvasPanel';
import { loadPart } from '../../../view/lazyParts';
import { sliceSwitch, type SliceHooks, type SliceSwitch } from '../../../view/slicePanel';

export type { SliceHooks, SliceSwitch };

export function threeRRRSliceSwitch(model: ThreeRRRModel, text: Catalogue, complex: CanvasPanel, hooks: SliceHooks): SliceSwitch {
  return sliceSwitch(model, { load: () => loadPart('slice'), showSlice: text.showSlice, hintDragBoth: text.hintDragBoth }, text, complex, hooks);
}
