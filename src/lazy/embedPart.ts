// Lazy part: the postMessage bridge to a course page, loaded only when the lab runs in a frame (a page of its own has no parent to talk to).
export { EmbedBridge } from '../view/embedBridge';
