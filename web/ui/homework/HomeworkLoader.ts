import type { StudioScene } from '../../scene/StudioScene';
import type { DocumentStore } from '../../state/document/DocumentStore';
import { element } from '../dom';
import type { Localizer } from '../strings';
import type { HomeworkSnapshot, InspectorSnapshot } from '../../app/hookSnapshots';
import type { HomeworkPanel } from './HomeworkPanel';
import type { InspectorPanel } from './InspectorPanel';
import { errorDetail } from '../../core/errorDetail';
import { LazyChunk } from '../../core/LazyChunk';
import { plotLibrary } from '../teaching/plotLibrary';

export interface HomeworkDeps {
  readonly store: DocumentStore;
  readonly scene: StudioScene;
  /** Puts the panels' column in the layout (beside the 3D view, with the other panels). */
  place(column: HTMLElement): void;
  readonly localizer: Localizer;
  notify(text: string, kind: 'error' | 'info'): void;
  /** Puts the playhead at `time` (a click on the error plot). */
  seek(time: number): void;
  /** Opens the keys for the C++ program (the first step of the check). */
  exportKeys(): void;
}

/** Files that are a program's output by their name; a file without an extension is read to see. */
const OUTPUT_NAME = /\.(txt|csv|dat|out)$/i;
const NO_EXTENSION = /^[^.]+$/;
const SNIFF_BYTES = 4096;

/** A panel fetched on first use, and whether it is meant to be open. */
interface Part<T> {
  open: boolean;
  readonly chunk: LazyChunk<T>;
}

/**
 * The report tools (the lecture's homework): the UpdateModelMat inspector (U) and the check of a program's output (Y).
 * Their code is fetched on first use, so the editor's first load does not grow; the switches and the routing of a
 * dropped output live here from the start.
 */
export class HomeworkLoader {
  private readonly column = element('div', 'homework-column');
  private readonly inspector = this.part(() => this.loadInspector());
  private readonly check = this.part(() => this.loadCheck());

  constructor(private readonly deps: HomeworkDeps) {
    this.column.hidden = true;
    deps.place(this.column);
  }

  get inspectorOpen(): boolean {
    return this.inspector.open;
  }

  get homeworkOpen(): boolean {
    return this.check.open;
  }

  /** True while a panel's code is on its way (or uPlot's, for the check's plots). */
  get loading(): boolean {
    return (this.inspector.open && this.inspector.chunk.loading) || (this.check.open && (this.check.chunk.loading || plotLibrary.loading));
  }

  toggleInspector(): void {
    this.inspector.open = !this.inspector.open;
    this.showColumn();
    void this.inspector.chunk.load().then((p) => {
      p?.setVisible(this.inspector.open);
      this.showColumn();
    });
  }

  toggleHomework(): void {
    this.setHomeworkOpen(!this.check.open);
  }

  /** Brings the open panels up to the document and the playhead; once per frame. */
  frame(time: number): void {
    const track = this.deps.store.document.track;
    this.inspector.chunk.loaded?.update(track, time);
    this.check.chunk.loaded?.frame(track, time);
  }

  /**
   * Takes the program outputs out of dropped or picked files (by name: .txt, .csv, .dat, .out; a file without an
   * extension by its content) and opens the first in the check; the rest go on to the document and model readers.
   */
  async claimOutputs(files: readonly File[]): Promise<File[]> {
    const isOutput = await Promise.all(files.map((f) => this.isOutput(f)));
    const outputs = files.filter((_, i) => isOutput[i]);
    if (outputs.length > 0) await this.openOutput(outputs[0]);
    return files.filter((_, i) => !isOutput[i]);
  }

  /** Opens `file` in the check panel (which opens unless the file is refused). */
  async openOutput(file: File): Promise<void> {
    const panel = await this.check.chunk.load();
    if (panel && (await panel.openFile(file))) void this.setHomeworkOpen(true);
  }

  inspectorSnapshot(): InspectorSnapshot | null {
    return this.inspector.chunk.loaded?.snapshot() ?? null;
  }

  homeworkSnapshot(): HomeworkSnapshot | null {
    return this.check.chunk.loaded?.snapshot() ?? null;
  }

  private setHomeworkOpen(open: boolean): Promise<HomeworkPanel | null> {
    this.check.open = open;
    this.showColumn();
    return this.check.chunk.load().then((p) => {
      p?.setVisible(this.check.open);
      this.showColumn();
      return p;
    });
  }

  /** The column is there while a panel is open (so a layout can tell). */
  private showColumn(): void {
    this.column.hidden = !(this.inspector.open || this.check.open);
  }

  private async isOutput(file: File): Promise<boolean> {
    if (OUTPUT_NAME.test(file.name)) return true;
    if (!NO_EXTENSION.test(file.name)) return false;
    try {
      const [{ looksLikeHomeworkOutput }, head] = await Promise.all([import('../../homework/outputParser'), file.slice(0, SNIFF_BYTES).text()]);
      return looksLikeHomeworkOutput(head);
    } catch {
      return false;
    }
  }

  private part<T>(make: () => Promise<T>): Part<T> {
    const part: Part<T> = {
      open: false,
      chunk: new LazyChunk(() => make().then((panel) => {
        this.deps.scene.stage.invalidate();
        return panel;
      }), (error) => {
        part.open = false;
        this.deps.notify(this.deps.localizer.t('homework.loadFailed', { detail: errorDetail(error) }), 'error');
      }),
    };
    return part;
  }

  private async loadInspector(): Promise<InspectorPanel> {
    const { InspectorPanel } = await import('./InspectorPanel');
    const panel = new InspectorPanel(this.column, {
      localizer: this.deps.localizer,
      close: () => this.toggleInspector(),
      notify: (text) => this.deps.notify(text, 'error'),
    });
    this.column.prepend(panel.root); // above the check, whichever came first
    return panel;
  }

  private async loadCheck(): Promise<HomeworkPanel> {
    const { HomeworkPanel } = await import('./HomeworkPanel');
    return new HomeworkPanel(this.column, { ...this.deps, close: () => this.toggleHomework() });
  }
}
