// The page's small hook for issue 13's path tool: the `path` link value, undo, and the drawing layers; the tool itself (bar, handles, playback, plots, files) is the lazy part "paths", loaded on first use or when a link holds a path.
import type { LabChange } from '../model/labTypes';
import { allPanels, type DrawLayer } from './CanvasPanel';
import { requestFrame } from './frameScheduler';
import { Handle } from './Handle';
import { loadPart } from './lazyParts';
import type { PathDeps, PathView } from './paths/types';
import type { Notice } from '../model/notice';
import { formatQueryNumber, parseNumber } from '../model/queryValues';

/**
 * The link key of the scrubber's position s ∈ [0, 1] along the path, written with `path` when s > 0. Here, not in
 * model/pathQuery.ts, which the first load does not carry: the path's parser comes with the path part.
 */
export const PATH_AT_KEY = 'at';

export type PathHost = Omit<PathDeps, 'schedule' | 'Handle' | 'setValue' | 'panels' | 'model'> & {
  /** The robot's model as the path tool takes it; null for a robot without a path adapter yet (the 3-RPR): nothing loads. */
  model: PathDeps['model'] | null;
  onStateChange: () => void;
  onStateCorrected: (() => void) | undefined;
};

export class PathHook {
  private value: string | null = null;
  /** The link's `at`, kept until the part has read the link's path. */
  private linkAt: number | null = null;
  private view: PathView | null = null;
  readonly drawP1: DrawLayer = (ctx, t, w, h) => {
    this.view?.drawP1(ctx, t, w, h);
  };
  readonly drawP2: DrawLayer = (ctx, t, w, h) => {
    this.view?.drawP2(ctx, t, w, h);
  };

  constructor(private readonly host: PathHost) {}

  /** The Path tool button. */
  toggle(): void {
    this.load((v) => {
      v.toggle();
    });
  }

  changed(change: LabChange): void {
    this.view?.modelChanged(change);
  }

  dragEnded(): void {
    this.view?.dragEnded();
  }

  entries(): [string, string][] {
    if (this.value === null) return [];
    // Before the part has loaded, the link's own s (the path tool has not moved it).
    const at = this.view ? this.view.at : (this.linkAt ?? 0);
    return at > 0 ? [['path', this.value], [PATH_AT_KEY, formatQueryNumber(at)]] : [['path', this.value]];
  }

  /**
   * A link's path: read by the part (its notices reach the page through `notify` once it has loaded). The value is the
   * lab's at once, so the state undo starts from has it; a refused value is taken back by the part.
   */
  applyQuery(params: URLSearchParams): Notice[] {
    const notices: Notice[] = [];
    const raw = params.get('path');
    const atRaw = params.get(PATH_AT_KEY);
    let at: number | undefined;
    if (atRaw !== null) {
      // A bad s is said and read as 0 (the path's start); the path itself is kept.
      const parsed = parseNumber(PATH_AT_KEY, atRaw, { min: 0, max: 1 }, '');
      if (parsed.ok) at = parsed.value;
      else notices.push(parsed.notice);
    }
    if (raw !== null) {
      this.value = raw;
      this.linkAt = at ?? null;
      this.load((v) => {
        v.applyValue(raw, at);
        this.linkAt = null;
      });
    }
    return notices;
  }

  checkpoint(): () => void {
    const value = this.value;
    const state = this.view?.snapshot() ?? null;
    return () => {
      this.value = value;
      // Taken before the part had loaded: the value says it all.
      if (state !== null) this.view?.restore(state);
      else if (value !== null) this.load((v) => { v.applyValue(value); });
      else this.view?.restore(null);
    };
  }

  private load(then: (view: PathView) => void): void {
    const model = this.host.model;
    if (!model) return;
    void loadPart('paths').then(
      (part) => {
        this.view ??= part.createPathView({
          ...this.host,
          model,
          schedule: requestFrame,
          Handle,
          panels: allPanels,
          setValue: (v, corrected) => {
            this.value = v;
            if (corrected && this.host.onStateCorrected) this.host.onStateCorrected();
            else this.host.onStateChange();
          },
        });
        then(this.view);
      },
      // Offline before the part was cached: the next use tries again.
      () => undefined,
    );
  }
}
