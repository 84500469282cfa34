// p2's switch in forward mode between the complex φ plane and the joint-space slice (θ1, θ2) at θ3 (issue 11 §2), both at once where the screen has room: the slice panel, its drawing and computing are the lazy part "slice", loaded on first show; the page lends it what is page-wide.
import type { Catalogue } from '../i18n/en';
import type { RootOverlay } from './complexPlanePanel';
import type { ThreeRRRModel } from '../robots/threeRRR/model/ThreeRRRModel';
import type { P2View } from '../robots/threeRRR/model/threeRRRQuery';
import type { CuspNotice, SliceParts } from '../lazy/slicePart';
import { CanvasPanel, type DrawLayer } from './CanvasPanel';
import { requestFrame } from './frameScheduler';
import { Handle } from './Handle';
import { loadPart } from './lazyParts';
import { addLegend } from './Legend';

export type SliceSwitch = {
  readonly view: P2View;
  setView: (view: P2View) => void;
  /** After every model change. */
  update: () => void;
};

export type SliceHooks = {
  language: 'en' | 'es';
  /** Marks drawn over the complex plane's roots (the cusp loop's before and after), or null for none. */
  setComplexOverlay: (layer: RootOverlay | null) => void;
  onDrag: (active: boolean) => void;
  /** The view changed (the URL holds it). */
  onViewChange: () => void;
  /** The cusp loop's notice (null: none), shown while it holds. */
  onCuspRun: (notice: CuspNotice | null) => void;
  /** Issue 13's forward path, drawn in the slice too. */
  pathLayer: DrawLayer;
};

export function threeRRRSliceSwitch(model: ThreeRRRModel, text: Catalogue, complex: CanvasPanel, hooks: SliceHooks): SliceSwitch {
  let view: P2View = 'complex';
  let slice: SliceParts | null = null;
  let loading = false;
  const showSliceButton = document.createElement('button');
  const show = (): void => {
    const sliceShown = view === 'slice' && slice !== null;
    // Where the slice part finds room for both (a desktop), the complex plane stays above the slice (issue 11 §3).
    const both = sliceShown && slice?.withComplex() === true;
    complex.element.hidden = sliceShown && !both;
    complex.element.classList.toggle('p2-with-slice', both);
    showSliceButton.hidden = sliceShown;
    if (slice) slice.element.hidden = view !== 'slice';
  };
  const setView = (next: P2View): void => {
    if (next === view || (complex.element.hidden && !slice)) return;
    view = next;
    show();
    if (next === 'slice' && !slice && !loading) {
      loading = true;
      void loadPart('slice').then((part) => {
        slice = part.createSlicePanel({
          model,
          language: hooks.language,
          text,
          CanvasPanel,
          Handle,
          addLegend: (panel, items) => addLegend(panel, text, items),
          requestFrame,
          onDrag: hooks.onDrag,
          onShowComplex: () => {
            setView('complex');
          },
          onCuspRun: hooks.onCuspRun,
          onLayoutChange: show,
          setComplexOverlay: hooks.setComplexOverlay,
          pathLayer: hooks.pathLayer,
        });
        complex.element.after(slice.element);
        show();
      });
    }
    slice?.update();
    hooks.onViewChange();
  };
  const button = showSliceButton;
  button.type = 'button';
  button.className = 'p2-switch';
  button.textContent = text.showSlice;
  button.addEventListener('click', () => {
    setView('slice');
  });
  complex.element.append(button);

  return {
    get view() {
      return view;
    },
    setView,
    update: () => {
      // Hidden in inverse mode, where θ3 changes with every move of the platform: nothing to compute there.
      if (view === 'slice' && model.state.mode === 'fk') slice?.update();
    },
  };
}
