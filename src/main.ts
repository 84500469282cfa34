// Entry point: builds the page shell with its labs, restores the state from the URL, and keeps the URL following the user's changes.
import './view/styles.css';
import { en } from './i18n/en';
import { FiveBarModel } from './model/FiveBarModel';
import { ThreeRRRModel } from './model/ThreeRRRModel';
import { AppShell, type LabFactory } from './view/AppShell';
import { FiveBarLab } from './view/fiveBar/FiveBarLab';
import { ThreeRRRLab } from './view/threeRRR/ThreeRRRLab';
import { onFrameWork } from './view/frameScheduler';
import type { RobotId } from './view/LabController';

const text = en;
const params = new URLSearchParams(window.location.search);
const locale = 'en';

let urlTimer: number | undefined;
/** replaceState is throttled: browsers warn when a page rewrites its URL on every frame of a drag. */
function scheduleUrl(): void {
  if (urlTimer !== undefined) return;
  urlTimer = window.setTimeout(() => {
    urlTimer = undefined;
    const lab = shell.active;
    if (!lab) return;
    const query = `?${lab.query()}`;
    if (query !== window.location.search) window.history.replaceState(null, '', `${query}${window.location.hash}`);
  }, 200);
}

const factories: LabFactory[] = [
  {
    robot: 'five-bar',
    label: text.fiveBar,
    create: () => new FiveBarLab(new FiveBarModel(), text, { locale, geometryLocked: false, onStateChange: scheduleUrl }),
  },
  {
    robot: '3rrr',
    label: text.threeRRR,
    create: () => new ThreeRRRLab(new ThreeRRRModel(), text, { locale, geometryLocked: false, onStateChange: scheduleUrl }),
  },
];

const shell = new AppShell(text, factories, () => {
  scheduleUrl();
});
shell.mount(document.getElementById('app') ?? document.body);

const requested = params.get('robot');
const known = factories.some((f) => f.robot === requested);
const lab = shell.show(known ? (requested as RobotId) : 'five-bar');
const notices = requested !== null && !known ? [`robot=${requested} is not a robot of this lab (five-bar${factories.length > 1 ? ', 3rrr' : ''})`] : [];
shell.showNotices([...notices, ...lab.applyQuery(params)]);

// ?bench collects each frame's main-thread work for `npm run bench:browser`.
if (params.has('bench')) {
  const frames: number[] = [];
  (window as unknown as { __frameWork: number[] }).__frameWork = frames;
  onFrameWork((ms) => frames.push(ms));
}
