import type { CompiledTrack, Core } from '../core/Core';
import { DocumentStore } from '../state/document/DocumentStore';
import type { StudioDocument } from '../state/document/StudioDocument';
import { checkDragStep, checkSavable } from '../state/persistence/savableDocument';

/** The document store of every page: each document it holds can be saved, and its track is compiled in the core. */
export type DocumentModel = DocumentStore<CompiledTrack>;

/**
 * The store over `core`: the format's whole check on the first document and on every committed edit, the
 * drag step's check on a preview; the track compiled once per change (kept for an edit that leaves it alone).
 * Throws when `initial` is refused. No DOM: the benchmark and unit tests build it in Node.
 */
export function createDocumentModel(core: Core, initial: StudioDocument): DocumentModel {
  return new DocumentStore(initial, {
    check: checkSavable,
    checkStep: checkDragStep,
    compile: (track) => core.compile(track),
    release: (compiled) => compiled.dispose(),
  });
}
