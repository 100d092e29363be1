import type GUI from 'lil-gui';
import type { Controller } from 'lil-gui';
import { PRESENT_SCALES, type Preferences, type Theme } from '../../state/Preferences';
import type { Localizer } from '../strings';

/** The settings panel's "Display" folder: presentation mode, its scale, the theme (preferences, not the document). */
export class DisplayMenu {
  private readonly params = { presenting: false, presentScale: 1.5, theme: 'dark' as Theme };
  private controllers: Controller[] = [];

  constructor(
    private readonly localizer: Localizer,
    private readonly prefs: Preferences,
    private readonly presentation: { readonly active: boolean; set(on: boolean): void },
  ) {
    prefs.subscribe(() => this.refresh());
  }

  /** Adds the folder to `gui` (on every rebuild of the menu). */
  build(gui: GUI): void {
    const t = this.localizer.t.bind(this.localizer);
    const folder = gui.addFolder(t('menu.display'));
    const blur = () => (document.activeElement as HTMLElement | null)?.blur?.();
    const themes: Record<string, Theme> = { [t('theme.dark')]: 'dark', [t('theme.light')]: 'light' };
    const scales = Object.fromEntries(PRESENT_SCALES.map((s) => [`${Math.round(s * 100)} %`, s]));
    this.controllers = [
      folder.add(this.params, 'presenting').name(t('menu.presenting')).onChange((on: boolean) => {
        this.presentation.set(on);
        blur();
      }),
      folder.add(this.params, 'presentScale', scales).name(t('menu.presentScale')).onChange((presentScale: number) => {
        this.prefs.set({ presentScale });
        blur();
      }),
      folder.add(this.params, 'theme', themes).name(t('menu.theme')).onChange((theme: Theme) => {
        this.prefs.set({ theme });
        blur();
      }),
    ];
    this.refresh();
  }

  /** Shows the current preferences and mode (without sending them back). */
  refresh(): void {
    Object.assign(this.params, { presenting: this.presentation.active, presentScale: this.prefs.value.presentScale, theme: this.prefs.value.theme });
    for (const c of this.controllers) c.updateDisplay();
  }
}
