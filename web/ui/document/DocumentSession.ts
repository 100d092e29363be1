import type { Stage } from '../../scene/Stage';
import { AddressBar, documentUrl } from '../../state/persistence/AddressBar';
import { Autosave } from '../../state/persistence/Autosave';
import { decodeHash } from '../../state/persistence/DocumentCodec';
import { fromSavedDocument, sceneOf, toSavedDocument, workKey, type DocumentScene } from '../../state/persistence/documentIo';
import type { Note } from '../../state/persistence/documentReasons';
import type { SavedDocument } from '../../state/persistence/savedDocument';
import type { DocumentStore } from '../../state/document/DocumentStore';
import { Emitter } from '../../state/Emitter';
import type { Playback } from '../../state/Playback';
import { slotKey, type Slot, type SlotStorage, type StorageProblem } from '../../state/persistence/SlotStorage';
import { recordStart, type StartDocument } from '../../state/persistence/startDocument';
import type { TabMemory } from '../../state/persistence/TabMemory';
import type { UndoHistory } from '../../state/document/UndoHistory';
import { documentErrorText, notesText } from '../documentMessages';
import { DOCUMENT_FILE_NAME, downloadDocument, readDocumentFile, sortFiles } from './DocumentFileIo';
import { readCamera, writeCamera } from '../../scene/stageCamera';
import type { Localizer } from '../strings';
import type { Toast } from '../Toast';

/** The built-in model shown at the start. */
export const DEFAULT_MODEL = 'airplane';

export interface SessionDeps {
  readonly store: DocumentStore;
  readonly history: UndoHistory;
  readonly playback: Playback;
  readonly toast: Toast;
  readonly localizer: Localizer;
  readonly storage: SlotStorage;
  /** What this tab worked on (sessionStorage), for a reload. */
  readonly tab: TabMemory;
  /** When the animation starts (the playhead goes there in an opened document). */
  readonly startTime: () => number;
}

/** What the session needs of the 3D view, once its code has come. */
export interface SessionView {
  readonly stage: Stage;
  /** Shows the built-in model `name`; false when there is none of that name. */
  showBuiltinModel(name: string): boolean;
}

/**
 * The document's life beyond the editor: autosave to its slot, the address bar, links opened at
 * the start or later, "Back to my work", .json files, and the camera and model that travel with it.
 */
export class DocumentSession {
  private slot: Slot;
  /** The built-in model shown, or null for one from the user's files. */
  private model: string | null = DEFAULT_MODEL;
  private readonly autosave: Autosave;
  private readonly address: AddressBar;
  private readonly slotChanges = new Emitter<void>();

  /** The 3D view, once attached; until then the start document's camera is the one saved. */
  private view: SessionView | null = null;

  constructor(private readonly d: SessionDeps, private readonly start: StartDocument) {
    this.slot = start.slot;
    this.autosave = new Autosave(d.storage, d.tab, () => ({ slot: this.slot, document: this.current }), (p) => this.reportStorage(p));
    this.address = new AddressBar(() => this.current);
    this.reportStart(start);
    d.store.subscribe((change) => change.transient || this.changed());
    // Nothing pending is lost when the tab is closed, reloaded or sent to the background.
    window.addEventListener('pagehide', () => this.flush());
    document.addEventListener('visibilitychange', () => document.visibilityState === 'hidden' && this.flush());
    recordStart(d.storage, d.tab, start);
  }

  /**
   * The 3D view has come: the start document's camera and model go in place, the orbit's moves are saved, and
   * links typed into the address open from now on.
   */
  attach(view: SessionView): void {
    this.view = view;
    if (this.start.document) this.showScene(sceneOf(this.start.document));
    view.stage.orbit.addEventListener('change', () => view.stage.cameraByApp || this.changed());
    window.addEventListener('hashchange', () => this.followAddress());
    // The address follows the start document once the page is up (encoding it is no work for the first frame),
    // with the camera the start framed; a reload or a close before then writes it at once (flush above).
    this.address.schedule();
    if (this.start.openedLink) this.autosave.saveNow();
  }

  /** The document as saved and shared: the editor's document with the camera and the built-in model. */
  get current(): SavedDocument {
    return toSavedDocument(this.d.store.document, this.scene());
  }

  /** True while a document opened from a link is shown and the user's own work waits in its slot. */
  get canGoBack(): boolean {
    return this.slot === 'link' && this.d.storage.has('mine');
  }

  /** True when the shown model came from the user's files (so it is not in links and files). */
  get modelLeftOut(): boolean {
    return this.model === null;
  }

  /** Listens to switches between the user's work and a linked document. */
  onSlotChanged(listener: () => void): () => void {
    return this.slotChanges.on(listener);
  }

  /** The link to the current document (the address bar is brought up to date too). */
  shareUrl(): string {
    this.address.writeNow();
    return documentUrl(location.href, this.current);
  }

  /** The address of the embeddable player of the current document, with the player's `query` ('?embed…'). */
  embedUrl(query: string): string {
    return documentUrl(location.href, this.current, query);
  }

  /** Notes which model is shown (the user loaded an OBJ: null, or went back to a built-in one). */
  modelShown(name: string | null): void {
    this.model = name;
    this.changed();
  }

  /** Shows the user's own work again, leaving the linked document in its slot. */
  backToMine(): void {
    this.flush();
    const read = this.d.storage.read('mine');
    if (read.kind !== 'ok') {
      const reason = read.kind === 'damaged' ? documentErrorText(this.d.localizer, read.error) : '';
      this.d.toast.show(read.kind === 'damaged' ? this.d.localizer.t('back.failed', { reason }) : this.d.localizer.t('back.missing'), 'error');
      return;
    }
    if (this.switchTo('mine', read.document, read.notes)) this.d.toast.show(this.d.localizer.t('back.done'), 'info');
  }

