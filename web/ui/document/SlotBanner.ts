import { button, element } from '../dom';
import type { Localizer } from '../strings';

/**
 * A note that stays on screen while a document opened from a link is shown, with the way back to
 * the user's own work (which the link did not overwrite).
 */
export class SlotBanner {
  private readonly root = element('div', 'slot-banner');
  private readonly text = element('span', 'slot-banner-text');
  private readonly back: HTMLButtonElement;

  constructor(parent: HTMLElement, localizer: Localizer, backToMine: () => void) {
    this.back = button('slot-banner-back', backToMine);
    this.root.hidden = true;
    this.root.setAttribute('role', 'status');
    this.root.append(this.text, this.back);
    parent.append(this.root);
    localizer.bind(() => {
      this.text.textContent = localizer.t('banner.shared');
      this.back.textContent = localizer.t('banner.back');
    });
  }

  /** Shown while `shown` (a linked document is open and the user has work of their own). */
  setShown(shown: boolean): void {
    this.root.hidden = !shown;
  }
}
