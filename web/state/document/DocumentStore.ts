import { applyEdit } from './applyEdit';
import { canonicalStudioDocument } from '../persistence/canonicalStudioDocument';
import type { Edit } from './Edit';
import { Emitter } from '../Emitter';
import type { StudioDocument } from './StudioDocument';

/** One change of the document, as listeners see it. */
export interface DocumentChange {
  /** The document before the change; for the end of a continuous edit, before its first preview. */
  readonly before: StudioDocument;
  readonly after: StudioDocument;
  readonly edit: Edit;
  /** True while a continuous edit (a drag) is in progress: an undo history skips these. */
  readonly transient: boolean;
}

/** An edit that was not applied, and why (EditRefused, or the validator's TrackError). */
export interface Refusal {
  readonly edit: Edit;
  readonly error: unknown;
}

/** Throws to refuse a candidate document (the app compiles the track here). */
export type DocumentValidator = (candidate: StudioDocument) => void;

/**
 * The one place that changes the document. `apply(edit)` makes one committed step; a drag calls
 * `preview(edit)` on every move and `commit()` (or `cancel()`) at the end, so that the whole drag
 * is one step for a history built on `DocumentChange.before` of the non-transient changes.
 * The document is always canonical (web/state/persistence/canonicalStudioDocument.ts).
 */
export class DocumentStore {
  private current: StudioDocument;
  /** The document before the first preview of the continuous edit in progress, if any. */
  private previewBase: StudioDocument | null = null;
  private lastPreview: Edit | null = null;
  private readonly changes = new Emitter<DocumentChange>();
  private readonly refusals = new Emitter<Refusal>();

  constructor(initial: StudioDocument, private readonly validate: DocumentValidator = () => {}) {
    const doc = canonicalStudioDocument(initial);
    validate(doc);
    this.current = doc;
  }

  get document(): StudioDocument {
    return this.current;
  }

  get previewing(): boolean {
    return this.previewBase !== null;
  }

  /** Applies `edit` as one committed step (ending a preview in progress first). Returns false when refused. */
  apply(edit: Edit): boolean {
    const before = this.previewBase ?? this.current;
    const next = this.attempt(edit);
    if (!next) return false;
    this.previewBase = null;
    this.lastPreview = null;
    this.set(next, { before, after: next, edit, transient: false });
    return true;
  }

  /** Applies `edit` as one moment of a continuous edit. Returns false when refused (the last good state stays). */
  preview(edit: Edit): boolean {
    const next = this.attempt(edit);
    if (!next) return false;
    this.previewBase ??= this.current;
    this.lastPreview = edit;
    this.set(next, { before: this.current, after: next, edit, transient: true });
    return true;
  }

  /** Ends the continuous edit, keeping its result as one step. */
  commit(): void {
    const base = this.previewBase;
    const edit = this.lastPreview;
    this.previewBase = null;
    this.lastPreview = null;
    if (base && edit) this.changes.emit({ before: base, after: this.current, edit, transient: false });
  }

  /** Ends the continuous edit, going back to the document before it. */
  cancel(): void {
    const base = this.previewBase;
    const edit = this.lastPreview;
    this.previewBase = null;
    this.lastPreview = null;
    if (!base || !edit) return;
    this.validate(base);
    this.set(base, { before: this.current, after: base, edit, transient: false });
  }

  /** Listens to every change; returns the function that stops it. */
  subscribe(listener: (change: DocumentChange) => void): () => void {
    return this.changes.on(listener);
  }

  /** Listens to refused edits. */
  onRefused(listener: (refusal: Refusal) => void): () => void {
    return this.refusals.on(listener);
  }

  private attempt(edit: Edit): StudioDocument | null {
    try {
      // Kept canonical (as a link or file stores it), so saving and opening change nothing the user sees.
      const next = canonicalStudioDocument(applyEdit(this.current, edit), this.current);
      this.validate(next);
      return next;
    } catch (error) {
      this.refusals.emit({ edit, error });
      return null;
    }
  }

  private set(next: StudioDocument, change: DocumentChange): void {
    this.current = next;
    this.changes.emit(change);
  }
}
