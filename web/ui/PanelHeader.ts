import { button, element } from './dom';

/** A docked panel's title bar: its heading and a × that closes the panel, named for screen readers. */
export class PanelHeader {
  readonly root: HTMLElement;
  readonly heading: HTMLHeadingElement;
  private readonly close: HTMLButtonElement;

  /** `kind` names the classes: `${kind}-header`, `${kind}-title`, `${kind}-close`. */
  constructor(kind: string, onClose: () => void) {
    this.root = element('header', `${kind}-header`);
    this.heading = element('h2', `${kind}-title`);
    this.close = button(`${kind}-close`, onClose);
    this.close.textContent = '×';
    this.root.append(this.heading, this.close);
  }

  relabel(title: string, closeName: string): void {
    this.heading.textContent = title;
    this.close.title = closeName;
    this.close.setAttribute('aria-label', closeName);
  }
}
