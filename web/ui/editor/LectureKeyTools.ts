import type { Track } from '../../core/types';
import type { DocumentStore } from '../../state/document/DocumentStore';
import type { KeyCommands } from '../../state/document/KeyCommands';
import { element } from '../dom';
import type { Localizer } from '../strings';
import type { KeyFields } from './KeyFields';
import type { TcbFields } from './TcbFields';
import { errorDetail } from '../../core/errorDetail';
import { LazyChunk } from '../../core/LazyChunk';

export interface LectureKeyToolsDeps {
  readonly store: DocumentStore;
  readonly keys: KeyCommands;
  readonly localizer: Localizer;
  /** Where the C++ dialog goes (it is modal, over everything). */
  readonly app: HTMLElement;
  /** Puts the number fields' panel in the layout (docked with the other panels). */
  place(panel: HTMLElement): void;
  readonly selected: () => number | null;
  notify(text: string, kind: 'error' | 'info'): void;
}

/**
 * The lecture's key tools: the keys at t = 1, 2, …, n (one edit), the selected key's number fields, and the keys
 * for the C++ program. The fields' panel and the dialog are fetched on first use (the editor's first load does
 * not grow); the panel's element is here from the start, so it can be placed before its code arrives.
 */
export class LectureKeyTools {
  /** The number fields' panel (hidden until opened). */
  readonly fieldsElement = element('aside', 'key-fields');
  /** The number fields and, under them, the selected key's TCB values (shown with 'tcb' tangents). */
  private readonly fields = new LazyChunk(() => this.makeFields(), (error) => {
    this.wantFields = false;
    this.failed(error);
  });
  private readonly dialog = new LazyChunk(
    () => import('../homework/CppExportDialog').then(({ CppExportDialog }) => new CppExportDialog(this.deps.app, this.deps.localizer)),
    (error) => this.failed(error),
  );
  private wantFields = false;

  constructor(private readonly deps: LectureKeyToolsDeps) {
    this.fieldsElement.hidden = true;
    deps.place(this.fieldsElement);
  }

  get fieldsOpen(): boolean {
    return this.wantFields;
  }

  /** True while the C++ dialog is open (the app's keys wait). */
  get dialogOpen(): boolean {
    return this.dialog.loaded?.isOpen ?? false;
  }

  lectureTimes(): void {
    const n = this.deps.store.document.track.keys.length;
    if (this.deps.keys.retimeToLecture()) this.deps.notify(this.deps.localizer.t('notice.lectureTimes', { n }), 'info');
  }

  /** Opens or closes the number fields; opened from the keyboard, the first field takes the focus. */
  toggleFields(): void {
    this.setFieldsOpen(!this.wantFields, true);
  }

  setFieldsOpen(open: boolean, focus = false): void {
    this.wantFields = open;
    if (!open) {
      this.fields.loaded?.keys.setOpen(false);
      return;
    }
    void this.fields.load().then((fields) => {
      if (!fields || !this.wantFields) return;
      this.show(this.deps.store.document.track, this.deps.selected());
      fields.keys.setOpen(true);
      if (focus) fields.keys.focusFirst();
    });
  }

  /** Follows the document and the selection (every change, a drag's steps too). */
  show(track: Track, selected: number | null): void {
    const fields = this.fields.loaded;
    fields?.keys.show(track, selected);
    fields?.tcb.show(track, selected);
  }

  openCppExport(): void {
    void this.dialog.load().then((dialog) => dialog?.open(this.deps.store.document.track));
  }

  private async makeFields(): Promise<{ keys: KeyFields; tcb: TcbFields }> {
    const { store, localizer } = this.deps;
    const [{ KeyFields }, { TcbFields }] = await Promise.all([import('./KeyFields'), import('./TcbFields')]);
    const keys = new KeyFields(this.fieldsElement, localizer, { edit: (edit) => store.apply(edit), close: () => this.setFieldsOpen(false) });
    const tcb = new TcbFields(localizer, store);
    this.fieldsElement.append(tcb.root);
    return { keys, tcb };
  }

  /** A fetch failed (offline, a new version on the server): say so; the next try fetches again. */
  private failed(error: unknown): void {
    this.deps.notify(this.deps.localizer.t('keyTools.loadFailed', { detail: errorDetail(error) }), 'error');
  }
}
