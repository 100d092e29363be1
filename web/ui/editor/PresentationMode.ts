import './theme.css';
import { Emitter } from '../../state/Emitter';
import type { Preferences, Theme } from '../../state/Preferences';
import type { PanelDock } from '../PanelDock';

/** The UI keeps at least this many of its own pixels across and down when scaled (a phone presents at 1×). */
const MIN_SCALED_WIDTH = 560;
const MIN_SCALED_HEIGHT = 520;

/** The scale presentation mode uses: the preferred one, as far as the window allows. */
export function uiScale(preferred: number, width: number, height: number): number {
  return Math.max(1, Math.min(preferred, width / MIN_SCALED_WIDTH, height / MIN_SCALED_HEIGHT));
}

/**
 * The looks a lecturer picks: presentation mode (the UI scaled by the preferred factor, key labels and
 * explanations at least 20 px, every line at least 4 px, the settings folded away) and the dark or light theme
 * (a preference of its own, in or out of presentation mode). The page's root carries `presenting`, `--ui-scale`
 * and `data-theme`; the styles do the rest, and the 3D view follows `onChange` (its colours, the lines' widths).
 */
export class PresentationMode {
  private presenting = false;
  private readonly changes = new Emitter<void>();

  constructor(
    private readonly prefs: Preferences,
    private readonly dock: PanelDock,
  ) {
    prefs.subscribe(() => this.apply());
    window.addEventListener('resize', () => this.presenting && this.apply());
    this.apply();
  }

  /** Listens to every change of the mode or the theme. */
  onChange(listener: () => void): void {
    this.changes.on(listener);
  }

  get active(): boolean {
    return this.presenting;
  }

  get theme(): Theme {
    return this.prefs.value.theme;
  }

  toggle(): void {
    this.set(!this.presenting);
  }

  set(on: boolean): void {
    if (on === this.presenting) return;
    this.presenting = on;
    if (on) this.dock.foldAll();
    this.apply();
  }

  private apply(): void {
    const root = document.documentElement;
    const { theme, presentScale } = this.prefs.value;
    root.classList.toggle('presenting', this.presenting);
    root.style.setProperty('--ui-scale', String(this.presenting ? uiScale(presentScale, innerWidth, innerHeight) : 1));
    root.dataset.theme = theme;
    root.style.colorScheme = theme;
    this.changes.emit();
  }
}
