import type { DocumentError } from './documentReasons';
import { toSavedDocument } from './documentIo';
import { parseDocument } from './documentSchema';
import type { StudioDocument } from '../document/StudioDocument';

/** An edit would make a document that the format cannot hold (e.g. more than MAX_KEYS keys). */
export class UnsavableDocument extends Error {
  constructor(readonly error: DocumentError) {
    super(`the document could not be saved: ${error.message}`);
    this.name = 'UnsavableDocument';
  }
}

/**
 * Throws UnsavableDocument unless `doc` passes the one validator, so that every document the store
 * holds can be autosaved, shared and opened again (the core alone accepts more keys and larger times).
 */
export function checkSavable(doc: StudioDocument): void {
  const result = parseDocument(toSavedDocument(doc));
  if (!result.ok) throw new UnsavableDocument(result.error);
}
