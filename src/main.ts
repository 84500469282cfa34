// Entry point: builds the page shell, restores the lab state from the URL, and keeps the URL following the user's changes.
import './view/styles.css';
import { en } from './i18n/en';
import { FiveBarModel } from './model/FiveBarModel';
import { fiveBarQuery, parseFiveBarQuery } from './model/fiveBarQuery';
import { FIVE_BAR_DEFAULT } from './model/FiveBarModel';
import { FiveBarLab } from './view/fiveBar/FiveBarLab';
import { AppShell } from './view/AppShell';
import { onFrameWork } from './view/frameScheduler';

const text = en;
const params = new URLSearchParams(window.location.search);

const restored = parseFiveBarQuery(params, FIVE_BAR_DEFAULT);
const model = new FiveBarModel(restored.state);

let urlTimer: number | undefined;
/** replaceState is throttled: browsers warn when a page rewrites its URL on every frame of a drag. */
function scheduleUrl(): void {
  if (urlTimer !== undefined) return;
  urlTimer = window.setTimeout(() => {
    urlTimer = undefined;
    const query = fiveBarQuery(model.state, model.posture.theta);
    if (`?${query}` !== window.location.search) window.history.replaceState(null, '', `?${query}${window.location.hash}`);
  }, 200);
}

const lab = new FiveBarLab(model, text, { locale: 'en', geometryLocked: false, onStateChange: scheduleUrl });
const shell = new AppShell(text);
shell.mount(document.getElementById('app') ?? document.body, lab.element);
if (restored.notices.length > 0) shell.showNotices(restored.notices);

// ?bench collects each frame's main-thread work for `npm run bench:browser`.
if (params.has('bench')) {
  const frames: number[] = [];
  (window as unknown as { __frameWork: number[] }).__frameWork = frames;
  onFrameWork((ms) => frames.push(ms));
}
