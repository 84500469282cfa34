// The 3-RPR's declaration (issue 22): what the lab shell reads of it — keys, inputs, readout, presets, link, the interaction table, its views (p1 with prismatic legs; p2 the complex φ plane).
//
// A prismatic leg has one inverse solution: the robot has no working modes, and in inverse mode the legs only follow
// the platform (their handles are inactive there). Its assembly modes are the six forward roots, followed by continuity.
import type { Vec2 } from '../../core';
import type { Catalogue } from '../../i18n/en';
import type { HandleAction, HandleDecl, PresetDecl, RobotDeclaration } from '../../view/robot';
import { fill, loadPart } from '../../view/robotKit';
import { legsTriangleP2 } from '../../view/legsTriangle/legsTriangleP2';
import { rootLine, rootsNotice, rootsQueryRead } from '../../view/legsTriangle/legsTriangleLines';
import { rootRows } from '../../view/legsTriangle/rootRows';
import { ThreeRPRModel } from './model/ThreeRPRModel';
import { threeRPRWarmUp } from './model/warmUp';
import { threeRPRTools } from './tools/threeRPRTools';
import type { ThreeRPRInputs } from './model/threeRPRPosture';
import { THREE_RPR_LAB_PRESETS } from './model/threeRPRPresets';
import { parseThreeRPRQuery, THREE_RPR_KEYS, threeRPRQuery } from './model/threeRPRQuery';
import { along, centroid, threeRPRRobotPanel } from './view/robotPanel';
import { threeRPRText, type ThreeRPRText } from './view/words';

const DEG = Math.PI / 180;
const deg = (r: number): number => r / DEG;
const lengthStep = (fine: boolean): number => (fine ? 0.001 : 0.01);
const pointStep = (fine: boolean): number => (fine ? 0.002 : 0.02);
const nudged = (q: Vec2, dx: number, dy: number, fine: boolean): Vec2 => ({ x: q.x + dx * pointStep(fine), y: q.y + dy * pointStep(fine) });
const words = (text: Catalogue): ThreeRPRText => threeRPRText(text);

const base = (m: ThreeRPRModel, leg: 0 | 1 | 2): Vec2 => [m.posture.A1, m.posture.A2, m.posture.A3][leg] as Vec2;
const legMiddle = (m: ThreeRPRModel, leg: 0 | 1 | 2): Vec2 => along(base(m, leg), m.posture.ends[leg], 1, 0.5);

/** Moves with the platform in this mode: inactive, with a word on why. */
const inactive = (hint: (t: ThreeRPRText) => string): HandleAction<ThreeRPRModel> => ({ tap: () => undefined, when: () => false, hint: (text) => hint(words(text)) });

/** The yellow disc at the middle of leg i: forward, drag along the leg to slide it (its ρ, held within the stroke). */
function leg(i: 0 | 1 | 2): HandleDecl<ThreeRPRModel> {
  return {
    name: `ρ${i + 1}`,
    kind: 'input',
    panel: 'p1',
    at: (m) => legMiddle(m, i),
    fk: {
      drag: (m, q) => {
        const a = base(m, i);
        const end = m.posture.ends[i];
        const ux = end.x - a.x, uy = end.y - a.y;
        const n = Math.hypot(ux, uy);
        if (n === 0) return;
        // Twice the pointer's distance along the leg from its base: the handle, at the middle, stays under the finger.
        m.setLeg(i, (2 * ((q.x - a.x) * ux + (q.y - a.y) * uy)) / n);
      },
      nudge: (m, dx, dy, fine) => {
        m.setLeg(i, m.state.rho[i] + (dx + dy) * lengthStep(fine));
      },
      hint: (text) => words(text).hintDragLeg,
    },
    ik: inactive((t) => t.hintLegFollows),
  };
}

/** A magenta handle: the same rubber drag in both modes. */
function geometry(name: string, at: (m: ThreeRPRModel) => Vec2, move: (m: ThreeRPRModel, q: Vec2) => boolean): HandleDecl<ThreeRPRModel> {
  const action: HandleAction<ThreeRPRModel> = {
    drag: (m, q) => move(m, q),
    nudge: (m, dx, dy, fine) => move(m, nudged(at(m), dx, dy, fine)),
    hint: (text) => text.hintDragGeometry,
  };
  return { name, kind: 'geometry', panel: 'p1', at, fk: action, ik: action };
}

