/**
 * Why a saved document was refused or changed on the way in, as reason codes plus parameters.
 * The UI words them through web/ui/strings.ts; `message` is plain English for logs and API users.
 */

/** Every reason a document (or a link or file holding one) is refused. */
export const ERROR_REASONS = [
  'notADocument', // not an object with a version number `v` ≥ 1
  'newerVersion', // written by a newer Keyframe Studio: params.version, params.supported
  'missingField', // a required field is absent: params.field
  'badField', // a field has the wrong type or form: params.expected, one of EXPECTED
  'badNumber', // not a finite number (null, a string, 1e999 …)
  'outOfRange', // a finite number outside params.min … params.max
  'noKeys', // the track has no keys
  'tooManyKeys', // params.count keys, more than params.max
  'timesNotIncreasing', // params.key's time is not after params.previous's
  'keysTooClose', // params.key's time is after params.previous's by less than params.gap seconds
  'unknownMethod', // params.field ('position', 'orientation', 'tangents', 'eulerOrder', 'timing.mode' …) is params.value
  'zeroRotation', // a key's quaternion is all zeros
  'badTcb', // a key's tension, continuity or bias is not a finite number within −1 … 1
  'cameraAtTarget', // the camera sits on the point it looks at
  'badLink', // the link is damaged: params.stage ('base64', 'deflate', 'checksum', 'text', 'json')
  'tooLong', // params.limit ('hashLength', 'documentBytes', 'fileLength') exceeds params.max
  'badFile', // the file is not JSON text
] as const;

/** Every change made to an accepted document (it is still loaded). */
export const NOTE_REASONS = [
  'rotationNormalized', // params.key's quaternion was not unit length and was scaled to it
] as const;

/** What a 'badField' field should have been (params.expected). */
export const EXPECTED = ['object', 'array', 'threeNumbers', 'fourNumbers', 'boolean', 'builtin', 'modelName'] as const;

export type Expected = (typeof EXPECTED)[number];
export type ErrorReason = (typeof ERROR_REASONS)[number];
export type NoteReason = (typeof NOTE_REASONS)[number];
export type ReasonParams = Readonly<Record<string, string | number>>;

interface Reasoned<R> {
  readonly reason: R;
  /** Where in the document, e.g. 'track.keys[3].time'; '' for the whole document, link or file. */
  readonly path: string;
  /** `key` is always 1-based (as the UI counts keys), unlike the 0-based index in `path`. */
  readonly params: ReasonParams;
  /** Plain English, for logs and API users; the UI translates `reason` instead. */
  readonly message: string;
}

export type DocumentError = Reasoned<ErrorReason>;
export type Note = Reasoned<NoteReason>;

const MESSAGES: Record<ErrorReason | NoteReason, (p: ReasonParams) => string> = {
  notADocument: () => 'not a Keyframe Studio document',
  newerVersion: (p) => `made by a newer version of Keyframe Studio (format ${p.version}; this one reads up to ${p.supported})`,
  missingField: () => 'missing',
  badField: (p) => `expected ${p.expected}`,
  badNumber: () => 'not a finite number',
  outOfRange: (p) => `outside ${p.min} … ${p.max}`,
  noKeys: () => 'the track has no keys',
  tooManyKeys: (p) => `${p.count} keys, more than the ${p.max} allowed`,
  timesNotIncreasing: (p) => `key ${p.key}'s time must be greater than key ${p.previous}'s`,
  keysTooClose: (p) => `key ${p.key}'s time must be at least ${p.gap} s after key ${p.previous}'s`,
  unknownMethod: (p) => `unknown ${p.field} method "${p.value}"`,
  zeroRotation: () => 'the rotation quaternion has zero length',
  badTcb: () => 'tension, continuity and bias must each be a number from -1 to 1',
  cameraAtTarget: () => 'the camera is at the point it looks at',
  badLink: (p) => `the link is damaged (${p.stage})`,
  tooLong: (p) => `too long (${p.limit} above ${p.max})`,
  badFile: () => 'the file is not JSON text',
  rotationNormalized: (p) => `key ${p.key}'s rotation was not unit length and was normalized`,
};

/** A reason with its English message, prefixed by the path when there is one. */
function reasoned<R extends ErrorReason | NoteReason>(reason: R, path: string, params: ReasonParams): Reasoned<R> {
  const text = MESSAGES[reason](params);
  return { reason, path, params, message: path ? `${path}: ${text}` : text };
}

/** A typed error (see ERROR_REASONS). */
export function documentError(reason: ErrorReason, path = '', params: ReasonParams = {}): DocumentError {
  return reasoned(reason, path, params);
}

/** A typed note (see NOTE_REASONS). */
export function documentNote(reason: NoteReason, path: string, params: ReasonParams = {}): Note {
  return reasoned(reason, path, params);
}
