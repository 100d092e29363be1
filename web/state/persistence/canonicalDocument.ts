import { isDefaultTiming, type Key, type Track } from '../../core/types';
import { formatVersionOf, type SavedDocument } from './savedDocument';
import type { ViewOptions } from '../document/StudioDocument';
import { isUnitQuat, normalizeQuat } from '../../core/quaternion';

/**
 * The canonical form of a document: what a link or a file stores, so what comes back from one.
 * The format version is the oldest that holds the track (formatVersionOf).
 * Key positions, rotations, TCB values and the playback speed keep 6 significant digits (≤ 5e-6 relative error:
 * invisible, and it halves the link). Times and the camera stay exact: rounding could merge two keys,
 * or put the camera on its target, and the link would no longer load.
 * The app canonicalizes a document when it stores it, so saving and loading change nothing it shows.
 */

export const SIGNIFICANT_DIGITS = 6;



/** `x` to SIGNIFICANT_DIGITS; idempotent, and -0 becomes 0 (as JSON writes it). */
function round(x: number): number {
  return Number(x.toPrecision(SIGNIFICANT_DIGITS));
}

/** `x` unchanged, except -0 made 0 (as JSON writes it). */
function exact(x: number): number {
  return x + 0;
}

/** A copy of the tuple `values` with `f` applied to each. */
function each<T extends readonly number[]>(values: T, f: (x: number) => number): T {
  return values.map((x) => f(x)) as unknown as T;
}

/** A fresh copy of `doc` in canonical form: known fields only, rotations unit, numbers rounded. Idempotent. */
export function canonicalize(doc: SavedDocument): SavedDocument {
  const track = canonicalTrack(doc.track);
  return {
    v: formatVersionOf(track),
    track,
    view: canonicalView(doc.view),
    ...(doc.camera && { camera: { position: each(doc.camera.position, exact), target: each(doc.camera.target, exact) } }),
    ...(doc.model && { model: { kind: doc.model.kind, name: doc.model.name } }),
  };
}

function canonicalTrack(track: Track): Track {
  return {
    keys: track.keys.map(canonicalKey),
    position: track.position,
    orientation: track.orientation,
    ...(track.tangents !== undefined && { tangents: track.tangents }),
    ...(track.eulerOrder !== undefined && { eulerOrder: track.eulerOrder }),
    ...(track.timing && !isDefaultTiming(track.timing) && { timing: { mode: track.timing.mode, ease: track.timing.ease, easeScope: track.timing.easeScope } }),
  };
}


function canonicalKey(key: Key): Key {
  const rotation = isUnitQuat(key.rotation) ? key.rotation : normalizeQuat(key.rotation);
  const tcb = key.tcb && { tcb: each(key.tcb, round) };
  return { time: exact(key.time), position: each(key.position, round), rotation: each(rotation, round), ...tcb };
}

function canonicalView(view: ViewOptions): ViewOptions {
  return {
    showTrajectory: view.showTrajectory,
    showKeys: view.showKeys,
    showLabels: view.showLabels,
    playbackSpeed: round(view.playbackSpeed),
    loop: view.loop,
  };
}

