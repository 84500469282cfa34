// The 3-RPR lab, wired by hand until the shared lab shell (issue 21, branch h21-shell) composes its declaration: p1, the mode selector, the readout, the branch line and the notice, kept in step with the model.
import type { Catalogue } from '../../../i18n/en';
import { fill } from '../../../i18n/en';
import type { KinematicsMode, LabChange } from '../../../model/labTypes';
import { notice, type Notice } from '../../../model/notice';
import { CanvasPanel } from '../../../view/CanvasPanel';
import { grid } from '../../../view/draw';
import { formatFixed } from '../../../view/formatNumber';
import { requestFrame } from '../../../view/frameScheduler';
import type { LabController, LabViewOptions, ParameterSpec } from '../../../view/LabController';
import { labLayout, showNotice } from '../../../view/labLayout';
import { ModeSelector } from '../../../view/ModeSelector';
import { Readout, type ReadoutField } from '../../../view/Readout';
import { ThreeRPRModel } from '../model/ThreeRPRModel';
import { THREE_RPR_LAB_PRESETS } from '../model/threeRPRPresets';
import { parseThreeRPRQuery, threeRPRQuery } from '../model/threeRPRQuery';
import type { ThreeRPRPosture } from '../model/threeRPRPosture';
import { threeRPRRobotPanel } from './robotPanel';
import { threeRPRWords, type ThreeRPRWords } from './words';

const GEOMETRY_KEYS = ['A2x', 'A3x', 'A3y', 'd1', 'd2', 'd3', 'rmin', 'rmax'] as const;
const POSITION_KEYS: ReadonlySet<string> = new Set(['A2x', 'A3x', 'A3y']);
const deg = (r: number): number => (r * 180) / Math.PI;

/** "Leg 2", "Legs 1 and 3", "Legs 1, 2 and 3": the legs that do not reach within the stroke. */
export function legsOutside(words: ThreeRPRWords, text: Catalogue, reaches: readonly boolean[]): string {
  const out = reaches.flatMap((r, i) => (r ? [] : [String(i + 1)]));
  if (out.length === 1) return fill(words.leg, { n: out[0] ?? '' });
  const last = out.pop() ?? '';
  return fill(words.legs, { list: fill(text.chainsAnd, { first: out.join(', '), second: last }) });
}

export class ThreeRPRLab implements LabController {
  readonly robot = '3rpr' as const;
  readonly element: HTMLElement;
  dragging = false;
  readonly robotPanel: CanvasPanel;
  private readonly sidePanel: CanvasPanel;
  private readonly handles;
  private readonly readout: Readout;
  private readonly selector: ModeSelector;
  private readonly branchLine: HTMLElement;
  private readonly notice: HTMLElement;
  private readonly format: (v: number, digits: number) => string;
  private readonly words: ThreeRPRWords;
  private drawnBase: readonly [number, number, number] = [Number.NaN, Number.NaN, Number.NaN];
  private readonly refreshPosture = (): void => {
    this.readout.refresh();
    for (const h of this.handles) h.refresh();
    this.refreshLabels();
    this.options.onStateChange();
  };

  constructor(
    readonly model: ThreeRPRModel,
    private readonly text: Catalogue,
    private readonly options: LabViewOptions,
  ) {
    this.format = (v, digits) => formatFixed(options.locale, v, digits);
    this.words = threeRPRWords(options.locale.startsWith('es') ? 'es' : 'en');
    const onDrag = (active: boolean): void => {
      this.dragging = active;
      if (!active) {
        requestFrame(this.refreshPosture);
        options.onStateChange();
      }
    };
    const robot = threeRPRRobotPanel(model, text, () => this.words, { geometryLocked: () => options.geometryLocked, onDrag });
    this.robotPanel = robot.panel;
    this.handles = robot.handles;
    // p2 (the complex φ plane and the slice) comes with the shared legs-triangle views (branch h22-slice).
    this.sidePanel = new CanvasPanel({
      className: 'panel-complex',
      label: text.complexPanel,
      zoomable: false,
      home: () => ({ xMin: -180, xMax: 180, yMin: -90, yMax: 90 }),
      drawStatic: grid,
      drawDynamic: () => undefined,
      onViewChange: () => undefined,
    });
    this.selector = new ModeSelector('three-rpr-mode', text.kinematics, { fk: text.forward, ik: text.inverse }, (mode) => {
      model.setMode(mode);
    });
    this.readout = new Readout(text.readout, this.fields(), this.format);
    const layout = labLayout(
      {
        className: 'lab-3rpr',
        robotPanel: this.robotPanel.element,
        sidePanel: this.sidePanel.element,
        sidePanelTab: text.tabComplexPlane,
        selector: this.selector.element,
        readout: this.readout.element,
        mode: model.state.mode,
      },
      text,
      options,
    );
    this.element = layout.element;
    this.branchLine = layout.branchLine;
    this.notice = layout.notice;
    if (options.fixedMode) model.setMode(options.fixedMode);
    model.changed.subscribe((change) => {
      this.onChange(change);
    });
    this.onChange({ geometry: true, mode: true, posture: true });
  }

