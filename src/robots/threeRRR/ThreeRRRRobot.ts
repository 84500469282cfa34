// The 3RRR's declaration (paper §4.2): what the lab shell reads of it — keys, inputs, readout, presets, link, the interaction table, its views (p1, the complex φ plane and the slice).
import type { Sign, Vec2 } from '../../core';
import type { Catalogue } from '../../i18n/en';
import type { HandleAction, HandleDecl, PresetDecl, RobotDeclaration } from '../../view/robot';
import { fill, loadPart, robotCanvasOptions } from '../../view/robotKit';
import { ThreeRRRModel } from './model/ThreeRRRModel';
import { THREE_RRR_PRESETS } from './model/threeRRRPresets';
import { threeRRRWarmUp } from './model/warmUp';
import type { ThreeRRRInputs, Triple } from './model/threeRRRPosture';
import { parseThreeRRRQuery, THREE_RRR_KEYS, threeRRRQuery } from './model/threeRRRQuery';
import { legsTriangleP2 } from '../../view/legsTriangle/legsTriangleP2';
import { rootLine, rootsNotice, rootsQueryRead } from '../../view/legsTriangle/legsTriangleLines';
import { rootRows } from '../../view/legsTriangle/rootRows';
import { threeRRRRobotPanel } from './view/robotPanel';
import { threeRRRText, threeRRRUnreachable, type ThreeRRRText } from './view/words';
import { threeRRRTools } from './tools/threeRRRTools';

const DEG = Math.PI / 180;
const deg = (r: number): number => (r * 180) / Math.PI;
const mid = (a: Vec2, b: Vec2): Vec2 => ({ x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 });
const signText = (s: Sign): string => (s === 1 ? '+' : '−');
const signCode = (s: Sign): string => (s === 1 ? '+' : '-');
const angleStep = (fine: boolean): number => (fine ? 0.1 : 1) * DEG;
const pointStep = (fine: boolean): number => (fine ? 0.002 : 0.02);
const nudged = (q: Vec2, dx: number, dy: number, fine: boolean): Vec2 => ({ x: q.x + dx * pointStep(fine), y: q.y + dy * pointStep(fine) });
/** The 3RRR's words with the page's (the hints take the page's catalogue). */
const words = (text: Catalogue): ThreeRRRText => threeRRRText(text);

const base = (m: ThreeRRRModel, chain: 0 | 1 | 2): Vec2 => [m.posture.P, m.posture.Q, m.posture.R][chain] as Vec2;
const elbow = (m: ThreeRRRModel, chain: 0 | 1 | 2): Vec2 => [m.posture.D, m.posture.E, m.posture.F][chain] as Vec2;

