// The page around the labs: title bar, robot switcher (each lab keeps its own state), and a dismissable notice for values refused from the link.
import { fill, type Catalogue } from '../i18n/en';
import type { LabController, RobotId } from './LabController';

export type LabFactory = { robot: RobotId; label: string; create: () => LabController };

export class AppShell {
  readonly root: HTMLElement;
  private readonly notices: HTMLElement;
  private readonly main: HTMLElement;
  private readonly labs = new Map<RobotId, LabController>();
  private readonly switchInputs = new Map<RobotId, HTMLInputElement>();
  private current: LabController | null = null;

  constructor(
    private readonly text: Catalogue,
    private readonly factories: readonly LabFactory[],
    private readonly onSwitch: (lab: LabController) => void,
  ) {
    this.root = document.createElement('div');
    this.root.className = 'app';
    const header = document.createElement('header');
    header.className = 'app-header';
    const title = document.createElement('h1');
    const name = document.createElement('span');
    name.className = 'app-name';
    name.textContent = text.appTitle;
    const subtitle = document.createElement('span');
    subtitle.className = 'app-subtitle';
    subtitle.textContent = text.appSubtitle;
    title.append(name, subtitle);
    header.append(title, this.switcher());
    this.notices = document.createElement('div');
    this.notices.className = 'app-notices';
    this.notices.setAttribute('role', 'alert');
    this.notices.hidden = true;
    this.main = document.createElement('main');
    this.main.className = 'app-main';
    this.root.append(header, this.notices, this.main);
  }

  get active(): LabController | null {
    return this.current;
  }

  mount(container: HTMLElement): void {
    container.replaceChildren(this.root);
  }

  /** Shows the lab of `robot`, creating it the first time; the others stay, hidden, with their state. */
  show(robot: RobotId): LabController {
    let lab = this.labs.get(robot);
    if (!lab) {
      const factory = this.factories.find((f) => f.robot === robot) ?? this.factories[0];
      if (!factory) throw new Error('no lab registered');
      lab = factory.create();
      this.labs.set(factory.robot, lab);
      this.main.append(lab.element);
    }
    for (const other of this.labs.values()) other.element.hidden = other !== lab;
    const input = this.switchInputs.get(lab.robot);
    if (input) input.checked = true;
    if (this.current !== lab) {
      this.current = lab;
      this.onSwitch(lab);
    }
    return lab;
  }

  showNotices(list: readonly string[]): void {
    if (list.length === 0) return;
    this.notices.replaceChildren();
    const message = document.createElement('p');
    message.textContent = fill(this.text.urlIgnored, { list: list.join('; ') });
    const close = document.createElement('button');
    close.type = 'button';
    close.textContent = this.text.dismiss;
    close.addEventListener('click', () => {
      this.notices.hidden = true;
    });
    this.notices.append(message, close);
    this.notices.hidden = false;
  }

  private switcher(): HTMLElement {
    const group = document.createElement('fieldset');
    group.className = 'robot-switcher';
    const legend = document.createElement('legend');
    legend.textContent = this.text.robotSwitcher;
    group.append(legend);
    for (const f of this.factories) {
      const label = document.createElement('label');
      const input = document.createElement('input');
      input.type = 'radio';
      input.name = 'robot';
      input.value = f.robot;
      input.addEventListener('change', () => {
        if (input.checked) this.show(f.robot);
      });
      const span = document.createElement('span');
      span.textContent = f.label;
      label.append(input, span);
      group.append(label);
      this.switchInputs.set(f.robot, input);
    }
    if (this.factories.length < 2) group.hidden = true;
    return group;
  }
}
