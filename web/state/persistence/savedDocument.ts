// The saved and shared document: its version and its types (the validator is documentSchema.ts).
import type { Track, Vec3 } from '../../core/types';
import type { ViewOptions } from '../document/StudioDocument';

export const CURRENT_VERSION = 1;

export interface CameraView {
  readonly position: Vec3;
  readonly target: Vec3;
}

/** Only built-in models are saved (a model loaded from the user's disk cannot travel in a link). */
export interface BuiltinModel {
  readonly kind: 'builtin';
  readonly name: string;
}

export interface SavedDocument {
  readonly v: typeof CURRENT_VERSION;
  readonly track: Track;
  readonly view: ViewOptions;
  readonly camera?: CameraView;
  readonly model?: BuiltinModel;
}
