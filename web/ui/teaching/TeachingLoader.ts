import { LazyChunk } from '../../core/LazyChunk';
import { PRESET_IDS, type PresetId } from '../../state/presetIds';
import { TeachState, type TeachFields } from '../../state/TeachState';
import { element } from '../dom';
import type { TeachingSnapshot } from '../../app/hookSnapshots';
import type { TeachingDeps, TeachingViews } from './TeachingViews';
import { plotLibrary, plotLibraryFailed } from './plotLibrary';

export interface TeachingLoaderDeps extends Omit<TeachingDeps, 'state'> {
  /** The views' code, or the plots' (uPlot), could not be fetched (offline, a new version on the server): tell the user which. */
  loadFailed(error: unknown, what: 'views' | 'plots'): void;
}

const VIEWS_OFF: Partial<TeachFields> = { compare: false, plots: false, construction: false };

/**
 * The teaching views, fetched on first use: their code (KaTeX, uPlot, the panels, KaTeX's fonts) is most of the
 * app, and a page that never shows them must not pay for it. The switches live here from the start, so a key
 * pressed while the code is on its way counts; a "loading" line shows meanwhile. If the fetch fails the views
 * are switched off again and the next switch tries again.
 */
export class TeachingLoader {
  readonly state = new TeachState();
  private readonly views: LazyChunk<TeachingViews>;
  private readonly status = element('p', 'teach-loading');
  /** The example opened last (−1: none yet). */
  private presetIndex = -1;

  constructor(deps: TeachingLoaderDeps) {
    this.views = new LazyChunk(() => import('./TeachingViews').then(({ TeachingViews }) => {
      const views = new TeachingViews({ ...deps, state: this.state });
      deps.scene.stage.invalidate(); // draw them now, even when the playhead stands still
      return views;
    }), (error) => {
      this.state.set(VIEWS_OFF);
      deps.loadFailed(error, 'views');
    });
    plotLibraryFailed.on((error) => deps.loadFailed(error, 'plots'));
    this.status.setAttribute('role', 'status');
    this.status.hidden = true;
    deps.dock.info.append(this.status);
    deps.localizer.bind(() => (this.status.textContent = deps.localizer.t('teach.loading')));
    this.state.subscribe((fields) => {
      if (fields.compare || fields.plots || fields.construction) void this.load();
    });
  }

  /** True while the views' code is being fetched (or uPlot's, for a plot shown). */
  get loading(): boolean {
    return this.views.loading || plotLibrary.loading;
  }

  toggleCompare(): void {
    this.state.toggle('compare');
  }

  togglePlots(): void {
    this.state.toggle('plots');
  }

  toggleConstruction(): void {
    this.state.toggle('construction');
  }

  openPreset(id: PresetId): void {
    this.presetIndex = PRESET_IDS.indexOf(id);
    void this.load().then((views) => views?.openPreset(id));
  }

  /** Opens the next (1) or the previous (−1) example, round the list (a presenter's clicker: Page Down, Page Up). */
  stepPreset(step: 1 | -1): void {
    const n = PRESET_IDS.length;
    const next = this.presetIndex < 0 ? (step > 0 ? 0 : n - 1) : (this.presetIndex + step + n) % n;
    this.openPreset(PRESET_IDS[next]);
  }

  frame(time: number): void {
    this.views.loaded?.frame(time);
  }

  /** What the views show, or null before they were first opened. */
  snapshot(): TeachingSnapshot | null {
    return this.views.loaded?.snapshot() ?? null;
  }

  private load(): Promise<TeachingViews | null> {
    const views = this.views.load();
    if (this.views.loading && this.status.hidden) {
      this.status.hidden = false;
      void views.then(() => (this.status.hidden = true));
    }
    return views;
  }
}
