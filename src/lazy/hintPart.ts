// Lazy part: the first-visit hint in p1 (issue 20 §4), its words and its storage, loaded in idle time after the first frame.
export { createFirstHint } from '../view/FirstHint';
