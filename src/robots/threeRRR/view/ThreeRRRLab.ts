// The 3RRR lab (paper §4.2): panels p1–p4, the solution line and the plain-language notice, kept in step with the model.
import type { Sign } from '../../../core';
import { fill, type Catalogue } from '../../../i18n/en';
import type { KinematicsMode, LabChange } from '../../../model/labTypes';
import { ThreeRRRModel } from '../model/ThreeRRRModel';
import { parseP2View, parseThreeRRRQuery, threeRRRQuery } from '../model/threeRRRQuery';
import { buildQuery } from '../../../model/queryValues';
import type { Triple } from '../model/threeRRRPosture';
import { threeRRRUnreachable } from '../../../view/chainWords';
import { setData } from '../../../view/domWrites';
import { formatFixed } from '../../../view/formatNumber';
import { requestFrame } from '../../../view/frameScheduler';
import type { LabController, LabViewOptions, ParameterSpec } from '../../../view/LabController';
import { notice, type Notice } from '../../../model/notice';
import { THREE_RRR_PRESETS } from '../model/threeRRRPresets';
import { DexterityHook } from '../../../view/dexterityHook';
import { PathHook } from '../../../view/pathHook';
import { formatNotice } from '../../../i18n';
import { ModeSelector } from '../../../view/ModeSelector';
import { Readout, type ReadoutField } from '../../../view/Readout';
import { labLayout, showNotice } from '../../../view/labLayout';
import { complexPlanePanel } from '../../../view/complexPlanePanel';
import { threeRRRRobotPanel } from './robotPanel';
import { loadPart } from '../../../view/lazyParts';
import { sliceSwitch, type SliceSwitch } from '../../../view/slicePanel';
import type { CuspNotice } from '../../../lazy/slicePart';

/** What the page gives a lab; the embedding options are optional so the lab also works on a bare page. */
const signText = (s: Sign): string => (s === 1 ? '+' : '−');
const signCode = (s: Sign): string => (s === 1 ? '+' : '-');
const signsCode = (wm: Triple<Sign>): string => wm.map(signCode).join('');

export class ThreeRRRLab implements LabController {
  readonly robot = '3rrr' as const;
  readonly element: HTMLElement;
  dragging = false;
  readonly robotPanel;
  private readonly taskCurves;
  private readonly slice: SliceSwitch;
  /** What the last cusp loop did, said while the cranks stay where it ended. */
  private cuspNotice: CuspNotice | null = null;
  private readonly complex;
  private readonly handles;
  private readonly rootHandles;
  private readonly readout: Readout;
  private readonly selector: ModeSelector;
  private readonly branchLine: HTMLElement;
  private readonly notice: HTMLElement;
  private readonly format: (v: number, digits: number) => string;
  /** Issue 12: dexterity map, ellipses, load (a lazy part behind a small hook). */
  private readonly dexterity: DexterityHook;
  /** Issue 13: the path tool (a lazy part behind a small hook). */
  private readonly paths: PathHook;
  /** Qx, Rx, Ry of the base drawn on p1's static layer. */
  private drawnBase: readonly [number, number, number] = [Number.NaN, Number.NaN, Number.NaN];
  private readonly refreshPosture = (): void => {
    this.readout.refresh();
    for (const h of this.handles) h.refresh();
    for (const h of this.rootHandles) h.refresh();
    this.refreshLabels();
    this.options.onStateChange();
  };

