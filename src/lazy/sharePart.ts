// Lazy part: the Share dialog, loaded on the first tap on Share (it is not needed to study the robot).
export { ShareDialog } from '../view/ShareDialog';
