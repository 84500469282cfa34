// Each robot's declaration against its own model and link keys: its geometry and inputs are link keys, its presets close and keep their ids, and its link is read back to the same link.
import { describe, expect, test } from 'vitest';
import { catalogue } from '../../src/i18n';
import { ROBOTS } from '../../src/robots';
import { fiveBarRobot } from '../../src/robots/fiveBar/FiveBarRobot';
import { threeRRRRobot } from '../../src/robots/threeRRR/ThreeRRRRobot';
import { threeRPRRobot } from '../../src/robots/threeRPR/ThreeRPRRobot';
import type { RobotDeclaration, RobotModel } from '../../src/view/robot';

const text = catalogue('en');

function checks<M extends RobotModel>(robot: RobotDeclaration<M>): void {
  test('its design keys and every mode\'s inputs are keys of its link, and its link names the robot', () => {
    for (const key of [...robot.geometry.map((g) => g.key), ...robot.inputs.fk.map((i) => i.key), ...robot.inputs.ik.map((i) => i.key)]) {
      expect(robot.query.keys).toContain(key);
    }
    expect(new URLSearchParams(robot.query.write(robot.createModel())).get('robot')).toBe(robot.id);
  });
  test('every preset is a closed design with a name; the first is the default', () => {
    expect(robot.presets[0]?.id).toBe('default');
    for (const preset of robot.presets) {
      const model = robot.createModel(preset.state);
      expect(robot.closed(model), preset.id).toBe(true);
      expect(preset.label(text).length).toBeGreaterThan(0);
    }
  });
  /** The link of a fresh model that read `link`. */
  const reread = (link: string): string => {
    const fresh = robot.createModel();
    const read = robot.query.read(new URLSearchParams(link), fresh);
    expect(read.notices).toEqual([]);
    read.apply();
    return robot.query.write(fresh);
  };
  test.each(['fk', 'ik'] as const)('a link written in %s mode, read into a fresh model, writes it again: the same keys and values to the link\'s rounding, then exactly', (mode) => {
    for (const preset of robot.presets) {
      const model = robot.createModel(preset.state);
      model.setMode(mode);
      const link = robot.query.write(model);
      const again = reread(link);
      const a = new URLSearchParams(link);
      const b = new URLSearchParams(again);
      expect([...b.keys()]).toEqual([...a.keys()]);
      for (const [key, value] of a) {
        const n = Number(value);
        if (Number.isFinite(n)) expect(Number(b.get(key)), `${preset.id} ${key}`).toBeCloseTo(n, 6);
        else expect(b.get(key), `${preset.id} ${key}`).toBe(value);
      }
      // Once rounded, a link is a fixed point.
      expect(reread(again)).toBe(again);
    }
  });
  test('a refused value is named and leaves the rest of the link applied', () => {
    const model = robot.createModel();
    const key = robot.geometry.find((g) => g.kind === 'length')?.key ?? '';
    const read = robot.query.read(new URLSearchParams(`${key}=-1&mode=ik`), model);
    expect(read.notices.map((n) => n.id)).toEqual(['noticeOutOfRange']);
    expect(read.state.mode).toBe('ik');
    expect(read.state.geometry[key]).toBe(model.state.geometry[key]);
  });
}

describe('five-bar', () => {
  checks(fiveBarRobot);
});
describe('3RRR', () => {
  checks(threeRRRRobot);
});
describe('3-RPR', () => {
  checks(threeRPRRobot);
});

describe('the registry', () => {
  test('lists each robot once, the five-bar first (the first load), and loads the five-bar at once', async () => {
    expect(ROBOTS.map((r) => r.id)).toEqual(['five-bar', '3rrr', '3rpr']);
    const five = await ROBOTS[0]?.load();
    expect(five?.use((d) => d.id)).toBe('five-bar');
    expect(five?.use((d) => d.query.keys)).toEqual(fiveBarRobot.query.keys);
  });
});
