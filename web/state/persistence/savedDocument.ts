// The saved and shared document: its version and its types (the validator is documentSchema.ts).
import { LECTURE_ORIENTATION_METHODS, LECTURE_TANGENT_MODES, type LectureOrientationMethod, type LectureTangentMode, type OrientationMethod, type Track, type Vec3 } from '../../core/types';
import type { ViewOptions } from '../document/StudioDocument';

export const CURRENT_VERSION = 3;
export type FormatVersion = 1 | 2 | 3;

/** The orientation methods version 3 added (beyond version 2's, which are the lecture's). */
export const V3_ORIENTATION_METHODS: readonly OrientationMethod[] = ['squad'];

/**
 * The version a track is written in, the oldest that holds it (so an older build, such as an offline copy
 * still cached, opens it): 1 when it uses only the lecture's methods and no key has TCB values; 3 when its
 * orientation is one version 3 added or it has a `timing`; else 2.
 */
export function formatVersionOf(track: Track): FormatVersion {
  if (V3_ORIENTATION_METHODS.includes(track.orientation) || track.timing !== undefined) return 3;
  const lecture = LECTURE_ORIENTATION_METHODS.includes(track.orientation as LectureOrientationMethod)
    && (track.tangents === undefined || LECTURE_TANGENT_MODES.includes(track.tangents as LectureTangentMode))
    && track.keys.every((k) => k.tcb === undefined);
  return lecture ? 1 : 2;
}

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
  readonly v: FormatVersion;
  readonly track: Track;
  readonly view: ViewOptions;
  readonly camera?: CameraView;
  readonly model?: BuiltinModel;
}
