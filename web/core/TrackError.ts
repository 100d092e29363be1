import { LARGEST_COORDINATE, LARGEST_KEY_TIME, SMALLEST_KEY_GAP } from './trackLimits';

/** Why a track or a query was refused. The numeric values are the C++ core's `kf::Error` codes. */
export enum TrackErrorCode {
  NoKeys = 1,
  NonFiniteTime = 2,
  NonFinitePosition = 3,
  NonFiniteRotation = 4,
  ZeroRotation = 5,
  TimesNotIncreasing = 6,
  UnknownPositionMethod = 7,
  UnknownOrientationMethod = 8,
  UnknownTangentMode = 9,
  UnknownEulerOrder = 10,
  NonFiniteSampleTime = 11,
  OutOfMemory = 12,
  KeysTooClose = 13,
  TimeOutOfRange = 14,
  PositionOutOfRange = 15,
  NonFiniteTcb = 16,
  TcbOutOfRange = 17,
  UnknownTiming = 18,
  UnknownEase = 19,
  UnknownEaseScope = 20,
}

const MESSAGES: Record<TrackErrorCode, (key: number) => string> = {
  [TrackErrorCode.NoKeys]: () => 'the track has no keys',
  [TrackErrorCode.NonFiniteTime]: (k) => `key ${k}: time is not a finite number`,
  [TrackErrorCode.NonFinitePosition]: (k) => `key ${k}: position is not three finite numbers`,
  [TrackErrorCode.NonFiniteRotation]: (k) => `key ${k}: rotation is not four finite numbers`,
  [TrackErrorCode.ZeroRotation]: (k) => `key ${k}: rotation quaternion has zero length`,
  [TrackErrorCode.TimesNotIncreasing]: (k) => `key ${k}: time must be greater than key ${k - 1}'s`,
  [TrackErrorCode.UnknownPositionMethod]: () => 'unknown position method',
  [TrackErrorCode.UnknownOrientationMethod]: () => 'unknown orientation method',
  [TrackErrorCode.UnknownTangentMode]: () => 'unknown Hermite tangent mode',
  [TrackErrorCode.UnknownEulerOrder]: () => 'unknown Euler order',
  [TrackErrorCode.NonFiniteSampleTime]: () => 'the sample time is not a finite number',
  [TrackErrorCode.OutOfMemory]: () => 'the core ran out of memory',
  [TrackErrorCode.KeysTooClose]: (k) => `key ${k}: time must be at least ${SMALLEST_KEY_GAP} s after key ${k - 1}'s`,
  [TrackErrorCode.TimeOutOfRange]: (k) => `key ${k}: time is outside -${LARGEST_KEY_TIME} … ${LARGEST_KEY_TIME} s`,
  [TrackErrorCode.NonFiniteTcb]: (k) => `key ${k}: tension, continuity, bias are not three finite numbers`,
  [TrackErrorCode.TcbOutOfRange]: (k) => `key ${k}: tension, continuity or bias outside -1 … 1`,
  [TrackErrorCode.UnknownTiming]: () => 'unknown timing',
  [TrackErrorCode.UnknownEase]: () => 'unknown timing',
  [TrackErrorCode.UnknownEaseScope]: () => 'unknown timing',
  [TrackErrorCode.PositionOutOfRange]: (k) => `key ${k}: position has a coordinate outside -${LARGEST_COORDINATE} … ${LARGEST_COORDINATE}`,
};

/** A refused track or query: `code` says why, `key` which key (-1 when no key is to blame). */
export class TrackError extends Error {
  readonly code: TrackErrorCode;
  readonly key: number;

  constructor(code: TrackErrorCode, key = -1, detail?: string) {
    const base = MESSAGES[code]?.(key) ?? `track refused (code ${code})`;
    super(detail ? `${base}: ${detail}` : base);
    this.name = 'TrackError';
    this.code = code;
    this.key = key;
  }
}