  constructor(
    readonly model: ThreeRRRModel,
    private readonly text: Catalogue,
    private readonly options: LabViewOptions,
  ) {
    this.format = (v, digits) => formatFixed(options.locale, v, digits);
    const onDrag = (active: boolean): void => {
      this.dragging = active;
      // Names held back during the drag (root labels) catch up once it ends; undo records the drag as one step.
      if (!active) {
        this.dexterity.changed(true);
        this.paths.dragEnded();
        // The drag's end draws the exact type-2 curves (drafts only while it lasted).
        this.taskCurves.update(false);
        requestFrame(this.refreshPosture);
        options.onStateChange();
      }
    };
    const robot = threeRRRRobotPanel(model, text, {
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
    this.dexterity = new DexterityHook({
      robotPanel: this.robotPanel,
      jointPanel: null,
      legend: robot.legend,
      language: options.locale,
      format: this.format,
      model: { robot: '3rrr', model },
      dragging: () => this.dragging,
      onDrag,
      refreshReadout: () => {
        this.readout.refresh();
      },
      onStateChange: options.onStateChange,
    });
    this.taskCurves = robot.taskCurves;
    const complex = complexPlanePanel(model, text, this.format, () => this.dragging);
    this.complex = complex.panel;
    this.rootHandles = complex.handles;
    this.slice = sliceSwitch(model, { load: () => loadPart('slice'), showSlice: text.showSlice }, text, complex.panel, {
      language: options.locale.startsWith('es') ? 'es' : 'en',
      setComplexOverlay: complex.setOverlay,
      onDrag,
      onViewChange: () => {
        // A short screen's tab names the view p2 shows (issue 20 §2).
        const tab = this.element.querySelector('.side-tab[data-tab="p2"]');
        if (tab) tab.textContent = this.slice.view === 'slice' ? text.showSlice : text.tabComplexPlane;
        options.onStateChange();
      },
      onCuspRun: (notice) => {
        this.cuspNotice = notice;
        requestFrame(this.refreshPosture);
      },
      pathLayer: (ctx, t, w, h) => {
        this.paths.drawP2(ctx, t, w, h);
      },
    });

    this.selector = new ModeSelector('three-rrr-mode', text.kinematics, { fk: text.forward, ik: text.inverse }, (mode) => {
      model.setMode(mode);
    });
    this.readout = new Readout(text.readout, this.fields(), this.format);
    const layout = labLayout(
      {
        className: 'lab-3rrr',
        robotPanel: this.robotPanel.element,
        sidePanel: this.complex.element,
        sidePanelTab: text.tabComplexPlane,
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
      jointPanel: null,
      labElement: layout.element,
      legend: robot.legend,
      language: options.locale,
      format: this.format,
      formatNotice: (n, words) => formatNotice(text, n, words),
      model: { robot: '3rrr', model },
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

  get presets(): readonly { id: string; label: string }[] {
    const labels: Record<string, string> = { default: this.text.threeRRRPresetDefault, 'six-real': this.text.threeRRRPresetSixReal, cusp: this.text.threeRRRPresetCusp };
    return THREE_RRR_PRESETS.map((p) => ({ id: p.id, label: labels[p.id] ?? p.id }));
  }

  applyPreset(id: string): boolean {
    const preset = THREE_RRR_PRESETS.find((p) => p.id === id);
    if (!preset) return false;
    // A preset (and Reset, the default one) changes the design, not the mode the student is working in.
    const mode = this.options.fixedMode ?? this.model.state.mode;
    this.model.apply({ ...preset.state, mode: preset.state.mode });
    if (mode !== preset.state.mode) this.model.setMode(mode);
    this.resetView();
    return true;
  }

  resetView(): void {
    this.robotPanel.resetView();
  }

  query(mode: KinematicsMode = this.model.state.mode): string {
    // In the other mode: what this lab would write after switching to it (a copy switches, the lab on screen stays).
    let m = this.model;
    if (mode !== m.state.mode) {
      m = new ThreeRRRModel(m.state);
      m.setMode(mode);
    }
    const p = m.posture;
    const s = m.state;
    const forward = { roots: m.roots, chosen: m.chosenRoot };
    const lab = threeRRRQuery(s, p.theta, { x: p.G.x, y: p.G.y, phi: p.phi }, p.workingModes ?? s.workingModes, forward);
    const view = this.slice.view === 'slice' ? 'view=slice' : '';
    // A path belongs to the mode it was made in: a link in the other mode does not carry it.
    const path = mode === this.model.state.mode ? buildQuery(this.paths.entries()) : '';
    return [lab, view, buildQuery(this.dexterity.entries()), path].filter((q) => q !== '').join('&');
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
    const { state, notices, slotsInLinkOrder } = parseThreeRRRQuery(params, this.model.state);
    const view = parseP2View(params, notices);
    if (view) this.slice.setView(view);
    const fixed = this.options.fixedMode;
    if (fixed && state.mode !== fixed) {
      if (params.has('mode')) notices.push(notice('noticeModeFixed', { raw: params.get('mode') ?? '', mode: fixed }));
      this.model.apply({ ...state, mode: this.model.state.mode });
      this.model.setMode(fixed);
    } else this.model.apply(state, slotsInLinkOrder);
    notices.push(...this.dexterity.applyQuery(params));
    notices.push(...this.paths.applyQuery(params));
    this.resetView();
    return notices;
  }

  get closed(): boolean {
    return this.model.posture.closed;
  }

  get parameters(): ParameterSpec[] {
    const m = this.model;
    const deg = (r: number): number => (r * 180) / Math.PI;
    const inputs: ParameterSpec[] =
      m.state.mode === 'fk'
        ? ([0, 1, 2] as const).map((i): ParameterSpec => ({ key: `t${i + 1}`, label: `θ${i + 1}`, kind: 'angle', value: () => deg(m.posture.theta[i]) }))
        : [
            { key: 'x', label: 'x', kind: 'position', value: () => m.state.target.x },
            { key: 'y', label: 'y', kind: 'position', value: () => m.state.target.y },
            { key: 'phi', label: 'φ', kind: 'angle', value: () => deg(m.state.target.phi) },
          ];
    const keys = ['Qx', 'Rx', 'Ry', 'h', 'a1', 'b1', 'a2', 'b2', 'a3', 'b3'] as const;
    return [
      ...keys.map((key): ParameterSpec => ({
        key,
        label: key,
        kind: key === 'Qx' || key === 'Rx' || key === 'Ry' ? 'position' : 'length',
        value: () => m.state.geometry[key],
      })),
      ...inputs,
    ];
  }

  describe(): string {
    const p = this.model.posture;
    if (!p.pose) return this.notice.textContent;
    const deg = (r: number): string => this.format((r * 180) / Math.PI, 1);
    const wm = p.workingModes ?? this.model.state.workingModes;
    // The singularity aid's notice is said after the posture, so the student hears that the lines are drawn.
    const aid = this.model.singularityAid ? ` ${this.text.singularAid}` : '';
    return fill(this.text.announceThreeRRR, {
      t1: deg(p.theta[0]),
      t2: deg(p.theta[1]),
      t3: deg(p.theta[2]),
      x: this.format(p.pose.x, 2),
      y: this.format(p.pose.y, 2),
      phi: deg(p.pose.phi),
      root: this.model.state.mode === 'fk' ? String(this.model.chosenSlot + 1) : '—',
      wm: wm.map(signText).join(''),
    }) + aid;
  }

  private fields(): ReadoutField[] {
    const m = this.model;
    const g = (): Readonly<ThreeRRRModel['state']['geometry']> => m.state.geometry;
    const length = (param: keyof ThreeRRRModel['state']['geometry']): ReadoutField => ({
      param, label: param, kind: 'length', group: 'design', value: () => g()[param],
    });
    const theta = (i: 0 | 1 | 2): ReadoutField => ({
      param: `theta${i + 1}`, label: `θ${i + 1}`, kind: 'angle', group: 'posture',
      value: () => (m.state.mode === 'fk' || m.posture.chainReaches[i] ? m.posture.theta[i] : null),
    });
    // In inverse mode the pose is the input; in forward mode it exists only when the chosen root is real.
    const pose = (key: 'x' | 'y' | 'phi'): number | null => (m.state.mode === 'ik' ? m.state.target[key] : (m.posture.pose?.[key] ?? null));
    return [
      ...(['Qx', 'Rx', 'Ry', 'h', 'a1', 'b1', 'a2', 'b2', 'a3', 'b3'] as const).map(length),
      theta(0),
      theta(1),
      theta(2),
      { param: 'x', label: 'x', kind: 'position', group: 'posture', value: () => pose('x') },
      { param: 'y', label: 'y', kind: 'position', group: 'posture', value: () => pose('y') },
      { param: 'phi', label: 'φ', kind: 'angle', group: 'posture', value: () => pose('phi') },
      ...this.dexterity.fields(3),
    ];
  }

  togglePath(): void {
    this.paths.toggle();
  }

  private onChange(change: LabChange): void {
    this.dexterity.changed(change.geometry || change.mode);
    this.paths.changed(change);
    if (change.geometry) {
      // p1's curves layer is the base triangle PQR: redrawn only when Q or R moved, not on every drag of D, E, F or A.
      const { Qx, Rx, Ry } = this.model.state.geometry;
      const base = this.drawnBase;
      if (base[0] !== Qx || base[1] !== Rx || base[2] !== Ry) {
        this.drawnBase = [Qx, Rx, Ry];
        this.robotPanel.invalidateCurves();
      }
    }
    if (change.geometry || change.mode) {
      this.selector.refresh(this.model.state.mode);
      this.element.dataset.mode = this.model.state.mode;
    }
    this.taskCurves.update(this.dragging);
    this.slice.update();
    this.robotPanel.invalidateDynamic();
    this.complex.invalidateDynamic();
    requestFrame(this.refreshPosture);
  }

  private refreshLabels(): void {
    const m = this.model;
    const p = m.posture;
    const wm = p.workingModes;
    const root = m.chosenRoot;
    const realCount = m.roots.filter((r) => r.real).length;
    const parts: string[] = [];
    if (root) {
      parts.push(fill(this.text.rootLine, {
        n: String(root.slot + 1),
        kind: root.real ? this.text.rootKindReal : this.text.rootKindComplex,
        count: String(realCount),
      }));
    }
    parts.push(`${this.text.workingModes}: ${wm ? wm.map(signText).join('') : '—'}`);
    const line = parts.join(' · ');
    if (this.branchLine.textContent !== line) this.branchLine.textContent = line;
    const branch = this.branchLine;
    setData(branch, 'workingModes', wm ? signsCode(wm) : '');
    setData(branch, 'root', root ? String(root.slot + 1) : '');
    setData(branch, 'rootReal', root ? String(root.real) : '');
    setData(branch, 'realCount', m.state.mode === 'fk' ? String(realCount) : '');

    let message = '';
    let info = false;
    if (this.cuspNotice?.holds()) {
      // The cusp loop's word, while the lab is as it left it (also why a complex root was not taken round).
      message = this.cuspNotice.text;
      info = true;
    }
    // "Met another one at a singularity" only when it did; a root tapped or loaded complex is said to be complex.
    else if (p.reason === 'fk-complex') message = m.chosenTurnedComplex ? this.text.fkComplex : realCount === 0 ? this.text.fkNoReal : this.text.fkComplexChosen;
    else if (p.reason === 'fk-degenerate') message = this.text.fkDegenerate;
    else if (p.reason === 'ik-outside-workspace') message = fill(this.text.ikOutside3, { chains: this.unreachable(p.chainReaches) });
    else if (m.singularityAid) {
      message = this.text.singularAid;
      info = true;
    }
    this.notice.classList.toggle('notice-info', info);
    showNotice(this.notice, this.robotPanel, message, !this.dragging, info);
  }

  /** The sentence saying which chains cannot reach: "Chain 2 cannot reach the platform.", "None of the three chains…". */
  private unreachable(reaches: Triple<boolean>): string {
    return threeRRRUnreachable(this.text, reaches);
  }
}
