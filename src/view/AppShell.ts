// The page around a lab: title bar and a dismissable notice for values refused from the link.
import { fill, type Catalogue } from '../i18n/en';

export class AppShell {
  private readonly root: HTMLElement;
  private readonly notices: HTMLElement;

  constructor(private readonly text: Catalogue) {
    this.root = document.createElement('div');
    this.root.className = 'app';
    const header = document.createElement('header');
    header.className = 'app-header';
    const title = document.createElement('h1');
    title.innerHTML = '';
    const name = document.createElement('span');
    name.className = 'app-name';
    name.textContent = text.appTitle;
    const subtitle = document.createElement('span');
    subtitle.className = 'app-subtitle';
    subtitle.textContent = text.appSubtitle;
    title.append(name, subtitle);
    header.append(title);
    this.notices = document.createElement('div');
    this.notices.className = 'app-notices';
    this.notices.setAttribute('role', 'alert');
    this.notices.hidden = true;
    this.root.append(header, this.notices);
  }

  mount(container: HTMLElement, lab: HTMLElement): void {
    const main = document.createElement('main');
    main.className = 'app-main';
    main.append(lab);
    this.root.append(main);
    container.replaceChildren(this.root);
  }

  showNotices(list: readonly string[]): void {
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
}
