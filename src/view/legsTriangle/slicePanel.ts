// p2's switch in forward mode between the complex φ plane and the joint-space slice of a legs-triangle robot (the 3RRR's (θ1, θ2) at θ3, the 3-RPR's (ρ1, ρ2) at ρ3; issue 11 §2, issue 22 S6), both at once where the screen has room: the slice panel, its drawing and computing are the robot's lazy slice part, loaded on first show; the page lends it what is page-wide.
import type { LegsTriangleText } from './rootStyle';
import type { LegsTriangleModel } from '../../model/legsTriangleModel';
import type { P2View } from '../../model/p2View';
import type { RootOverlay } from './complexPlanePanel';
import type { CuspNotice, SliceParts, SlicePartModule } from '../../lazy/legsTriangleSlice';
import type { DrawLayer } from '../CanvasPanel';
import { addLegend, CanvasPanel, Handle, requestFrame } from '../robotKit';

export type { P2View };

export type SliceSwitch = {
  readonly view: P2View;
  setView: (view: P2View) => void;
  /** After every model change. */
  update: () => void;
};

/** The robot's slice: its lazy part, and the words of the page's first load that name it. */
export type SliceSource<G> = {
  /** Loads the robot's slice part (loadPart of its name). */
  load: () => Promise<SlicePartModule<G>>;
  /** The switch's label, e.g. "Slice θ1θ2". */
  showSlice: string;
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

export function sliceSwitch<G>(model: LegsTriangleModel<G>, source: SliceSource<G>, text: LegsTriangleText, complex: CanvasPanel, hooks: SliceHooks): SliceSwitch {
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
      void source.load().then((part) => {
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
  button.textContent = source.showSlice;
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
      // Hidden in inverse mode, where the fixed joint changes with every move of the platform: nothing to compute there.
      if (view === 'slice' && model.state.mode === 'fk') slice?.update();
    },
  };
}
