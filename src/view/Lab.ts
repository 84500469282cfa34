// The one lab shell (issue 21 §2): composes any robot's declaration into a lab — panels p1–p4, mode selector, readout, branch line and notice, Values sheet rows, presets, link, undo, dexterity and paths.
import type { Catalogue } from '../i18n/en';
import { formatNotice } from '../i18n';
import type { KinematicsMode, LabChange } from '../model/labTypes';
import { notice, type Notice } from '../model/notice';
import { buildQuery } from '../model/queryValues';
import type { CanvasPanel } from './CanvasPanel';
import { DexterityHook } from './dexterityHook';
import { setData } from './domWrites';
import { formatFixed } from './formatNumber';
import { requestFrame } from './frameScheduler';
import type { LabController, LabViewOptions, ParameterSpec } from './LabController';
import { labLayout, showNotice } from './labLayout';
import { ModeSelector } from './ModeSelector';
import { PathHook } from './pathHook';
import { Readout, type ReadoutField } from './Readout';
import type { RobotDeclaration, RobotModel, RobotViews } from './robot';

export class Lab<M extends RobotModel> implements LabController {
  readonly robot: string;
  readonly element: HTMLElement;
  readonly robotPanel: CanvasPanel;
  dragging = false;
  private readonly views: RobotViews;
  private readonly readout: Readout;
  private readonly selector: ModeSelector;
  private readonly branchLine: HTMLElement;
  private readonly notice: HTMLElement;
  /** Issue 12: dexterity map, ellipses, load (a lazy part behind a small hook). */
  private readonly dexterity: DexterityHook;
  /** Issue 13: the path tool (a lazy part behind a small hook). */
  private readonly paths: PathHook;
  private readonly refreshPosture = (): void => {
    this.readout.refresh();
    for (const h of this.views.handles) h.refresh();
    this.refreshLabels();
    this.options.onStateChange();
  };

  constructor(
    private readonly robotDeclaration: RobotDeclaration<M>,
    readonly model: M,
    private readonly text: Catalogue,
    private readonly options: LabViewOptions,
  ) {
    const d = robotDeclaration;
    this.robot = d.id;
    const format = (v: number, digits: number): string => formatFixed(options.locale, v, digits);
    const onDrag = (active: boolean): void => {
      this.dragging = active;
      // The end of a gesture is a state change of its own: undo records the whole drag as one step then.
      if (!active) {
        this.dexterity.changed(true);
        this.paths.dragEnded();
        this.views.dragEnded?.();
        options.onStateChange();
      }
    };
    let element: HTMLElement | null = null;
    this.views = d.views(model, {
      text,
      options,
      format,
      onDrag,
      dragging: () => this.dragging,
      overlay: (ctx, t, w, h) => {
        this.dexterity.overlay(ctx, t, w, h);
      },
      pathP1: (ctx, t, w, h) => {
        this.paths.drawP1(ctx, t, w, h);
      },
      pathP2: (ctx, t, w, h) => {
        this.paths.drawP2(ctx, t, w, h);
      },
      refresh: () => {
        requestFrame(this.refreshPosture);
      },
      labElement: () => element ?? document.createElement('div'),
    });
    const views = this.views;
    this.robotPanel = views.robotPanel;
    const tools = d.capabilities.tools(model);
    this.dexterity = new DexterityHook({
      robotPanel: views.robotPanel,
      jointPanel: views.toolPanel,
      legend: views.legend,
      language: options.locale,
      format,
      tools,
      dragging: () => this.dragging,
      onDrag,
      refreshReadout: () => {
        this.readout.refresh();
      },
      onStateChange: options.onStateChange,
    });
    this.selector = new ModeSelector(d.modeSelectorName, text.kinematics, { fk: text.forward, ik: text.inverse }, (mode) => {
      model.setMode(mode);
    });
    this.readout = new Readout(text.readout, this.fields(), format);
    const layout = labLayout(
      {
        className: d.className,
        robotPanel: views.robotPanel.element,
        sidePanel: views.sidePanel.element,
        sidePanelTab: d.p2.tab(text),
        selector: this.selector.element,
        readout: this.readout.element,
        mode: model.state.mode,
      },
      text,
      options,
    );
    element = this.element = layout.element;
    this.paths = new PathHook({
      robotPanel: views.robotPanel,
      jointPanel: views.toolPanel,
      labElement: layout.element,
      legend: views.legend,
      language: options.locale,
      format,
      formatNotice: (n, words) => formatNotice(text, n, words),
      tools,
      onDrag,
      dragging: () => this.dragging,
      notify: (m) => options.notify?.(m),
      fixedMode: options.fixedMode,
      onStateChange: options.onStateChange,
      onStateCorrected: options.onStateCorrected,
    });
    this.branchLine = layout.branchLine;
    this.notice = layout.notice;
    if (options.fixedMode) model.setMode(options.fixedMode);

    model.changed.subscribe((change) => {
      this.onChange(change);
    });
    this.onChange({ geometry: true, mode: true, posture: true });
  }

