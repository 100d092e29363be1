import type { DocumentChange, DocumentStore } from './DocumentStore';
import { Emitter } from '../Emitter';
import type { StudioDocument } from './StudioDocument';

/** How many steps back the history reaches (documents share their unchanged parts, so steps are small). */
export const UNDO_LIMIT = 200;

/** Two documents with the same content (store documents are canonical plain data, in a fixed field order). */
function sameContent(a: StudioDocument, b: StudioDocument): boolean {
  return a === b || JSON.stringify(a) === JSON.stringify(b);
}

/**
 * Undo and redo over the store's committed changes: every edit is a step, a continuous edit (a
 * gizmo or timeline drag) is one step, a cancelled drag and an edit that changes nothing are none.
 * Undo puts an earlier document back through the store, so it is validated and shown like any edit.
 */
export class UndoHistory {
  private past: StudioDocument[] = [];
  private future: StudioDocument[] = [];
  /** The document after the last committed change, as this history knows it. */
  private committed: StudioDocument;
  private restoring = false;
  private readonly changes = new Emitter<void>();

  constructor(private readonly store: DocumentStore, private readonly limit = UNDO_LIMIT) {
    this.committed = store.document;
    store.subscribe((change) => this.record(change));
  }

  get canUndo(): boolean {
    return this.past.length > 0;
  }

  get canRedo(): boolean {
    return this.future.length > 0;
  }

  /** Goes one step back; false when there is none or a drag is in progress. */
  undo(): boolean {
    return this.step(this.past, this.future);
  }

  /** Goes one step forward again; false when there is none or a drag is in progress. */
  redo(): boolean {
    return this.step(this.future, this.past);
  }

  /** Forgets every step (another document was opened in place of this one). */
  clear(): void {
    this.past = [];
    this.future = [];
    this.committed = this.store.document;
    this.changes.emit();
  }

  /** Listens to changes of canUndo / canRedo. */
  subscribe(listener: () => void): () => void {
    return this.changes.on(listener);
  }

  private step(from: StudioDocument[], to: StudioDocument[]): boolean {
    if (this.store.previewing || from.length === 0) return false;
    const target = from.pop()!;
    const current = this.store.document;
    this.restoring = true;
    try {
      if (!this.store.apply({ type: 'replaceDocument', document: target })) {
        from.push(target);
        return false;
      }
    } finally {
      this.restoring = false;
    }
    to.push(current);
    this.committed = this.store.document;
    this.changes.emit();
    return true;
  }

  private record(change: DocumentChange<unknown>): void {
    if (change.transient || this.restoring) return;
    const before = this.committed;
    this.committed = change.document;
    // A cancelled drag comes back to the committed document; an edit may change nothing.
    if (sameContent(before, change.document)) return;
    this.past.push(before);
    if (this.past.length > this.limit) this.past.shift();
    this.future = [];
    this.changes.emit();
  }
}
