// Lazy part: the 3-RPR robot (issue 22), loaded when a link or the switcher first opens it — its declaration, model, views and words; the page's own modules come through the robot kit.
export { threeRPRRobot } from './ThreeRPRRobot';