  get linkKeys(): readonly string[] {
    return this.robotDeclaration.query.keys;
  }

  /** Re-fits p1 to the design (after a URL, preset or typed change, not during a drag). */
  resetView(): void {
    this.robotPanel.resetView();
  }

  get presets(): { id: string; label: string }[] {
    return this.robotDeclaration.presets.map((p) => ({ id: p.id, label: p.label(this.text) }));
  }

  applyPreset(id: string): boolean {
    const preset = this.robotDeclaration.presets.find((p) => p.id === id);
    if (!preset) return false;
    // A preset (and Reset, the default one) changes the design, not the mode the student is working in.
    const mode = this.options.fixedMode ?? this.model.state.mode;
    this.model.apply({ ...preset.state, mode: preset.state.mode });
    if (mode !== preset.state.mode) this.model.setMode(mode);
    this.resetView();
    return true;
  }

  get closed(): boolean {
    return this.robotDeclaration.closed(this.model);
  }

  get openCause(): string {
    return this.views.notice().cause ?? '';
  }

  get parameters(): ParameterSpec[] {
    const m = this.model;
    const geometry = this.robotDeclaration.geometry.map((g): ParameterSpec => ({ key: g.key, label: g.key, kind: g.kind, value: () => m.state.geometry[g.key] ?? null }));
    const inputs = this.robotDeclaration.inputs[m.state.mode].map((i): ParameterSpec => ({ key: i.key, label: i.label, kind: i.kind, value: () => i.value(m) }));
    return [...geometry, ...inputs];
  }

  describe(): string {
    return this.views.describe() ?? this.notice.textContent;
  }

  query(mode: KinematicsMode = this.model.state.mode): string {
    // In the other mode: what this lab would write after switching to it (a copy switches, the lab on screen stays).
    let m = this.model;
    if (mode !== m.state.mode) {
      m = this.robotDeclaration.createModel(m.state);
      m.setMode(mode);
    }
    const lab = this.robotDeclaration.query.write(m);
    const views = buildQuery(this.views.queryEntries?.() ?? []);
    // A path belongs to the mode it was made in: a link in the other mode does not carry it.
    const path = mode === this.model.state.mode ? buildQuery(this.paths.entries()) : '';
    return [lab, views, buildQuery(this.dexterity.entries()), path].filter((q) => q !== '').join('&');
  }

  checkpoint(): () => void {
    const model = this.model.checkpoint();
    const views = this.dexterity.checkpoint();
    const path = this.paths.checkpoint();
    return () => {
      model();
      views();
      path();
    };
  }

  applyQuery(params: URLSearchParams): Notice[] {
    const read = this.robotDeclaration.query.read(params, this.model);
    const { state, notices } = read;
    this.views.applyQuery?.(params, notices);
    const fixed = this.options.fixedMode;
    if (fixed && state.mode !== fixed) {
      if (params.has('mode')) notices.push(notice('noticeModeFixed', { raw: params.get('mode') ?? '', mode: fixed }));
      this.model.apply({ ...state, mode: this.model.state.mode });
      this.model.setMode(fixed);
    } else read.apply();
    notices.push(...this.dexterity.applyQuery(params));
    notices.push(...this.paths.applyQuery(params));
    this.resetView();
    return notices;
  }

  togglePath(): void {
    this.paths.toggle();
  }

  /** The readout: the design (lengths in model units), the robot's posture rows, then κ, 1/κ, GCI and the torques. */
  private fields(): ReadoutField[] {
    const m = this.model;
    const d = this.robotDeclaration;
    return [
      ...d.geometry.map((g): ReadoutField => ({ param: g.key, label: g.key, kind: 'length', group: 'design', value: () => m.state.geometry[g.key] ?? null })),
      ...d.readout.map((r): ReadoutField => ({ ...r, group: 'posture', value: () => r.value(m) })),
      ...this.dexterity.fields(d.capabilities.chains, d.capabilities.efforts?.param, d.capabilities.efforts?.label),
    ];
  }

  private onChange(change: LabChange): void {
    this.dexterity.changed(change.geometry || change.mode);
    this.paths.changed(change);
    this.views.changed(change);
    if (change.geometry || change.mode) {
      this.selector.refresh(this.model.state.mode);
      this.element.dataset.mode = this.model.state.mode;
    }
    this.robotPanel.invalidateDynamic();
    this.views.sidePanel.invalidateDynamic();
    requestFrame(this.refreshPosture);
  }

  private refreshLabels(): void {
    const line = this.views.branchLine();
    if (this.branchLine.textContent !== line.text) this.branchLine.textContent = line.text;
    for (const [key, value] of Object.entries(line.data)) setData(this.branchLine, key, value);
    const { message, info = false, still = true } = this.views.notice();
    this.notice.classList.toggle('notice-info', info);
    showNotice(this.notice, this.robotPanel, message, still, info);
  }
}
