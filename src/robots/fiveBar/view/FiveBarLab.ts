// The five-bar lab (paper §3.2): panels p1–p4, the branch labels and the plain-language notice, kept in step with the model.
import { FiveBarModel } from '../model/FiveBarModel';
import type { KinematicsMode, LabChange } from '../../../model/labTypes';
import { fill, type Catalogue } from '../../../i18n/en';
import { fiveBarUnreachable } from '../../../view/chainWords';
import { setData } from '../../../view/domWrites';
import { formatFixed as formatFixedLocale } from '../../../view/formatNumber';
import { requestFrame } from '../../../view/frameScheduler';
import { DexterityHook } from '../../../view/dexterityHook';
import { PathHook } from '../../../view/pathHook';
import { fiveBarTools } from '../tools/fiveBarTools';
import { formatNotice } from '../../../i18n';
import { ModeSelector } from '../../../view/ModeSelector';
import { Readout } from '../../../view/Readout';
import { labLayout, showNotice } from '../../../view/labLayout';
import { fiveBarJointPanel } from './jointPanel';
import { fiveBarRobotPanel } from './robotPanel';
import type { Sign } from '../../../core';
import { notice, type Notice } from '../../../model/notice';
import { fiveBarQuery, parseFiveBarQuery } from '../model/fiveBarQuery';
import { buildQuery } from '../../../model/queryValues';
import type { LabController, LabViewOptions, ParameterSpec } from '../../../view/LabController';
import { FIVE_BAR_PRESETS } from '../model/fiveBarPresets';
import type { MessageKey } from '../../../i18n/en';


const signText = (s: Sign | null): string => (s === null ? '—' : s === 1 ? '+' : '−');
const PRESET_LABELS: Record<string, MessageKey> = {
  default: 'presetDefault',
  'wide-workspace': 'presetWideWorkspace',
  asymmetric: 'presetAsymmetric',
};

export class FiveBarLab implements LabController {
  readonly robot = 'five-bar' as const;
  readonly element: HTMLElement;
  private readonly refreshPosture = (): void => {
    this.readout.refresh();
    for (const h of this.handles) h.refresh();
    this.jointHandle.refresh();
    this.refreshLabels();
    this.options.onStateChange();
  };
  readonly robotPanel;
  private readonly joint;
  private readonly handles;
  private readonly jointHandle;
  private readonly readout: Readout;
  private readonly selector: ModeSelector;
  private readonly branchLine: HTMLElement;
  private readonly notice: HTMLElement;
  /** Issue 12: dexterity map, ellipses, load (a lazy part behind a small hook). */
  private readonly dexterity: DexterityHook;
  /** Issue 13: the path tool (a lazy part behind a small hook). */
  private readonly paths: PathHook;
  dragging = false;

