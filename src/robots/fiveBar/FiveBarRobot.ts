// The five-bar's declaration (paper §3.2): what the lab shell reads of it — keys, inputs, readout, presets, link, the interaction table, its views.
import { fiveBarA2, wrapAngle, type Sign, type Vec2 } from '../../core';
import type { Catalogue } from '../../i18n/en';
import { FiveBarModel } from './model/FiveBarModel';
import { FIVE_BAR_KEYS, fiveBarQuery, parseFiveBarQuery } from './model/fiveBarQuery';
import { FIVE_BAR_PRESETS } from './model/fiveBarPresets';
import type { HandleDecl, PresetDecl, RobotDeclaration } from '../../view/robot';
import { fill, fiveBarUnreachable } from '../../view/robotKit';
import { fiveBarJointPanel, jointPoint, jointSolved } from './view/jointPanel';
import { fiveBarRobotPanel, gripper } from './view/robotPanel';
import type { FiveBarInputs } from './model/fiveBarPosture';

const DEG = Math.PI / 180;
const deg = (r: number): number => (r * 180) / Math.PI;
const mid = (a: Vec2, b: Vec2): Vec2 => ({ x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 });
const signText = (s: Sign | null): string => (s === null ? '—' : s === 1 ? '+' : '−');
const signCode = (s: Sign): string => (s === 1 ? '+' : '-');
const angleStep = (fine: boolean): number => (fine ? 0.1 : 1) * DEG;
const pointStep = (fine: boolean): number => (fine ? 0.002 : 0.02);
const nudged = (q: Vec2, dx: number, dy: number, fine: boolean): Vec2 => ({ x: q.x + dx * pointStep(fine), y: q.y + dy * pointStep(fine) });
const clampAngle = (a: number): number => Math.max(-Math.PI, Math.min(Math.PI, a));

/** The yellow disc at the middle of A1B1 / A2B2: forward, drag the crank; inverse, tap to flip its working mode. */
function crank(chain: 0 | 1): HandleDecl<FiveBarModel> {
  const withAngle = (m: FiveBarModel, angle: number): void => {
    const [t1, t2] = m.state.theta;
    m.setTheta(chain === 0 ? angle : t1, chain === 0 ? t2 : angle);
  };
  return {
    name: chain === 0 ? 'θ1' : 'θ2',
    kind: 'input',
    panel: 'p1',
    at: (m) => (chain === 0 ? mid(m.posture.A1, m.posture.B1) : mid(m.posture.A2, m.posture.B2)),
    fk: {
      drag: (m, q) => {
        const base = chain === 0 ? { x: 0, y: 0 } : fiveBarA2(m.state.geometry);
        if (q.x === base.x && q.y === base.y) return;
        withAngle(m, Math.atan2(q.y - base.y, q.x - base.x));
      },
      nudge: (m, dx, dy, fine) => {
        withAngle(m, m.state.theta[chain] + (dx + dy) * angleStep(fine));
      },
      hint: (text) => text.hintDragAngle,
    },
    ik: {
      tap: (m) => {
        m.flipWorkingMode(chain);
      },
      hint: (text) => text.hintFlipWorkingMode,
    },
  };
}

/** A magenta handle: the same rubber drag in both modes. */
function geometry(name: string, at: (m: FiveBarModel) => Vec2, drag: (m: FiveBarModel, q: Vec2) => void, nudge: (m: FiveBarModel, dx: number, dy: number, fine: boolean) => void): HandleDecl<FiveBarModel> {
  const action = { drag, nudge, hint: (text: Catalogue) => text.hintDragGeometry };
  return { name, kind: 'geometry', panel: 'p1', at, fk: action, ik: action };
}

const flipAssembly = {
  tap: (m: FiveBarModel) => {
    m.flipAssemblyMode();
  },
  // With the loop open there is no assembly mode to flip (the model refuses), so no tap is offered.
  when: (m: FiveBarModel) => m.posture.closed,
  hint: (text: Catalogue, m: FiveBarModel) => (m.posture.closed ? text.hintFlipAssembly : text.hintNoAssemblyToFlip),
};

/** The interaction table (DESIGN.md §5), five-bar rows. */
const handles: readonly HandleDecl<FiveBarModel>[] = [
  crank(0),
  crank(1),
  {
    name: 'P',
    kind: 'input',
    panel: 'p1',
    at: gripper,
    fk: flipAssembly,
    ik: {
      drag: (m, q) => {
        m.setTarget(q);
      },
      nudge: (m, dx, dy, fine) => {
        m.setTarget(nudged(m.state.target, dx, dy, fine));
      },
      hint: (text) => text.hintDragP,
    },
  },
  geometry('A2', (m) => m.posture.A2, (m, q) => m.moveA2(q.x), (m, dx, _dy, fine) => m.moveA2(m.state.geometry.b + dx * pointStep(fine))),
  geometry('B1', (m) => m.posture.B1, (m, q) => m.moveB1(q), (m, dx, dy, fine) => m.moveB1(nudged(m.posture.B1, dx, dy, fine))),
  geometry('B2', (m) => m.posture.B2, (m, q) => m.moveB2(q), (m, dx, dy, fine) => m.moveB2(nudged(m.posture.B2, dx, dy, fine))),
  {
    name: 'θ1θ2',
    kind: 'input',
    panel: 'p2',
    // A non-finite position puts the handle off the panel (Handle.refresh): in inverse mode outside the workspace there are no angles to show.
    at: (m) => (jointSolved(m) ? jointPoint(m) : { x: Number.NaN, y: Number.NaN }),
    fk: {
      drag: (m, q) => {
        m.setTheta(clampAngle(q.x), clampAngle(q.y));
      },
      nudge: (m, dx, dy, fine) => {
        const p = jointPoint(m);
        m.setTheta(wrapAngle(p.x + dx * angleStep(fine)), wrapAngle(p.y + dy * angleStep(fine)));
      },
      hint: (text) => text.hintDragBoth,
    },
    // Inverse: it only shows the current solution.
    ik: { tap: () => undefined, when: () => false, hint: (text, m) => (jointSolved(m) ? text.hintShowsSolution : text.hintNoSolution) },
  },
];

