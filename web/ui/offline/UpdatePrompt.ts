import { button, element } from '../dom';
import type { Localizer } from '../strings';
import './offline.css';

/**
 * A small note that a new version is ready, with Reload and Later. Nothing reloads until Reload is pressed:
 * a teacher in the middle of a lecture chooses the moment.
 */
export class UpdatePrompt {
  private readonly root = element('section', 'update-prompt');
  private readonly text = element('p', 'update-text');
  private readonly reload: HTMLButtonElement;
  private readonly later: HTMLButtonElement;

  constructor(parent: HTMLElement, localizer: Localizer, onReload: () => void) {
    this.reload = button('update-reload', () => {
      this.reload.disabled = true;
      onReload();
    });
    this.later = button('update-later', () => this.root.remove());
    this.root.setAttribute('role', 'status');
    this.root.append(this.text, element('div', 'update-buttons'));
    this.root.lastElementChild!.append(this.reload, this.later);
    parent.append(this.root);
    localizer.bind(() => {
      this.root.setAttribute('aria-label', localizer.t('update.label'));
      this.text.textContent = localizer.t('update.ready');
      this.reload.textContent = localizer.t('update.reload');
      this.later.textContent = localizer.t('update.later');
    });
  }
}