/** The yellow disc at the middle of PD / QE / RF: forward, drag the crank; inverse, tap to flip its working mode. */
function crank(chain: 0 | 1 | 2): HandleDecl<ThreeRRRModel> {
  const withAngle = (m: ThreeRRRModel, angle: number): Triple<number> => {
    const t: [number, number, number] = [m.state.theta[0], m.state.theta[1], m.state.theta[2]];
    t[chain] = angle;
    return t;
  };
  return {
    name: `θ${chain + 1}`,
    kind: 'input',
    panel: 'p1',
    at: (m) => mid(base(m, chain), elbow(m, chain)),
    fk: {
      drag: (m, q) => {
        const o = base(m, chain);
        if (q.x === o.x && q.y === o.y) return;
        m.setTheta(withAngle(m, Math.atan2(q.y - o.y, q.x - o.x)));
      },
      nudge: (m, dx, dy, fine) => {
        m.setTheta(withAngle(m, m.state.theta[chain] + (dx + dy) * angleStep(fine)));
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

/** G and B move with the platform in forward mode: inactive there, with a word on why. */
const movesWithPlatform: HandleAction<ThreeRRRModel> = { tap: () => undefined, when: () => false, hint: (text) => words(text).hintInactiveInFk };

/** A magenta handle: the same rubber drag in both modes. */
function geometry(name: string, at: (m: ThreeRRRModel) => Vec2, move: (m: ThreeRRRModel, q: Vec2) => boolean): HandleDecl<ThreeRRRModel> {
  const action: HandleAction<ThreeRRRModel> = {
    drag: (m, q) => move(m, q),
    nudge: (m, dx, dy, fine) => move(m, nudged(at(m), dx, dy, fine)),
    hint: (text) => text.hintDragGeometry,
  };
  return { name, kind: 'geometry', panel: 'p1', at, fk: action, ik: action };
}

/** The interaction table (DESIGN.md §5), 3RRR rows. */
const handles: readonly HandleDecl<ThreeRRRModel>[] = [
  crank(0),
  crank(1),
  crank(2),
  {
    name: 'G',
    kind: 'input',
    panel: 'p1',
    at: (m) => m.posture.G,
    fk: movesWithPlatform,
    ik: {
      drag: (m, q) => {
        m.setTarget({ ...m.state.target, x: q.x, y: q.y });
      },
      nudge: (m, dx, dy, fine) => {
        const p = m.state.target;
        m.setTarget({ ...p, ...nudged(p, dx, dy, fine) });
      },
      hint: (text) => words(text).hintDragG,
    },
  },
  {
    name: 'B',
    kind: 'input',
    panel: 'p1',
    at: (m) => m.posture.B,
    fk: movesWithPlatform,
    ik: {
      drag: (m, q) => {
        m.rotateTowards(q);
      },
      nudge: (m, dx, dy, fine) => {
        const p = m.state.target;
        m.setTarget({ ...p, phi: p.phi + (dx + dy) * angleStep(fine) });
      },
      hint: (text) => words(text).hintDragB,
    },
  },
  geometry('Q', (m) => m.posture.Q, (m, q) => m.moveQ(q.x)),
  geometry('R', (m) => m.posture.R, (m, q) => m.moveR(q)),
  geometry('D', (m) => m.posture.D, (m, q) => m.moveElbow(0, q)),
  geometry('E', (m) => m.posture.E, (m, q) => m.moveElbow(1, q)),
  geometry('F', (m) => m.posture.F, (m, q) => m.moveElbow(2, q)),
  geometry('A', (m) => m.posture.A, (m, q) => m.moveA(q)),
  ...rootRows<ThreeRRRModel>((text) => words(text).hintTapRoot),
];

const PRESET_LABELS: Readonly<Record<string, (text: Catalogue) => string>> = {
  default: (text) => words(text).threeRRRPresetDefault,
  'six-real': (text) => words(text).threeRRRPresetSixReal,
  cusp: (text) => words(text).threeRRRPresetCusp,
};
const presets: readonly PresetDecl<ThreeRRRInputs>[] = THREE_RRR_PRESETS.map((p) => ({ ...p, label: PRESET_LABELS[p.id] ?? (() => p.id) }));

const GEOMETRY_KEYS = ['Qx', 'Rx', 'Ry', 'h', 'a1', 'b1', 'a2', 'b2', 'a3', 'b3'] as const;
const theta = (i: 0 | 1 | 2): RobotDeclaration<ThreeRRRModel>['readout'][number] => ({
  param: `theta${i + 1}`,
  label: `θ${i + 1}`,
  kind: 'angle',
  value: (m) => (m.state.mode === 'fk' || m.posture.chainReaches[i] ? m.posture.theta[i] : null),
});
// In inverse mode the pose is the input; in forward mode it exists only when the chosen root is real.
const pose = (m: ThreeRRRModel, key: 'x' | 'y' | 'phi'): number | null => (m.state.mode === 'ik' ? m.state.target[key] : (m.posture.pose?.[key] ?? null));

export const threeRRRRobot: RobotDeclaration<ThreeRRRModel> = {
  id: '3rrr',
  name: (text) => text.threeRRR,
  // The second class: the legs-triangle labs' shared styles (src/view/legsTriangle/legsTriangle.css).
  className: 'lab-3rrr lab-legs-triangle',
  modeSelectorName: 'three-rrr-mode',
  p2: { kind: 'complex-plane', tab: (text) => words(text).tabComplexPlane },
  geometry: GEOMETRY_KEYS.map((key) => ({ key, kind: key === 'Qx' || key === 'Rx' || key === 'Ry' ? 'position' : 'length' })),
  inputs: {
    fk: ([0, 1, 2] as const).map((i) => ({ key: `t${i + 1}`, label: `θ${i + 1}`, kind: 'angle', value: (m: ThreeRRRModel) => deg(m.posture.theta[i]) })),
    ik: [
      { key: 'x', label: 'x', kind: 'position', value: (m) => m.state.target.x },
      { key: 'y', label: 'y', kind: 'position', value: (m) => m.state.target.y },
      { key: 'phi', label: 'φ', kind: 'angle', value: (m) => deg(m.state.target.phi) },
    ],
  },
  readout: [
    theta(0),
    theta(1),
    theta(2),
    { param: 'x', label: 'x', kind: 'position', value: (m) => pose(m, 'x') },
    { param: 'y', label: 'y', kind: 'position', value: (m) => pose(m, 'y') },
    { param: 'phi', label: 'φ', kind: 'angle', value: (m) => pose(m, 'phi') },
  ],
  presets,
  createModel: (state) => new ThreeRRRModel(state),
  closed: (m) => m.posture.closed,
  query: {
    read: rootsQueryRead(parseThreeRRRQuery),
    write: (m) => {
      const p = m.posture;
      const s = m.state;
      return threeRRRQuery(s, p.theta, { x: p.G.x, y: p.G.y, phi: p.phi }, p.workingModes ?? s.workingModes, { roots: m.roots, chosen: m.chosenRoot });
    },
    keys: THREE_RRR_KEYS,
  },
  handles,
  views: (model, context) => {
    const text = threeRRRText(context.text);
    const p1 = robotCanvasOptions(context, handles, text);
    /** Qx, Rx, Ry of the base drawn on p1's static layer. */
    let drawnBase: readonly [number, number, number] = [Number.NaN, Number.NaN, Number.NaN];
    const robot = threeRRRRobotPanel(model, text, p1);
    const p2 = legsTriangleP2(model, text, context, handles.filter((h) => h.panel === 'p2'), p1.table, () => loadPart('slice'));
    const complex = p2.complex;
    return {
      robotPanel: robot.panel,
      sidePanel: complex.panel,
      legend: robot.legend,
      toolPanel: null,
      handles: [...robot.handles, ...complex.handles],
      branchLine: () => {
        const wm = model.posture.workingModes;
        const { part, data } = rootLine(model, text);
        const modes = `${text.workingModes}: ${wm ? wm.map(signText).join('') : '—'}`;
        return {
          text: [...(part ? [part] : []), modes].join(' · '),
          data: { workingModes: wm ? wm.map(signCode).join('') : '', ...data },
        };
      },
      notice: () => {
        const p = model.posture;
        const still = !context.dragging();
        const roots = rootsNotice(model, text, p2.cuspNotice(), still);
        if (roots) return roots;
        if (p.reason === 'ik-outside-workspace') return { message: fill(text.ikOutside3, { chains: threeRRRUnreachable(text, p.chainReaches) }), still };
        if (model.singularityAid) return { message: text.singularAid, info: true, still };
        return { message: '', still };
      },
      describe: () => {
        const p = model.posture;
        if (!p.pose) return null;
        const f = context.format;
        const angle = (r: number): string => f(deg(r), 1);
        const wm = p.workingModes ?? model.state.workingModes;
        // The singularity aid's notice is said after the posture, so the student hears that the lines are drawn.
        const aid = model.singularityAid ? ` ${text.singularAid}` : '';
        return (
          fill(text.announceThreeRRR, {
            t1: angle(p.theta[0]),
            t2: angle(p.theta[1]),
            t3: angle(p.theta[2]),
            x: f(p.pose.x, 2),
            y: f(p.pose.y, 2),
            phi: angle(p.pose.phi),
            root: model.state.mode === 'fk' ? String(model.chosenSlot + 1) : '—',
            wm: wm.map(signText).join(''),
          }) + aid
        );
      },
      changed: (change) => {
        if (change.geometry) {
          // p1's curves layer is the base triangle PQR: redrawn only when Q or R moved, not on every drag of D, E, F or A.
          const { Qx, Rx, Ry } = model.state.geometry;
          if (drawnBase[0] !== Qx || drawnBase[1] !== Rx || drawnBase[2] !== Ry) {
            drawnBase = [Qx, Rx, Ry];
            robot.panel.invalidateCurves();
          }
        }
        robot.taskCurves.update(context.dragging());
        p2.update();
      },
      dragEnded: () => {
        // The drag's end draws the exact type-2 curves (drafts only while it lasted); names held back catch up.
        robot.taskCurves.update(false);
        context.refresh();
      },
      queryEntries: p2.queryEntries,
      applyQuery: p2.applyQuery,
    };
  },
  capabilities: {
    tools: threeRRRTools,
    chains: 3,
    warmUp: threeRRRWarmUp,
  },
};
