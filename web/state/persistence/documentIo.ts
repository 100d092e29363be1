import { canonicalize } from './canonicalDocument';
import { canonicalStudioDocument } from './canonicalStudioDocument';
import type { BuiltinModel, CameraView, SavedDocument } from './savedDocument';
import type { StudioDocument } from '../document/StudioDocument';

/** What a saved document holds beside the editable document: how it is looked at and with which model. */
export interface DocumentScene {
  readonly camera?: CameraView;
  /** Only a built-in model can be saved (a model from the user's disk cannot travel in a link). */
  readonly model?: BuiltinModel;
}

/** The saved form (canonical) of the editor's document and its scene. */
export function toSavedDocument(doc: StudioDocument, scene: DocumentScene = {}): SavedDocument {
  return canonicalize({ v: 1, track: doc.track, view: doc.view, ...scene });
}

/** The editor's document (canonical, frozen) of a validated saved document. */
export function fromSavedDocument(saved: SavedDocument): StudioDocument {
  return canonicalStudioDocument({ track: saved.track, view: saved.view });
}

/** The scene part (camera, model) of a saved document. */
export function sceneOf(saved: SavedDocument): DocumentScene {
  return { ...(saved.camera && { camera: saved.camera }), ...(saved.model && { model: saved.model }) };
}

/** A key telling whether two documents hold the same work: track and view, not where the camera looks from. */
export function workKey(doc: SavedDocument | StudioDocument): string {
  const { track, view } = canonicalize({ v: 1, track: doc.track, view: doc.view });
  return JSON.stringify({ track, view });
}
