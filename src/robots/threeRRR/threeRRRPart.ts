// Lazy part: the 3RRR robot (issue 21 §3), loaded when a link or the switcher first opens it — its declaration, model, views, words and styles; the page's own modules come through the robot kit.
import styles from './view/threeRRR.css?inline';

export { threeRRRRobot } from './ThreeRRRRobot';

// After the page's styles, so its rules read as they did in one sheet (each 3RRR rule after the shared ones it refines).
const sheet = document.createElement('style');
sheet.textContent = styles;
document.head.append(sheet);