  /** Offers the current document as a .json download. */
  saveFile(): void {
    downloadDocument(this.current);
    this.d.toast.show(this.d.localizer.t('file.saved', { name: DOCUMENT_FILE_NAME }), 'info');
  }

  /** Opens a .json file in place of the current document (one undoable step); a bad file changes nothing. */
  async openFile(file: File): Promise<void> {
    const t = this.d.localizer.t.bind(this.d.localizer);
    const result = await readDocumentFile(file);
    if (!result.ok) {
      this.d.toast.show(t('file.refused', { name: file.name, reason: documentErrorText(this.d.localizer, result.error) }), 'error');
      return;
    }
    if (!this.d.store.apply({ type: 'replaceDocument', document: fromSavedDocument(result.document) })) return;
    this.showScene(sceneOf(result.document));
    this.d.playback.seek(this.d.startTime());
    this.d.toast.show(t('file.opened', { name: file.name }), 'info');
    this.showNotes(result.notes);
  }

  /** Opens the first document among dropped or picked `files`, and gives the rest to `openModel`. */
  async openFiles(files: readonly File[], openModel: (files: File[]) => void): Promise<void> {
    const { documents, models } = await sortFiles(files);
    if (documents.length > 0) await this.openFile(documents[0]);
    if (models.length > 0) openModel(models);
  }

  /** Writes the pending autosave and address now. */
  flush(): void {
    this.autosave.flush();
    this.address.flush();
  }

  private scene(): DocumentScene {
    const camera = this.view ? readCamera(this.view.stage) : this.start.document && sceneOf(this.start.document).camera;
    return { ...(camera && { camera }), ...(this.model !== null && { model: { kind: 'builtin' as const, name: this.model } }) };
  }

  /** The user changed the view without the orbit (frame all): saved like an orbit. */
  viewChanged(): void {
    this.changed();
  }

  private changed(): void {
    this.autosave.schedule();
    this.address.schedule();
  }

  private get attached(): SessionView {
    if (!this.view) throw new Error('the document session has no 3D view yet');
    return this.view;
  }

  /** Puts the camera and the model of an opened document in place (a document without them keeps the current ones). */
  private showScene(scene: DocumentScene): void {
    const view = this.attached;
    if (scene.camera) writeCamera(view.stage, scene.camera);
    const name = scene.model?.name;
    if (name === undefined || name === this.model) return;
    if (view.showBuiltinModel(name)) this.model = name;
    else this.d.toast.show(this.d.localizer.t('model.unknownBuiltin', { name }), 'info');
  }

  /** Shows `saved` as the document of `slot`, with a fresh undo history; false when the store refused it. */
  private switchTo(slot: Slot, saved: SavedDocument, notes: readonly Note[]): boolean {
    const previous = this.slot;
    this.slot = slot;
    if (!this.d.store.apply({ type: 'replaceDocument', document: fromSavedDocument(saved) })) {
      this.slot = previous;
      return false;
    }
    // Undo would otherwise carry one document's steps into the other's slot.
    this.d.history.clear();
    this.showScene(sceneOf(saved));
    this.d.playback.seek(this.d.startTime());
    this.autosave.saveNow();
    this.address.writeNow();
    this.showNotes(notes);
    this.slotChanges.emit();
    return true;
  }

  /** A link typed or followed into the address of the open page: opened as at the start. */
  private followAddress(): void {
    if (this.address.wrote(location.hash)) return;
    const result = decodeHash(location.hash);
    const t = this.d.localizer.t.bind(this.d.localizer);
    if (!result.ok) {
      if (!result.empty) this.d.toast.show(t('link.refusedKept', { reason: documentErrorText(this.d.localizer, result.error) }), 'error');
      this.address.writeNow();
      return;
    }
    if (workKey(result.document) === workKey(this.current)) {
      this.showScene(sceneOf(result.document));
      return;
    }
    this.flush();
    const slot: Slot = this.d.storage.has('mine') ? 'link' : 'mine';
    if (this.switchTo(slot, result.document, result.notes)) this.announceLink();
  }

  private reportStart(start: StartDocument): void {
    const t = this.d.localizer.t.bind(this.d.localizer);
    for (const problem of start.problems) {
      if (problem.kind === 'storageUnavailable') {
        this.reportStorage('unavailable');
        this.autosave.markReported('unavailable');
      } else if (problem.kind === 'linkRefused') {
        const reason = documentErrorText(this.d.localizer, problem.error);
        this.d.toast.show(t(start.document ? 'link.refusedKept' : 'link.refusedDefault', { reason }), 'error');
      } else {
        const reason = documentErrorText(this.d.localizer, problem.error);
        this.d.toast.show(t('storage.damaged', { slot: t(`slot.${problem.slot}`), reason, key: `${slotKey(problem.slot)}:damaged` }), 'error');
      }
    }
    if (start.openedLink) this.announceLink();
    this.showNotes(start.notes);
  }

  private announceLink(): void {
    this.d.toast.show(this.d.localizer.t(this.canGoBack ? 'link.opened' : 'link.openedFirst'), 'info');
  }

  private showNotes(notes: readonly Note[]): void {
    for (const text of notesText(this.d.localizer, notes)) this.d.toast.show(text, 'info');
  }

  private reportStorage(problem: StorageProblem): void {
    this.d.toast.show(this.d.localizer.t(problem === 'full' ? 'storage.full' : 'storage.unavailable'), 'error');
  }
}
