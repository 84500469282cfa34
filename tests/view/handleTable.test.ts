// The interaction table (DESIGN.md §5) as the robots declare it: every handle's role in each mode, the geometry lock, and what a drag or a tap does to the model.
import { describe, expect, test } from 'vitest';
import { catalogue } from '../../src/i18n';
import { fiveBarRobot } from '../../src/robots/fiveBar/FiveBarRobot';
import { threeRRRRobot } from '../../src/robots/threeRRR/ThreeRRRRobot';
import { handleSpec } from '../../src/view/handleTable';
import type { HandleSpec } from '../../src/view/Handle';
import type { RobotDeclaration, RobotModel } from '../../src/view/robot';

const text = catalogue('en');

/** Every handle of a fresh model of `robot`, in a mode, with the geometry locked or not. */
function specs<M extends RobotModel>(robot: RobotDeclaration<M>, mode: 'fk' | 'ik', locked = false): { model: M; byName: Map<string, HandleSpec> } {
  const model = robot.createModel();
  model.setMode(mode);
  const options = { text, geometryLocked: () => locked, onDrag: () => undefined };
  return { model, byName: new Map(robot.handles.map((row) => [row.name, handleSpec(row, model, options)])) };
}
const roles = (byName: Map<string, HandleSpec>): Record<string, string> => Object.fromEntries([...byName].map(([name, s]) => [name, s.role()]));

describe('the five-bar rows of DESIGN.md §5', () => {
  test('roles in forward and inverse mode', () => {
    expect(roles(specs(fiveBarRobot, 'fk').byName)).toEqual({ θ1: 'drag', θ2: 'drag', P: 'tap', A2: 'drag', B1: 'drag', B2: 'drag', θ1θ2: 'drag' });
    expect(roles(specs(fiveBarRobot, 'ik').byName)).toEqual({ θ1: 'tap', θ2: 'tap', P: 'drag', A2: 'drag', B1: 'drag', B2: 'drag', θ1θ2: 'inactive' });
  });
  test('lock=geometry makes the magenta handles inactive, and only them', () => {
    const { byName } = specs(fiveBarRobot, 'fk', true);
    expect(roles(byName)).toEqual({ θ1: 'drag', θ2: 'drag', P: 'tap', A2: 'inactive', B1: 'inactive', B2: 'inactive', θ1θ2: 'drag' });
    expect(byName.get('B1')?.hint()).toBe(text.hintDragGeometry);
  });
  test('forward: a crank drag points the crank at the pointer; a tap on P flips the assembly mode', () => {
    const { model, byName } = specs(fiveBarRobot, 'fk');
    byName.get('θ1')?.drag?.({ x: -0.3, y: 0.9 });
    expect(model.state.theta[0]).toBeCloseTo(Math.atan2(0.9, -0.3), 12);
    const before = model.state.assemblyMode;
    byName.get('P')?.tap?.();
    expect(model.state.assemblyMode).toBe(-before);
    // The P handle says why there is nothing to tap while the loop is open.
    model.setTheta(Math.PI, 0);
    expect(model.posture.closed).toBe(false);
    expect(byName.get('P')?.role()).toBe('inactive');
    expect(byName.get('P')?.hint()).toBe(text.hintNoAssemblyToFlip);
  });
  test('inverse: a drag of P sets the target, a tap on a crank flips its working mode, a drag of θ1θ2 does nothing', () => {
    const { model, byName } = specs(fiveBarRobot, 'ik');
    const p = model.state.target;
    byName.get('P')?.drag?.({ x: p.x + 0.05, y: p.y - 0.04 });
    expect(model.state.target).toEqual({ x: p.x + 0.05, y: p.y - 0.04 });
    const wm = model.state.workingModes;
    byName.get('θ2')?.tap?.();
    expect(model.state.workingModes).toEqual([wm[0], -wm[1]]);
    const theta = model.state.theta;
    byName.get('θ1θ2')?.drag?.({ x: 0.1, y: 0.2 });
    expect(model.state.theta).toEqual(theta);
    expect(byName.get('θ1θ2')?.hint()).toBe(model.posture.closed ? text.hintShowsSolution : text.hintNoSolution);
  });
});

describe('the 3RRR rows of DESIGN.md §5', () => {
  const roots = (role: string): Record<string, string> => Object.fromEntries([1, 2, 3, 4, 5, 6].map((n) => [`root${n}`, role]));
  const geometry = (role: string): Record<string, string> => Object.fromEntries(['Q', 'R', 'D', 'E', 'F', 'A'].map((n) => [n, role]));
  test('roles in forward and inverse mode (the roots: tap in forward mode, their panel hidden in inverse mode)', () => {
    expect(roles(specs(threeRRRRobot, 'fk').byName)).toEqual({ θ1: 'drag', θ2: 'drag', θ3: 'drag', G: 'inactive', B: 'inactive', ...geometry('drag'), ...roots('tap') });
    expect(roles(specs(threeRRRRobot, 'ik').byName)).toEqual({ θ1: 'tap', θ2: 'tap', θ3: 'tap', G: 'drag', B: 'drag', ...geometry('drag'), ...roots('inactive') });
    expect(roles(specs(threeRRRRobot, 'ik', true).byName)).toEqual({ θ1: 'tap', θ2: 'tap', θ3: 'tap', G: 'drag', B: 'drag', ...geometry('inactive'), ...roots('inactive') });
  });
  test('G and B say, in forward mode, that they move with the platform; roots take no drag and report none', () => {
    const { byName } = specs(threeRRRRobot, 'fk');
    expect(byName.get('G')?.hint()).toBe('Moves with the platform (drag it in inverse kinematics).');
    expect(byName.get('root1')?.kind).toBe('root');
    expect(byName.get('root1')?.dragState).toBeUndefined();
    expect(byName.get('θ1')?.dragState).toBeTypeOf('function');
  });
  test('inverse: a drag of G translates the platform (φ kept), a tap on a crank flips its working mode', () => {
    const { model, byName } = specs(threeRRRRobot, 'ik');
    const t = model.state.target;
    byName.get('G')?.drag?.({ x: t.x + 0.03, y: t.y + 0.02 });
    expect(model.state.target).toEqual({ x: t.x + 0.03, y: t.y + 0.02, phi: t.phi });
    const wm = model.state.workingModes;
    byName.get('θ3')?.tap?.();
    expect(model.state.workingModes).toEqual([wm[0], wm[1], -wm[2]]);
  });
  test('forward: a tap on another root chooses it', () => {
    const { model, byName } = specs(threeRRRRobot, 'fk');
    const other = model.roots.find((r) => r.slot !== model.chosenSlot);
    expect(other).toBeDefined();
    byName.get(`root${(other?.slot ?? 0) + 1}`)?.tap?.();
    expect(model.chosenSlot).toBe(other?.slot);
  });
});
