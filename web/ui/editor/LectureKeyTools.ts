import type { Track } from '../../core/types';
import type { DocumentStore } from '../../state/document/DocumentStore';
import type { KeyCommands } from '../../state/document/KeyCommands';
import type { CppExportDialog } from '../homework/CppExportDialog';
import { element } from '../dom';
import type { Localizer } from '../strings';
import type { KeyFields } from './KeyFields';
import type { TcbFields } from './TcbFields';
import { errorDetail } from '../../core/errorDetail';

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
  private fields: KeyFields | null = null;
  /** The selected key's TCB values, under its number fields (shown with 'tcb' tangents). */
  private tcb: TcbFields | null = null;
  private fieldsPending: Promise<KeyFields | null> | null = null;
  private dialog: Promise<CppExportDialog | null> | null = null;
  private dialogShown: CppExportDialog | null = null;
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
    return this.dialogShown?.isOpen ?? false;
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
      this.fields?.setOpen(false);
      return;
    }
    void this.loadFields().then((fields) => {
      if (!fields || !this.wantFields) return;
      fields.show(this.deps.store.document.track, this.deps.selected());
      this.tcb?.show(this.deps.store.document.track, this.deps.selected());
      fields.setOpen(true);
      if (focus) fields.focusFirst();
    });
  }

  /** Follows the document and the selection (every change, a drag's steps too). */
  show(track: Track, selected: number | null): void {
    this.fields?.show(track, selected);
    this.tcb?.show(track, selected);
  }

  openCppExport(): void {
    this.dialog ??= import('../homework/CppExportDialog').then(
      ({ CppExportDialog }) => new CppExportDialog(this.deps.app, this.deps.localizer),
      (error: unknown) => this.failed(error, () => (this.dialog = null)),
    );
    void this.dialog.then((dialog) => {
      if (!dialog) return;
      this.dialogShown = dialog;
      dialog.open(this.deps.store.document.track);
    });
  }

  private loadFields(): Promise<KeyFields | null> {
    const { store, localizer } = this.deps;
    this.fieldsPending ??= Promise.all([import('./KeyFields'), import('./TcbFields')]).then(
      ([{ KeyFields }, { TcbFields }]) => {
        this.fields = new KeyFields(this.fieldsElement, localizer, { edit: (edit) => store.apply(edit), close: () => this.setFieldsOpen(false) });
        this.tcb = new TcbFields(localizer, store);
        this.fieldsElement.append(this.tcb.root);
        return this.fields;
      },
      (error: unknown) => this.failed(error, () => {
        this.fieldsPending = null;
        this.wantFields = false;
      }),
    );
    return this.fieldsPending;
  }

  /** A fetch failed (offline, a new version on the server): say so, and let the next try fetch again. */
  private failed(error: unknown, reset: () => void): null {
    reset();
    this.deps.notify(this.deps.localizer.t('keyTools.loadFailed', { detail: errorDetail(error) }), 'error');
    return null;
  }
}
