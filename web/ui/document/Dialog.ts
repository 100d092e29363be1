import { button, element } from '../dom';
import type { Localizer, StringId } from '../strings';
import './share.css';

/**
 * A modal dialog (the native <dialog>: focus stays inside, Esc closes) with a title and a close
 * button. Keys pressed inside do not reach the app's shortcuts (Delete there must not delete a key).
 */
export class Dialog {
  readonly root = element('dialog', 'kf-dialog');
  /** Where the content goes. */
  readonly body = element('div', 'kf-dialog-body');
  private readonly heading = element('h2', 'kf-dialog-title');
  private readonly closeButton = button('kf-dialog-close', () => this.close());

  constructor(parent: HTMLElement, localizer: Localizer, title: StringId, className: string) {
    this.root.classList.add(className);
    const header = element('div', 'kf-dialog-header');
    header.append(this.heading, this.closeButton);
    const panel = element('div', 'kf-dialog-panel');
    panel.append(header, this.body);
    this.root.append(panel);
    this.root.addEventListener('keydown', (e) => e.stopPropagation());
    // Esc closes through 'cancel'; the browser gives the focus back only later, and a key typed in between
    // would land on a field of the closed dialog (and the app's shortcuts would wait for it).
    this.root.addEventListener('cancel', () => this.releaseFocus());
    // A click on the backdrop lands on the <dialog> itself (the panel covers all of its box).
    this.root.addEventListener('click', (e) => e.target === this.root && this.close());
    parent.append(this.root);
    localizer.bind(() => {
      this.heading.textContent = localizer.t(title);
      this.closeButton.textContent = localizer.t('dialog.close');
    });
  }

  get isOpen(): boolean {
    return this.root.open;
  }

  open(): void {
    if (!this.root.open) this.root.showModal();
  }

  close(): void {
    this.releaseFocus();
    this.root.close();
  }

  /** Takes the focus out of the dialog at once. */
  private releaseFocus(): void {
    const focused = document.activeElement;
    if (focused instanceof HTMLElement && this.root.contains(focused)) focused.blur();
  }
}