/** The interaction table (DESIGN.md §5), 3-RPR rows. */
const handles: readonly HandleDecl<ThreeRPRModel>[] = [
  leg(0),
  leg(1),
  leg(2),
  {
    name: 'B1',
    kind: 'input',
    panel: 'p1',
    at: (m) => m.posture.B1,
    fk: inactive((t) => t.hintInactiveInFk),
    ik: {
      drag: (m, q) => {
        m.setTarget({ ...m.state.target, x: q.x, y: q.y });
      },
      nudge: (m, dx, dy, fine) => {
        const p = m.state.target;
        m.setTarget({ ...p, ...nudged(p, dx, dy, fine) });
      },
      hint: (text) => words(text).hintDragB1,
    },
  },
  {
    // The rotation handle, at the platform's centroid: it turns the platform about B1.
    name: 'φ',
    kind: 'input',
    panel: 'p1',
    at: (m) => centroid(m.posture.B1, m.posture.B2, m.posture.B3),
    fk: inactive((t) => t.hintInactiveInFk),
    ik: {
      drag: (m, q) => {
        m.rotateTowards(q);
      },
      nudge: (m, dx, dy, fine) => {
        const p = m.state.target;
        m.setTarget({ ...p, phi: p.phi + (dx + dy) * (fine ? 0.1 : 1) * DEG });
      },
      hint: (text) => words(text).hintRotate,
    },
  },
  geometry('A2', (m) => m.posture.A2, (m, q) => m.moveA2(q.x)),
  geometry('A3', (m) => m.posture.A3, (m, q) => m.moveA3(q)),
  geometry('B2', (m) => m.posture.B2, (m, q) => m.moveB2(q)),
  geometry('B3', (m) => m.posture.B3, (m, q) => m.moveB3(q)),
  ...rootRows<ThreeRPRModel>((text) => words(text).hintTapRoot),
];

const PRESET_LABELS: Readonly<Record<string, (t: ThreeRPRText) => string>> = {
  default: (t) => t.presetDefault,
  literature: (t) => t.presetLiterature,
  cusp: (t) => t.presetCusp,
};
const presets: readonly PresetDecl<ThreeRPRInputs>[] = THREE_RPR_LAB_PRESETS.map((p) => ({ ...p, label: (text) => (PRESET_LABELS[p.id] ?? (() => p.id))(words(text)) }));

const GEOMETRY_KEYS = ['A2x', 'A3x', 'A3y', 'd1', 'd2', 'd3', 'rmin', 'rmax'] as const;
const POSITION_KEYS: ReadonlySet<string> = new Set(['A2x', 'A3x', 'A3y']);
const rho = (i: 0 | 1 | 2): RobotDeclaration<ThreeRPRModel>['readout'][number] => ({
  param: `rho${i + 1}`,
  label: `ρ${i + 1}`,
  kind: 'length',
  // In inverse mode a leg the pose would take past its stroke has no length to show.
  value: (m) => (m.state.mode === 'fk' || m.posture.legReaches[i] ? m.posture.rho[i] : null),
});
// In inverse mode the pose is the input; in forward mode it exists only when the chosen root is real.
const pose = (m: ThreeRPRModel, key: 'x' | 'y' | 'phi'): number | null => (m.state.mode === 'ik' ? m.state.target[key] : (m.posture.pose?.[key] ?? null));

/** "Leg 2", "Legs 1 and 3", "Legs 1, 2 and 3": the legs that do not reach within the stroke. */
export function legsOutside(t: ThreeRPRText, reaches: readonly boolean[]): string {
  const out = reaches.flatMap((r, i) => (r ? [] : [String(i + 1)]));
  if (out.length <= 1) return fill(t.leg, { n: out[0] ?? '' });
  const last = out.pop() ?? '';
  return fill(t.legs, { list: fill(t.listAnd, { first: out.join(', '), second: last }) });
}

