// The registry: every robot of the lab, its switcher label and how to load its declaration (the only file that names them all).
import type { MessageKey } from '../i18n/en';
import { loadPart } from '../view/lazyParts';
import { someRobot, type RobotId, type SomeRobot } from '../view/robot';
import { fiveBarRobot } from './fiveBar/FiveBarRobot';

export type RobotEntry = {
  readonly id: RobotId;
  /** The switcher's label (a word of the page's catalogue: the switcher shows every robot before any is loaded). */
  readonly label: MessageKey;
  /** The declaration: at once for a robot in the first load, else its lazy part (a classic script, precached for offline). */
  readonly load: () => Promise<SomeRobot>;
};

/** In switcher order; the first is the page's default robot, and the only one in the first load. */
export const ROBOTS: readonly RobotEntry[] = [
  { id: 'five-bar', label: 'fiveBar', load: () => Promise.resolve(someRobot(fiveBarRobot)) },
  { id: '3rrr', label: 'threeRRR', load: () => loadPart('threeRRR').then((part) => someRobot(part.threeRRRRobot)) },
  { id: '3rpr', label: 'threeRPR', load: () => loadPart('threeRPR').then((part) => someRobot(part.threeRPRRobot)) },
];
