// Lazy part: the 3-RPR robot (issue 22), loaded when a link or the switcher first opens it — its declaration, model, views, words and styles (the legs-triangle labs', shared with the 3RRR); the page's own modules come through the robot kit.
import { injectLegsTriangleStyles } from '../../view/legsTriangle/legsTriangleStyles';

export { threeRPRRobot } from './ThreeRPRRobot';

injectLegsTriangleStyles();
