// The colour scale of the dexterity map, with values (0 singular … 1 isotropic) and the global conditioning index marked on it; shown in a corner of p1 while the map is on.
import { fill, type DexterityWords } from '../../i18n/en';
import { viridisGradient } from './viridis';

/** The bar's inner height in CSS px (STYLES in dexterityView: a 96 px body, the bar's 1 px borders): 1/κ = 1 at its top. */
export const BAR_PX = 94;

export class ColourScale {
  readonly element: HTMLElement;
  private readonly marker: HTMLElement;
  /** The value under "GCI": one text node rewritten in place, in a box of fixed size (see STYLES in dexterityView). */
  private readonly gciValue: Text;
  private shownGci = Number.NaN;

  constructor(
    private readonly text: DexterityWords,
    private readonly format: (v: number, digits: number) => string,
  ) {
    const el = document.createElement('div');
    el.className = 'dex-scale';
    el.setAttribute('role', 'img');
    el.hidden = true;
    const title = document.createElement('span');
    title.className = 'dex-scale-title';
    title.textContent = '1/κ';
    const body = document.createElement('div');
    body.className = 'dex-scale-body';
    const bar = document.createElement('div');
    bar.className = 'dex-scale-bar';
    bar.style.background = viridisGradient('to top');
    this.marker = document.createElement('div');
    this.marker.className = 'dex-scale-marker';
    bar.append(this.marker);
    const ticks = document.createElement('div');
    ticks.className = 'dex-scale-ticks';
    for (const v of [1, 0.5, 0]) {
      const tick = document.createElement('span');
      tick.textContent = format(v, v === 0.5 ? 1 : 0);
      ticks.append(tick);
    }
    body.append(bar, ticks);
    // Two lines ("GCI", the value) keep the scale narrow enough to sit beside the open legend on a phone.
    const gci = document.createElement('span');
    gci.className = 'dex-scale-gci';
    const gciValue = document.createElement('span');
    gciValue.className = 'dex-scale-gci-value';
    this.gciValue = document.createTextNode('');
    gciValue.append(this.gciValue);
    gci.append('GCI\n', gciValue);
    el.append(title, body, gci);
    this.element = el;
    this.setGci(null);
  }

  setVisible(visible: boolean): void {
    if (this.element.hidden === !visible) return;
    this.element.hidden = !visible;
  }

  /** Marks the index on the bar and says it (null: no map yet, or no workspace). */
  setGci(gci: number | null): void {
    const v = gci ?? -1;
    if (v === this.shownGci) return;
    this.shownGci = v;
    const shown = gci === null ? '—' : this.format(gci, 2);
    // A geometry drag brings a new index with every draft of the map: the value is a text rewritten inside its fixed
    // box and the marker moves by a transform, so neither lays out the page (issue 12: the ratios hold with the map).
    this.gciValue.data = shown;
    this.marker.hidden = gci === null;
    if (gci !== null) this.marker.style.transform = `translateY(${(-BAR_PX * Math.min(1, Math.max(0, gci))).toFixed(1)}px)`;
    this.element.setAttribute('aria-label', fill(this.text.dexScaleLabel, { gci: shown }));
  }
}
