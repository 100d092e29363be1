import { createDocumentModel, type DocumentModel } from '../../web/app/DocumentModel';
import { loadCore } from '../../web/core/index';
import type { Core } from '../../web/core/Core';
import { defaultDocument, type StudioDocument } from '../../web/state/document/StudioDocument';

/** The core the stores below compile with (loaded once, at import). */
export const storeCore: Core = await loadCore();

/** A store as the app makes it (web/app/DocumentModel.ts): every document checked by the format and compiled. */
export function newStore(doc: StudioDocument = defaultDocument()): DocumentModel {
  return createDocumentModel(storeCore, doc);
}
