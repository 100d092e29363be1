import { applyEdit } from './applyEdit';
import { canonicalStudioDocument } from '../persistence/canonicalStudioDocument';
import type { Edit } from './Edit';
import { Emitter } from '../Emitter';
import type { StudioDocument } from './StudioDocument';
import type { Track } from '../../core/types';

/**
 * What the store derives from a document's track (the app: the track compiled in the core), and how it
 * checks a candidate document. A check throws to refuse the candidate.
 */
export interface DocumentCompiler<C> {
  /** The whole check: the first document, a committed edit, the end of a drag. */
  check(candidate: StudioDocument): void;
  /** One step of a drag (`candidate` made from an accepted document by a preview edit): accepts exactly what `check` does. */
  checkStep(candidate: StudioDocument): void;
  /** Throws to refuse the track too. */
  compile(track: Track): C;
  /** `value` is no longer held by the store. */
  release(value: C): void;
}

/** One change of the document, as listeners see it. */
export interface DocumentChange<C> {
  readonly document: StudioDocument;
  /** What the compiler made of `document`'s track. */
  readonly compiled: C;
  /** True while a continuous edit (a drag) is in progress: an undo history skips these. */
  readonly transient: boolean;
}

/** An edit that was not applied, and why (EditRefused, UnsavableDocument, or the core's TrackError). */
export interface Refusal {
  readonly edit: Edit;
  readonly error: unknown;
}

/**
 * The one place that changes the document, and the one holder of what is compiled from it. `apply(edit)`
 * makes one committed step; a drag calls `preview(edit)` on every move and `commit()` (or `cancel()`) at
 * the end, so listeners see the whole drag end as one non-transient change. The document is always canonical
 * (web/state/persistence/canonicalStudioDocument.ts) and always passes the compiler's whole check: a drag
 * step is checked by the compiler's fast step check, and its end by the whole check again.
 */
export class DocumentStore<out C = unknown> {
  private current: StudioDocument;
  private currentCompiled: C;
  /** The document (and its compiled track, kept for cancel) before the first preview of the drag in progress. */
  private previewBase: { readonly document: StudioDocument; readonly compiled: C } | null = null;
  private lastPreview: Edit | null = null;
  // Typed without C so that a store of compiled tracks is also a DocumentStore<unknown> to a reader that ignores them.
  private readonly changes = new Emitter<DocumentChange<unknown>>();
  private readonly refusals = new Emitter<Refusal>();

  /** Throws when the compiler refuses `initial`. */
  constructor(initial: StudioDocument, private readonly compiler: DocumentCompiler<C>) {
    const doc = canonicalStudioDocument(initial);
    compiler.check(doc);
    this.currentCompiled = compiler.compile(doc.track);
    this.current = doc;
  }

  get document(): StudioDocument {
    return this.current;
  }

  /** What the compiler made of the current document's track. */
  get compiled(): C {
    return this.currentCompiled;
  }

  get previewing(): boolean {
    return this.previewBase !== null;
  }

  /** Applies `edit` as one committed step (ending a preview in progress first). Returns false when refused. */
  apply(edit: Edit): boolean {
    const next = this.attempt(edit, false);
    if (!next) return false;
    this.set(next.document, next.compiled, false, true);
    return true;
  }

  /** Applies `edit` as one moment of a continuous edit. Returns false when refused (the last good state stays). */
  preview(edit: Edit): boolean {
    const next = this.attempt(edit, true);
    if (!next) return false;
    this.previewBase ??= { document: this.current, compiled: this.currentCompiled };
    this.lastPreview = edit;
    this.set(next.document, next.compiled, true, false);
    return true;
  }

  /** Ends the continuous edit, keeping its result as one step (or going back, refused, if the whole check fails). */
  commit(): void {
    const edit = this.lastPreview;
    if (!this.previewBase || !edit) return;
    try {
      this.compiler.check(this.current);
    } catch (error) {
      this.cancel();
      this.refusals.emit({ edit, error });
      return;
    }
    this.set(this.current, this.currentCompiled, false, true);
  }

  /** Ends the continuous edit, going back to the document before it. */
  cancel(): void {
    const base = this.previewBase;
    if (!base || !this.lastPreview) return;
    this.set(base.document, base.compiled, false, true);
  }

  /** Listens to every change; returns the function that stops it. */
  subscribe(listener: (change: DocumentChange<C>) => void): () => void {
    return this.changes.on(listener as (change: DocumentChange<unknown>) => void); // every change it gets carries a C
  }

  /** Listens to refused edits. */
  onRefused(listener: (refusal: Refusal) => void): () => void {
    return this.refusals.on(listener);
  }

  private attempt(edit: Edit, step: boolean): { document: StudioDocument; compiled: C } | null {
    try {
      // Kept canonical (as a link or file stores it), so saving and opening change nothing the user sees.
      const next = canonicalStudioDocument(applyEdit(this.current, edit), this.current);
      if (step) this.compiler.checkStep(next);
      else this.compiler.check(next);
      return { document: next, compiled: this.compiledFor(next.track) };
    } catch (error) {
      this.refusals.emit({ edit, error });
      return null;
    }
  }

  /** The compiled `track`: one the store holds already (a view edit keeps the track; undoing a drag goes back), else a new one. */
  private compiledFor(track: Track): C {
    if (track === this.current.track) return this.currentCompiled;
    if (track === this.previewBase?.document.track) return this.previewBase.compiled;
    return this.compiler.compile(track);
  }

  /** Makes `next` current (ending the drag when `endsPreview`), releases what is no longer held, and tells listeners. */
  private set(next: StudioDocument, compiled: C, transient: boolean, endsPreview: boolean): void {
    const old = this.currentCompiled;
    const base = endsPreview ? this.previewBase : null;
    this.current = next;
    this.currentCompiled = compiled;
    if (endsPreview) {
      this.previewBase = null;
      this.lastPreview = null;
    }
    const held = (c: C): boolean => c === compiled || c === this.previewBase?.compiled;
    if (!held(old)) this.compiler.release(old);
    if (base && base.compiled !== old && !held(base.compiled)) this.compiler.release(base.compiled);
    this.changes.emit({ document: next, compiled, transient });
  }
}