const PRESET_LABELS: Readonly<Record<string, (text: Catalogue) => string>> = {
  default: (text) => text.presetDefault,
  'wide-workspace': (text) => text.presetWideWorkspace,
  asymmetric: (text) => text.presetAsymmetric,
};
const presets: readonly PresetDecl<FiveBarInputs>[] = FIVE_BAR_PRESETS.map((p) => ({ ...p, label: PRESET_LABELS[p.id] ?? ((text) => text.presetDefault) }));

export const fiveBarRobot: RobotDeclaration<FiveBarModel> = {
  id: 'five-bar',
  name: (text) => text.fiveBar,
  className: 'lab-five-bar',
  modeSelectorName: 'five-bar-mode',
  p2: { kind: 'joint-plane', tab: (text) => text.tabJointPlane },
  geometry: [
    { key: 'b', kind: 'position' },
    { key: 'L1', kind: 'length' },
    { key: 'L2', kind: 'length' },
    { key: 'L3', kind: 'length' },
    { key: 'L4', kind: 'length' },
  ],
  inputs: {
    fk: [
      { key: 't1', label: 'θ1', kind: 'angle', value: (m) => deg(m.posture.theta[0]) },
      { key: 't2', label: 'θ2', kind: 'angle', value: (m) => deg(m.posture.theta[1]) },
    ],
    ik: [
      { key: 'x', label: 'x', kind: 'position', value: (m) => m.state.target.x },
      { key: 'y', label: 'y', kind: 'position', value: (m) => m.state.target.y },
    ],
  },
  readout: [
    { param: 'theta1', label: 'θ1', kind: 'angle', value: (m) => (m.state.mode === 'fk' || m.posture.chainReaches[0] ? m.posture.theta[0] : null) },
    { param: 'theta2', label: 'θ2', kind: 'angle', value: (m) => (m.state.mode === 'fk' || m.posture.chainReaches[1] ? m.posture.theta[1] : null) },
    { param: 'x', label: 'x', kind: 'position', value: (m) => (m.state.mode === 'ik' ? m.state.target.x : (m.posture.P?.x ?? null)) },
    { param: 'y', label: 'y', kind: 'position', value: (m) => (m.state.mode === 'ik' ? m.state.target.y : (m.posture.P?.y ?? null)) },
  ],
  presets,
  createModel: (state) => new FiveBarModel(state),
  closed: (m) => m.posture.closed,
  query: {
    read: (params, model) => {
      const { state, notices } = parseFiveBarQuery(params, model.state);
      return {
        state,
        notices,
        apply: () => {
          model.apply(state);
        },
      };
    },
    write: (m) => fiveBarQuery(m.state, m.posture.theta),
    keys: FIVE_BAR_KEYS,
  },
  handles,
  views: (model, context) => {
    const { text } = context;
    const table = { text, geometryLocked: () => context.options.geometryLocked, onDrag: context.onDrag };
    const robot = fiveBarRobotPanel(model, text, {
      geometryLocked: table.geometryLocked,
      overlay: context.overlay,
      pathLayer: context.pathP1,
      handles: handles.filter((h) => h.panel === 'p1'),
      table,
    });
    const joint = fiveBarJointPanel(model, text, context.onDrag, context.pathP2, handles.filter((h) => h.panel === 'p2'), table);
    return {
      robotPanel: robot.panel,
      sidePanel: joint.panel,
      legend: robot.legend,
      toolPanel: joint.panel,
      handles: [...robot.handles, ...joint.handles],
      branchLine: () => {
        const p = model.posture;
        const wm = p.workingModes;
        return {
          text: `${text.assemblyMode}: ${signText(p.assemblyMode)} · ${text.workingModes}: ${wm ? `${signText(wm[0])}${signText(wm[1])}` : '—'}`,
          data: { assemblyMode: p.assemblyMode === null ? '' : signCode(p.assemblyMode), workingModes: wm ? `${signCode(wm[0])}${signCode(wm[1])}` : '' },
        };
      },
      notice: () => {
        const p = model.posture;
        if (p.reason === 'fk-unreachable') return { message: model.beyondSingularCurve ? text.fkNoSolution : text.fkNoSolutionAnywhere };
        if (p.reason === 'ik-outside-workspace') return { message: fill(text.ikOutside, { chains: fiveBarUnreachable(text, p.chainReaches) }) };
        return { message: '' };
      },
      describe: () => {
        const p = model.posture;
        if (!p.closed) return null;
        const f = context.format;
        const wm = p.workingModes ?? [1, 1];
        return fill(text.announceFiveBar, {
          t1: f(deg(p.theta[0]), 1),
          t2: f(deg(p.theta[1]), 1),
          x: f(p.P?.x ?? 0, 2),
          y: f(p.P?.y ?? 0, 2),
          asm: signText(p.assemblyMode),
          wm: `${signText(wm[0])}${signText(wm[1])}`,
        });
      },
      changed: (change) => {
        if (change.geometry || change.mode) {
          robot.panel.invalidateCurves();
          joint.panel.invalidateCurves();
        }
      },
    };
  },
  capabilities: {
    toolModel: (model) => ({ robot: 'five-bar', model }),
    chains: 2,
  },
};