  get presets(): readonly { id: string; label: string }[] {
    const labels: Record<string, string> = { default: this.words.presetDefault, literature: this.words.presetLiterature, cusp: this.words.presetCusp };
    return THREE_RPR_LAB_PRESETS.map((p) => ({ id: p.id, label: labels[p.id] ?? p.id }));
  }

  applyPreset(id: string): boolean {
    const preset = THREE_RPR_LAB_PRESETS.find((p) => p.id === id);
    if (!preset) return false;
    const mode = this.options.fixedMode ?? this.model.state.mode;
    this.model.apply(preset.state);
    if (mode !== preset.state.mode) this.model.setMode(mode);
    this.resetView();
    return true;
  }

  resetView(): void {
    this.robotPanel.resetView();
  }

  query(mode: KinematicsMode = this.model.state.mode): string {
    let m = this.model;
    if (mode !== m.state.mode) {
      m = new ThreeRPRModel(m.state);
      m.setMode(mode);
    }
    const p = m.posture;
    return threeRPRQuery(m.state, p.rho, { x: p.B1.x, y: p.B1.y, phi: p.phi });
  }

  checkpoint(): () => void {
    return this.model.checkpoint();
  }

  applyQuery(params: URLSearchParams): Notice[] {
    const { state, notices } = parseThreeRPRQuery(params, this.model.state);
    const fixed = this.options.fixedMode;
    if (fixed && state.mode !== fixed) {
      if (params.has('mode')) notices.push(notice('noticeModeFixed', { raw: params.get('mode') ?? '', mode: fixed }));
      this.model.apply({ ...state, mode: this.model.state.mode });
      this.model.setMode(fixed);
    } else this.model.apply(state);
    this.resetView();
    return notices;
  }

  get closed(): boolean {
    return this.model.posture.closed;
  }

  get parameters(): ParameterSpec[] {
    const m = this.model;
    const inputs: ParameterSpec[] =
      m.state.mode === 'fk'
        ? ([0, 1, 2] as const).map((i): ParameterSpec => ({ key: `r${i + 1}`, label: `ρ${i + 1}`, kind: 'length', value: () => m.posture.rho[i] }))
        : [
            { key: 'x', label: 'x', kind: 'position', value: () => m.state.target.x },
            { key: 'y', label: 'y', kind: 'position', value: () => m.state.target.y },
            { key: 'phi', label: 'φ', kind: 'angle', value: () => deg(m.state.target.phi) },
          ];
    return [
      ...GEOMETRY_KEYS.map((key): ParameterSpec => ({ key, label: key, kind: POSITION_KEYS.has(key) ? 'position' : 'length', value: () => m.state.geometry[key] })),
      ...inputs,
    ];
  }

  describe(): string {
    const p = this.model.posture;
    if (!p.pose) return this.notice.textContent;
    const f = this.format;
    return fill(this.words.announce, {
      r1: f(p.rho[0], 3),
      r2: f(p.rho[1], 3),
      r3: f(p.rho[2], 3),
      x: f(p.pose.x, 2),
      y: f(p.pose.y, 2),
      phi: f(deg(p.pose.phi), 1),
      root: this.model.state.mode === 'fk' ? String(this.model.chosenSlot + 1) : '—',
    });
  }