export const threeRPRRobot: RobotDeclaration<ThreeRPRModel> = {
  id: '3rpr',
  name: (text) => words(text).name,
  // The second class: the legs-triangle labs' shared styles (src/view/legsTriangle/legsTriangle.css).
  className: 'lab-3rpr lab-legs-triangle',
  modeSelectorName: 'three-rpr-mode',
  p2: { kind: 'complex-plane', tab: (text) => words(text).tabComplexPlane },
  geometry: GEOMETRY_KEYS.map((key) => ({ key, kind: POSITION_KEYS.has(key) ? 'position' : 'length' })),
  inputs: {
    fk: ([0, 1, 2] as const).map((i) => ({ key: `r${i + 1}`, label: `ρ${i + 1}`, kind: 'length', value: (m: ThreeRPRModel) => m.posture.rho[i] })),
    ik: [
      { key: 'x', label: 'x', kind: 'position', value: (m) => m.state.target.x },
      { key: 'y', label: 'y', kind: 'position', value: (m) => m.state.target.y },
      { key: 'phi', label: 'φ', kind: 'angle', value: (m) => deg(m.state.target.phi) },
    ],
  },
  readout: [
    rho(0),
    rho(1),
    rho(2),
    { param: 'x', label: 'x', kind: 'position', value: (m) => pose(m, 'x') },
    { param: 'y', label: 'y', kind: 'position', value: (m) => pose(m, 'y') },
    { param: 'phi', label: 'φ', kind: 'angle', value: (m) => pose(m, 'phi') },
  ],
  presets,
  createModel: (state) => new ThreeRPRModel(state),
  closed: (m) => m.posture.closed,
  query: {
    read: rootsQueryRead(parseThreeRPRQuery),
    write: (m) => {
      const p = m.posture;
      return threeRPRQuery(m.state, p.rho, { x: p.B1.x, y: p.B1.y, phi: p.phi }, { roots: m.roots, chosen: m.chosenRoot });
    },
    keys: THREE_RPR_KEYS,
  },
  handles,
  views: (model, context) => {
    const text = threeRPRText(context.text);
    const table = { text, geometryLocked: () => context.options.geometryLocked, onDrag: context.onDrag };
    /** A1, A2, A3 as drawn on p1's curves layer. */
    let drawnBase: readonly [number, number, number] = [Number.NaN, Number.NaN, Number.NaN];
    const robot = threeRPRRobotPanel(model, text, {
      geometryLocked: table.geometryLocked,
      overlay: context.overlay,
      pathLayer: context.pathP1,
      handles: handles.filter((h) => h.panel === 'p1'),
      table,
    });
    const p2 = legsTriangleP2(model, text, context, handles.filter((h) => h.panel === 'p2'), table, () => loadPart('threeRPRSlice'));
    const complex = p2.complex;
    return {
      robotPanel: robot.panel,
      sidePanel: complex.panel,
      legend: robot.legend,
      toolPanel: null,
      handles: [...robot.handles, ...complex.handles],
      branchLine: () => {
        const { part, data } = rootLine(model, text);
        return { text: [...(part ? [part] : []), text.noWorkingModes].join(' · '), data };
      },
      notice: () => {
        const p = model.posture;
        const still = !context.dragging();
        const g = model.state.geometry;
        const range = { min: context.format(g.rmin, 2), max: context.format(g.rmax, 2) };
        const roots = rootsNotice(model, text, p2.cuspNotice(), still);
        if (roots) return roots;
        if (p.reason === 'fk-outside-stroke' || p.reason === 'ik-outside-stroke') {
          const legs = legsOutside(text, p.legReaches);
          const message = fill(p.reason === 'fk-outside-stroke' ? text.fkOutsideStroke : text.ikOutsideStroke, { legs, ...range });
          return { message, still, cause: fill(text.strokeCause, { legs, ...range }) };
        }
        const stop = model.strokeStop;
        if (stop) {
          const message = fill(text.strokeStop, { leg: String(stop.leg + 1), end: stop.end === 'min' ? text.strokeShort : text.strokeLong, value: context.format(stop.at, 3) });
          return { message, info: true, still };
        }
        return { message: '', still };
      },
      describe: () => {
        const p = model.posture;
        if (!p.pose) return null;
        const f = context.format;
        // Inverse mode has one solution: no root to name.
        return fill(model.state.mode === 'fk' ? text.announce : text.announceInverse, {
          r1: f(p.rho[0], 3),
          r2: f(p.rho[1], 3),
          r3: f(p.rho[2], 3),
          x: f(p.pose.x, 2),
          y: f(p.pose.y, 2),
          phi: f(deg(p.pose.phi), 1),
          root: String(model.chosenSlot + 1),
        });
      },
      changed: (change) => {
        if (change.geometry) {
          // p1's curves layer is the base triangle A1A2A3: redrawn only when A2 or A3 moved.
          const { A2x, A3x, A3y } = model.state.geometry;
          if (drawnBase[0] !== A2x || drawnBase[1] !== A3x || drawnBase[2] !== A3y) {
            drawnBase = [A2x, A3x, A3y];
            robot.panel.invalidateCurves();
          }
        }
        robot.taskCurves.update(context.dragging());
        p2.update();
      },
      dragEnded: () => {
        // The drag's end draws the exact type-2 curves (drafts only while it lasted).
        robot.taskCurves.update(false);
        context.refresh();
      },
      queryEntries: p2.queryEntries,
      applyQuery: p2.applyQuery,
    };
  },
  capabilities: {
    tools: threeRPRTools,
    chains: 3,
    // A prismatic actuator holds a load with a force along its leg (in the load's force unit), not a torque.
    efforts: { param: 'f', label: 'f' },
    warmUp: threeRPRWarmUp,
  },
};
