import { PRESETS, type PresetId } from '../../state/presets';
import { button } from '../dom';
import type { Localizer } from '../strings';
import { PopupMenu } from './PopupMenu';

/** The examples' list that drops down from the toolbar (key X): one entry per example, by its title. */
export class ExamplesMenu {
  private readonly menu: PopupMenu;

  constructor(parent: HTMLElement, localizer: Localizer, open: (id: PresetId) => void) {
    this.menu = new PopupMenu(parent, 'examples-menu');
    const items = PRESETS.map((p) => {
      const b = button('popup-item', () => open(p.id));
      b.dataset.preset = p.id;
      return b;
    });
    this.menu.setItems(items);
    localizer.bind(() => items.forEach((b, i) => (b.textContent = localizer.t(`preset.${PRESETS[i].id}.title`))));
  }

  /** Opens under `anchor` (the toolbar's Examples button, or the ⋯ button when Examples is under it), or closes. */
  toggle(anchor: HTMLElement): void {
    this.menu.toggle(anchor);
  }
}
