// Lazy part: the 3RRR robot (issue 21 §3), loaded when a link or the switcher first opens it — its declaration, model, views, words and styles; the page's own modules come through the robot kit.
import { injectLegsTriangleStyles } from '../../view/legsTriangle/legsTriangleStyles';

export { threeRRRRobot } from './ThreeRRRRobot';

injectLegsTriangleStyles();
