// The page's small hook for issue 12's views: the options and their link keys, the readout rows; the views themselves (src/view/dexterity/, with the legend's switches) are a lazy part loaded in idle time, handed what they share with the page.
import { DEXTERITY_DEFAULT, dexterityQueryEntries, parseDexterityQuery, type DexterityOptions } from '../model/dexterityQuery';
import type { Notice } from '../model/notice';
import type { DrawLayer } from './CanvasPanel';
import type { DexterityDeps, DexterityView } from './dexterity/types';
import { requestFrame } from './frameScheduler';
import { Handle } from './Handle';
import { lazyPartUrl, loadPart } from './lazyParts';
import type { ReadoutField } from './Readout';
import { runWhenIdle } from './runWhenIdle';

export type DexterityHost = Pick<DexterityDeps, 'robotPanel' | 'jointPanel' | 'legend' | 'language' | 'format' | 'dragging' | 'onDrag'> & {
  /** The robot's model as the views take it; null for a robot without dexterity tools yet (the 3-RPR, until its adapter): nothing loads. */
  model: DexterityDeps['model'] | null;
  /** The lab's readout refresh. */
  refreshReadout: () => void;
  /** The lab's "state changed" (URL, undo). */
  onStateChange: () => void;
};

export class DexterityHook {
  private options: DexterityOptions = { ...DEXTERITY_DEFAULT };
  private view: DexterityView | null = null;
  private readonly withMoment: boolean;
  /** Drawn last in p1's moving layer, once the part is loaded. */
  readonly overlay: DrawLayer = (ctx, t, w, h) => {
    this.view?.drawOverlay(ctx, t, w, h);
  };

  constructor(private readonly host: DexterityHost) {
    this.withMoment = host.model?.robot === '3rrr';
    // κ, the GCI and the legend's switches come with the part, in idle time after the first frames.
    runWhenIdle([
      () => {
        this.load();
      },
    ]);
  }

  /** The readout rows: κ, 1/κ, GCI, and the torques of the `chains` motors (null, shown "—", until the part is in). */
  fields(chains: number): ReadoutField[] {
    const kappa = (): number | null => this.view?.kappa() ?? null;
    const rows: ReadoutField[] = [
      { param: 'kappa', label: 'κ', kind: 'ratio', group: 'posture', infinite: '∞', value: kappa },
      { param: 'inverseKappa', label: '1/κ', kind: 'ratio', group: 'posture', value: () => { const k = kappa(); return k === null ? null : 1 / k; } },
      { param: 'gci', label: 'GCI', kind: 'ratio', group: 'posture', value: () => this.view?.gci() ?? null },
    ];
    for (let i = 1; i <= chains; i++) {
      rows.push({ param: `tau${String(i)}`, label: `τ${String(i)}`, kind: 'torque', group: 'posture', infinite: '→ ∞', value: () => this.view?.torque(i - 1) ?? null });
    }
    return rows;
  }

  /** The model changed (`design`: the design or a branch), or a drag ended (a draft map becomes exact). */
  changed(design: boolean): void {
    this.view?.update(design);
  }

  entries(): [string, string][] {
    return dexterityQueryEntries(this.options, this.withMoment);
  }

  applyQuery(params: URLSearchParams): Notice[] {
    const { options, notices } = parseDexterityQuery(params, this.options, this.withMoment);
    this.set(options);
    return notices;
  }

  /** A way back to the options as they are now (undo). */
  checkpoint(): () => void {
    const o = this.options;
    return () => {
      this.set(o);
    };
  }

  private set(options: DexterityOptions): void {
    this.options = options;
    if (options.map || options.velocity || options.force || options.load) this.load();
    this.view?.optionsChanged();
  }

  private load(): void {
    const host = this.host;
    const model = host.model;
    if (!model) return;
    void loadPart('dexterity').then(
      (part) => {
        this.view ??= part.createDexterityView({
          ...host,
          model,
          options: () => this.options,
          setOptions: (o) => {
            this.options = o;
            host.onStateChange();
          },
          schedule: requestFrame,
          addHandle: (spec) => new Handle(host.robotPanel, spec),
          workerUrl: lazyPartUrl('dexterityWorker'),
        });
      },
      // Offline before the part was cached: the next switch in a link tries again.
      () => undefined,
    );
  }
}
