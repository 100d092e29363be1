import { PRESET_IDS, type PresetId } from '../../state/presetIds';
import { button } from '../dom';
import type { Localizer } from '../strings';
import { PopupMenu } from './PopupMenu';

/** The examples' list that drops down from the toolbar (key X): one entry per example, by its title. */
export class ExamplesMenu {
  private readonly menu: PopupMenu;

  constructor(parent: HTMLElement, localizer: Localizer, open: (id: PresetId) => void) {
    this.menu = new PopupMenu(parent, 'examples-menu');
    const items = PRESET_IDS.map((id) => {
      const b = button('popup-item', () => open(id));
      b.dataset.preset = id;
      return b;
    });
    this.menu.setItems(items);
    localizer.bind(() => items.forEach((b, i) => (b.textContent = localizer.t(`preset.${PRESET_IDS[i]}.title`))));
  }

  /** Opens under `anchor` (the toolbar's Examples button, or the ⋯ button when Examples is under it), or closes. */
  toggle(anchor: HTMLElement): void {
    this.menu.toggle(anchor);
  }
}
