import type { Preferences } from '../../state/Preferences';
import { button, element } from '../dom';
import type { Localizer } from '../strings';

/**
 * One line for a first-time user under the toolbar: click (or tap) the ground to add a key. It goes for good
 * once a key is added that way or it is closed (a preference in localStorage).
 */
export class FirstUseHint {
  private readonly root = element('p', 'first-hint');
  private readonly text = element('span', 'first-hint-text');
  private readonly close: HTMLButtonElement;

  constructor(parent: HTMLElement, localizer: Localizer, private readonly prefs: Preferences) {
    this.close = button('first-hint-close', () => this.done());
    this.close.textContent = '×';
    this.root.append(this.text, this.close);
    this.root.setAttribute('role', 'note');
    parent.append(this.root);
    const touch = window.matchMedia('(pointer: coarse)').matches;
    localizer.bind(() => {
      this.text.textContent = localizer.t(touch ? 'hint.firstKeyTouch' : 'hint.firstKey');
      this.close.title = localizer.t('hint.close');
      this.close.setAttribute('aria-label', localizer.t('hint.close'));
    });
    this.root.hidden = prefs.value.hintDone;
  }

  /** The user added a key or closed the hint: it does not come back. */
  done(): void {
    this.root.hidden = true;
    this.prefs.set({ hintDone: true });
  }
}