  togglePath(): void {
    // The path tool comes with the robot-agnostic tools (branch h21-tools).
  }

  private fields(): ReadoutField[] {
    const m = this.model;
    const rho = (i: 0 | 1 | 2): ReadoutField => ({
      param: `rho${i + 1}`, label: `ρ${i + 1}`, kind: 'length', group: 'posture',
      value: () => (m.posture.legReaches[i] || m.state.mode === 'fk' ? m.posture.rho[i] : null),
    });
    const pose = (key: 'x' | 'y' | 'phi'): number | null => (m.state.mode === 'ik' ? m.state.target[key] : (m.posture.pose?.[key] ?? null));
    return [
      ...GEOMETRY_KEYS.map((key): ReadoutField => ({ param: key, label: key, kind: POSITION_KEYS.has(key) ? 'position' : 'length', group: 'design', value: () => m.state.geometry[key] })),
      rho(0),
      rho(1),
      rho(2),
      { param: 'x', label: 'x', kind: 'position', group: 'posture', value: () => pose('x') },
      { param: 'y', label: 'y', kind: 'position', group: 'posture', value: () => pose('y') },
      { param: 'phi', label: 'φ', kind: 'angle', group: 'posture', value: () => pose('phi') },
    ];
  }

  private onChange(change: LabChange): void {
    if (change.geometry) {
      const { A2x, A3x, A3y } = this.model.state.geometry;
      const b = this.drawnBase;
      if (b[0] !== A2x || b[1] !== A3x || b[2] !== A3y) {
        this.drawnBase = [A2x, A3x, A3y];
        this.robotPanel.invalidateCurves();
      }
    }
    if (change.geometry || change.mode) {
      this.selector.refresh(this.model.state.mode);
      this.element.dataset.mode = this.model.state.mode;
    }
    this.robotPanel.invalidateDynamic();
    requestFrame(this.refreshPosture);
  }

  private refreshLabels(): void {
    const m = this.model;
    const p = m.posture;
    const root = m.chosenRoot;
    const realCount = m.roots.filter((r) => r.real).length;
    const parts: string[] = [];
    if (root) parts.push(fill(this.text.rootLine, { n: String(root.slot + 1), kind: root.real ? this.text.rootKindReal : this.text.rootKindComplex, count: String(realCount) }));
    parts.push(this.words.noWorkingModes);
    const line = parts.join(' · ');
    if (this.branchLine.textContent !== line) this.branchLine.textContent = line;
    this.branchLine.dataset.root = root ? String(root.slot + 1) : '';
    this.branchLine.dataset.rootReal = root ? String(root.real) : '';
    this.branchLine.dataset.realCount = m.state.mode === 'fk' ? String(realCount) : '';
    const { message, info } = this.noticeText(p);
    this.notice.classList.toggle('notice-info', info);
    showNotice(this.notice, this.robotPanel, message, !this.dragging, info);
  }

  private noticeText(p: ThreeRPRPosture): { message: string; info: boolean } {
    const w = this.words;
    const g = this.model.state.geometry;
    const range = { min: this.format(g.rmin, 2), max: this.format(g.rmax, 2) };
    const stop = this.model.strokeStop;
    if (p.reason === 'fk-complex') {
      const realCount = this.model.roots.filter((r) => r.real).length;
      return { message: this.model.chosenTurnedComplex ? w.fkComplex : realCount === 0 ? w.fkNoReal : w.fkComplexChosen, info: false };
    }
    if (p.reason === 'fk-degenerate') return { message: w.fkDegenerate, info: false };
    if (p.reason === 'fk-outside-stroke') return { message: fill(w.fkOutsideStroke, { legs: legsOutside(w, this.text, p.legReaches), ...range }), info: false };
    if (p.reason === 'ik-outside-stroke') return { message: fill(w.ikOutsideStroke, { legs: legsOutside(w, this.text, p.legReaches), ...range }), info: false };
    if (stop) {
      const message = fill(w.strokeStop, { leg: String(stop.leg + 1), end: stop.end === 'min' ? w.strokeShort : w.strokeLong, value: this.format(stop.at, 3) });
      return { message, info: true };
    }
    return { message: '', info: false };
  }
}
