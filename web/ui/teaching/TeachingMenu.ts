import type GUI from 'lil-gui';
import type { Controller } from 'lil-gui';
import { PRESET_IDS, type PresetId } from '../../state/presetIds';
import type { TeachFields } from '../../state/TeachState';
import type { Localizer } from '../strings';

export interface TeachingMenuHandlers {
  set(patch: Partial<TeachFields>): void;
  openPreset(id: PresetId): void;
}

/** The settings panel's "Teaching" folder: the three views' switches and one button per example. */
export class TeachingMenu {
  private readonly params = { compare: false, plots: false, construction: false };
  private controllers: Controller[] = [];

  constructor(private readonly localizer: Localizer, private readonly handlers: TeachingMenuHandlers) {}

  /** Adds the folder to `gui` (called on every rebuild of the menu, e.g. after a language change). */
  build(gui: GUI): void {
    const t = this.localizer.t.bind(this.localizer);
    const folder = gui.addFolder(t('menu.teaching'));
    folder.domElement.classList.add('teaching-folder');
    const blur = () => (document.activeElement as HTMLElement | null)?.blur?.();
    this.controllers = (['compare', 'plots', 'construction'] as const).map((view) =>
      folder.add(this.params, view).name(t(`menu.${view}`)).onChange((on: boolean) => {
        this.handlers.set({ [view]: on });
        blur();
      }));
    const presets = folder.addFolder(t('menu.presets'));
    // A clicked button keeps the focus, and Space would open the example again instead of playing it.
    const actions = Object.fromEntries(PRESET_IDS.map((id) => [id, () => {
      blur();
      this.handlers.openPreset(id);
    }]));
    for (const id of PRESET_IDS) {
      const c = presets.add(actions, id).name(t(`preset.${id}.title`));
      c.domElement.dataset.preset = id;
    }
  }

  /** Shows the views' state (without sending it back). */
  setState(fields: TeachFields): void {
    Object.assign(this.params, { compare: fields.compare, plots: fields.plots, construction: fields.construction });
    for (const c of this.controllers) c.updateDisplay();
  }
}