  constructor(
    readonly model: FiveBarModel,
    private readonly text: Catalogue,
    private readonly options: LabViewOptions,
  ) {
    const onDrag = (active: boolean): void => {
      this.dragging = active;
      // The end of a gesture is a state change of its own: undo records the whole drag as one step then.
      if (!active) {
        this.dexterity.changed(true);
        this.paths.dragEnded();
        options.onStateChange();
      }
    };
    const robot = fiveBarRobotPanel(model, text, {
      geometryLocked: () => options.geometryLocked,
      onDrag,
      overlay: (ctx, t, w, h) => {
        this.dexterity.overlay(ctx, t, w, h);
      },
      pathLayer: (ctx, t, w, h) => {
        this.paths.drawP1(ctx, t, w, h);
      },
    });
    this.robotPanel = robot.panel;
    this.handles = robot.handles;
    const joint = fiveBarJointPanel(model, text, onDrag, (ctx, t, w, h) => {
      this.paths.drawP2(ctx, t, w, h);
    });
    this.joint = joint.panel;
    this.jointHandle = joint.handle;
    const tools = fiveBarTools(model);
    this.dexterity = new DexterityHook({
      robotPanel: this.robotPanel,
      jointPanel: this.joint,
      legend: robot.legend,
      language: options.locale,
      format: (v, digits) => formatFixedLocale(options.locale, v, digits),
      tools,
      dragging: () => this.dragging,
      onDrag,
      refreshReadout: () => {
        this.readout.refresh();
      },
      onStateChange: options.onStateChange,
    });

    this.selector = new ModeSelector('five-bar-mode', text.kinematics, { fk: text.forward, ik: text.inverse }, (mode) => {
      model.setMode(mode);
    });
    const g = (): Readonly<FiveBarModel['state']['geometry']> => model.state.geometry;
    const p = (): FiveBarModel['posture'] => model.posture;
    this.readout = new Readout(
      text.readout,
      [
        { param: 'b', label: 'b', kind: 'length', group: 'design', value: () => g().b },
        { param: 'L1', label: 'L1', kind: 'length', group: 'design', value: () => g().L1 },
        { param: 'L2', label: 'L2', kind: 'length', group: 'design', value: () => g().L2 },
        { param: 'L3', label: 'L3', kind: 'length', group: 'design', value: () => g().L3 },
        { param: 'L4', label: 'L4', kind: 'length', group: 'design', value: () => g().L4 },
        { param: 'theta1', label: 'θ1', kind: 'angle', group: 'posture', value: () => (model.state.mode === 'fk' || p().chainReaches[0] ? p().theta[0] : null) },
        { param: 'theta2', label: 'θ2', kind: 'angle', group: 'posture', value: () => (model.state.mode === 'fk' || p().chainReaches[1] ? p().theta[1] : null) },
        { param: 'x', label: 'x', kind: 'position', group: 'posture', value: () => (model.state.mode === 'ik' ? model.state.target.x : (p().P?.x ?? null)) },
        { param: 'y', label: 'y', kind: 'position', group: 'posture', value: () => (model.state.mode === 'ik' ? model.state.target.y : (p().P?.y ?? null)) },
        ...this.dexterity.fields(2),
      ],
      (v, digits) => formatFixedLocale(options.locale, v, digits),
    );
    const layout = labLayout(
      {
        className: 'lab-five-bar',
        robotPanel: this.robotPanel.element,
        sidePanel: this.joint.element,
        sidePanelTab: text.tabJointPlane,
        selector: this.selector.element,
        readout: this.readout.element,
        mode: model.state.mode,
      },
      text,
      options,
    );
    this.element = layout.element;
    this.paths = new PathHook({
      robotPanel: this.robotPanel,
      jointPanel: this.joint,
      labElement: layout.element,
      legend: robot.legend,
      language: options.locale,
      format: (v, digits) => formatFixedLocale(options.locale, v, digits),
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

  /** Re-fits p1 to the design (after a URL, preset or typed change, not during a drag). */
  resetView(): void {
    this.robotPanel.resetView();
  }

  get presets(): { id: string; label: string }[] {
    return FIVE_BAR_PRESETS.map((p) => ({ id: p.id, label: this.text[PRESET_LABELS[p.id] ?? 'presetDefault'] }));
  }

  applyPreset(id: string): boolean {
    const preset = FIVE_BAR_PRESETS.find((p) => p.id === id);
    if (!preset) return false;
    // A preset (and Reset, the default one) changes the design, not the mode the student is working in.
    const mode = this.options.fixedMode ?? this.model.state.mode;
    this.model.apply({ ...preset.state, mode: preset.state.mode });
    if (mode !== preset.state.mode) this.model.setMode(mode);
    this.resetView();
    return true;
  }

  get closed(): boolean {
    return this.model.posture.closed;
  }

  get parameters(): ParameterSpec[] {
    const deg = (r: number): number => (r * 180) / Math.PI;
    const inputs: ParameterSpec[] =
      this.model.state.mode === 'fk'
        ? [
            { key: 't1', label: 'θ1', kind: 'angle', value: () => deg(this.model.posture.theta[0]) },
            { key: 't2', label: 'θ2', kind: 'angle', value: () => deg(this.model.posture.theta[1]) },
          ]
        : [
            { key: 'x', label: 'x', kind: 'position', value: () => this.model.state.target.x },
            { key: 'y', label: 'y', kind: 'position', value: () => this.model.state.target.y },
          ];
    return [
      ...(['b', 'L1', 'L2', 'L3', 'L4'] as const).map((key): ParameterSpec => ({
        key,
        label: key,
        kind: key === 'b' ? 'position' : 'length',
        value: () => this.model.state.geometry[key],
      })),
      ...inputs,
    ];
  }

  describe(): string {
    const p = this.model.posture;
    if (!p.closed) return this.notice.textContent;
    const f = (v: number, d: number): string => formatFixedLocale(this.options.locale, v, d);
    const wm = p.workingModes ?? [1, 1];
    return fill(this.text.announceFiveBar, {
      t1: f((p.theta[0] * 180) / Math.PI, 1),
      t2: f((p.theta[1] * 180) / Math.PI, 1),
      x: f(p.P?.x ?? 0, 2),
      y: f(p.P?.y ?? 0, 2),
      asm: signText(p.assemblyMode),
      wm: `${signText(wm[0])}${signText(wm[1])}`,
    });
  }

  query(mode: KinematicsMode = this.model.state.mode): string {
    // In the other mode: what this lab would write after switching to it (a copy switches, the lab on screen stays).
    let m = this.model;
    if (mode !== m.state.mode) {
      m = new FiveBarModel(m.state);
      m.setMode(mode);
    }
    // A path belongs to the mode it was made in: a link in the other mode does not carry it.
    const path = mode === this.model.state.mode ? buildQuery(this.paths.entries()) : '';
    return [fiveBarQuery(m.state, m.posture.theta), buildQuery(this.dexterity.entries()), path].filter((q) => q !== '').join('&');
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
    const { state, notices } = parseFiveBarQuery(params, this.model.state);
    if (this.options.fixedMode && state.mode !== this.options.fixedMode) {
      if (params.has('mode')) notices.push(notice('noticeModeFixed', { raw: params.get('mode') ?? '', mode: this.options.fixedMode }));
      this.model.apply({ ...state, mode: this.model.state.mode });
      this.model.setMode(this.options.fixedMode);
    } else this.model.apply(state);
    notices.push(...this.dexterity.applyQuery(params));
    notices.push(...this.paths.applyQuery(params));
    this.resetView();
    return notices;
  }

  togglePath(): void {
    this.paths.toggle();
  }

  private onChange(change: LabChange): void {
    this.dexterity.changed(change.geometry || change.mode);
    this.paths.changed(change);
    if (change.geometry || change.mode) {
      this.robotPanel.invalidateCurves();
      this.joint.invalidateCurves();
      this.selector.refresh(this.model.state.mode);
      this.element.dataset.mode = this.model.state.mode;
    }
    this.robotPanel.invalidateDynamic();
    this.joint.invalidateDynamic();
    requestFrame(this.refreshPosture);
  }

  private refreshLabels(): void {
    const p = this.model.posture;
    const wm = p.workingModes;
    const line = `${this.text.assemblyMode}: ${signText(p.assemblyMode)} · ${this.text.workingModes}: ${wm ? `${signText(wm[0])}${signText(wm[1])}` : '—'}`;
    if (this.branchLine.textContent !== line) this.branchLine.textContent = line;
    setData(this.branchLine, 'assemblyMode', p.assemblyMode === null ? '' : p.assemblyMode === 1 ? '+' : '-');
    setData(this.branchLine, 'workingModes', wm ? `${wm[0] === 1 ? '+' : '-'}${wm[1] === 1 ? '+' : '-'}` : '');
    let message = '';
    if (p.reason === 'fk-unreachable') message = this.model.beyondSingularCurve ? this.text.fkNoSolution : this.text.fkNoSolutionAnywhere;
    else if (p.reason === 'ik-outside-workspace') message = fill(this.text.ikOutside, { chains: fiveBarUnreachable(this.text, p.chainReaches) });
    showNotice(this.notice, this.robotPanel, message);
  }
}
