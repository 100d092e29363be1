import { TrackError, TrackErrorCode } from './TrackError';
import { EULER_ORDERS, ORIENTATION_METHODS, POSITION_METHODS, TANGENT_MODES, type Track } from './types';

const isFiniteNumber = (x: unknown): x is number => typeof x === 'number' && Number.isFinite(x);

/** True when `v` is an array of `n` finite numbers. */
function isFiniteTuple(v: unknown, n: number): v is number[] {
  return Array.isArray(v) && v.length === n && v.every(isFiniteNumber);
}

/**
 * Throws the TrackError the core would give for `track`, or returns it unchanged.
 * Order: methods, then each key in turn (time, position, rotation, then time vs the previous key).
 */
export function validateTrack(track: Track): Track {
  if (!POSITION_METHODS.includes(track?.position)) throw new TrackError(TrackErrorCode.UnknownPositionMethod, -1, String(track.position));
  if (!ORIENTATION_METHODS.includes(track.orientation)) throw new TrackError(TrackErrorCode.UnknownOrientationMethod, -1, String(track.orientation));
  if (track.tangents !== undefined && !TANGENT_MODES.includes(track.tangents)) throw new TrackError(TrackErrorCode.UnknownTangentMode, -1, String(track.tangents));
  if (track.eulerOrder !== undefined && !EULER_ORDERS.includes(track.eulerOrder)) throw new TrackError(TrackErrorCode.UnknownEulerOrder, -1, String(track.eulerOrder));
  const keys = track.keys;
  if (!Array.isArray(keys) || keys.length === 0) throw new TrackError(TrackErrorCode.NoKeys);
  for (let i = 0; i < keys.length; i++) {
    const k = keys[i];
    if (!isFiniteNumber(k?.time)) throw new TrackError(TrackErrorCode.NonFiniteTime, i);
    if (!isFiniteTuple(k.position, 3)) throw new TrackError(TrackErrorCode.NonFinitePosition, i);
    if (!isFiniteTuple(k.rotation, 4)) throw new TrackError(TrackErrorCode.NonFiniteRotation, i);
    if (k.rotation.every((c) => c === 0)) throw new TrackError(TrackErrorCode.ZeroRotation, i);
    if (i > 0 && !(k.time > keys[i - 1].time)) throw new TrackError(TrackErrorCode.TimesNotIncreasing, i);
  }
  return track;
}
