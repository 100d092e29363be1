import { TrackError, TrackErrorCode } from './TrackError';
import { LARGEST_COORDINATE, LARGEST_KEY_TIME, SMALLEST_STORED_GAP } from './trackLimits';
import { EASES, EASE_SCOPES, EULER_ORDERS, ORIENTATION_METHODS, POSITION_METHODS, TANGENT_MODES, TIMING_MODES, type Track } from './types';

const isFiniteNumber = (x: unknown): x is number => typeof x === 'number' && Number.isFinite(x);

/** True when `v` is an array of `n` finite numbers. */
function isFiniteTuple(v: unknown, n: number): v is number[] {
  return Array.isArray(v) && v.length === n && v.every(isFiniteNumber);
}

const withinCoordinateLimit = (v: readonly number[]): boolean => v.every((x) => Math.abs(x) <= LARGEST_COORDINATE);

/** Throws the core's refusal of a timing member that is not one of its list's (a member left out is its default). */
function validateTiming(timing: unknown): void {
  const t = (typeof timing === 'object' && timing !== null ? timing : {}) as Record<string, unknown>;
  const known = (names: readonly string[], name: unknown) => name === undefined || names.includes(name as string);
  if (!known(TIMING_MODES, t.mode)) throw new TrackError(TrackErrorCode.UnknownTiming);
  if (!known(EASES, t.ease)) throw new TrackError(TrackErrorCode.UnknownEase);
  if (!known(EASE_SCOPES, t.easeScope)) throw new TrackError(TrackErrorCode.UnknownEaseScope);
}

/**
 * Throws the TrackError the core would give for `track`, or returns it unchanged.
 * Order: methods, timing, then each key in turn (time and its limit, position and its limit, rotation, then time vs
 * the previous key: later, and by at least the smallest gap).
 */
export function validateTrack(track: Track): Track {
  if (!POSITION_METHODS.includes(track?.position)) throw new TrackError(TrackErrorCode.UnknownPositionMethod, -1, String(track.position));
  if (!ORIENTATION_METHODS.includes(track.orientation)) throw new TrackError(TrackErrorCode.UnknownOrientationMethod, -1, String(track.orientation));
  if (track.tangents !== undefined && !TANGENT_MODES.includes(track.tangents)) throw new TrackError(TrackErrorCode.UnknownTangentMode, -1, String(track.tangents));
  if (track.eulerOrder !== undefined && !EULER_ORDERS.includes(track.eulerOrder)) throw new TrackError(TrackErrorCode.UnknownEulerOrder, -1, String(track.eulerOrder));
  validateTiming(track.timing);
  const keys = track.keys;
  if (!Array.isArray(keys) || keys.length === 0) throw new TrackError(TrackErrorCode.NoKeys);
  for (let i = 0; i < keys.length; i++) {
    const k = keys[i];
    if (!isFiniteNumber(k?.time)) throw new TrackError(TrackErrorCode.NonFiniteTime, i);
    if (Math.abs(k.time) > LARGEST_KEY_TIME) throw new TrackError(TrackErrorCode.TimeOutOfRange, i);
    if (!isFiniteTuple(k.position, 3)) throw new TrackError(TrackErrorCode.NonFinitePosition, i);
    if (!withinCoordinateLimit(k.position)) throw new TrackError(TrackErrorCode.PositionOutOfRange, i);
    if (!isFiniteTuple(k.rotation, 4)) throw new TrackError(TrackErrorCode.NonFiniteRotation, i);
    if (k.rotation.every((c) => c === 0)) throw new TrackError(TrackErrorCode.ZeroRotation, i);
    if (k.tcb !== undefined && !isFiniteTuple(k.tcb, 3)) throw new TrackError(TrackErrorCode.NonFiniteTcb, i);
    if (k.tcb?.some((x) => Math.abs(x) > 1)) throw new TrackError(TrackErrorCode.TcbOutOfRange, i);
    if (i > 0 && !(k.time > keys[i - 1].time)) throw new TrackError(TrackErrorCode.TimesNotIncreasing, i);
    if (i > 0 && !(k.time - keys[i - 1].time >= SMALLEST_STORED_GAP)) throw new TrackError(TrackErrorCode.KeysTooClose, i);
  }
  return track;
}
