import * as v from 'valibot';
import { LARGEST_COORDINATE, LARGEST_KEY_TIME, SMALLEST_KEY_GAP, SMALLEST_STORED_GAP } from '../../core/trackLimits';
import {
  EASES, EASE_SCOPES, EULER_ORDERS, KEYS_TIMING, LECTURE_ORIENTATION_METHODS, LECTURE_TANGENT_MODES, ORIENTATION_METHODS, POSITION_METHODS,
  TANGENT_MODES, TIMING_MODES, type Track, type Vec3,
} from '../../core/types';
import { isUnitQuat, normalizeQuat } from '../../core/quaternion';
import {
  documentError, documentNote, type DocumentError, type ErrorReason, type Expected, type Note, type ReasonParams,
} from './documentReasons';
import { DEFAULT_VIEW, MAX_PLAYBACK_SPEED, MIN_PLAYBACK_SPEED } from '../document/StudioDocument';
import { CURRENT_VERSION, V3_ORIENTATION_METHODS, type FormatVersion, type SavedDocument } from './savedDocument';

/**
 * The saved and shared document format and its one validator, `parseDocument`: every document that
 * enters the app (a link, a file, localStorage) goes through it.
 *
 * Versions: 1 has the lecture's methods only; 2 adds the tangent modes beyond them ('clamped', 'tcb')
 * and each key's optional `tcb: [tension, continuity, bias]`, each in [−1, 1]. A version 1 document is
 * read as version 1 always was (a `tcb` in it is an unknown field, dropped). 3 adds the orientation 'squad'
 * (V3_ORIENTATION_METHODS), unknown to versions 1 and 2, and the track's optional `timing: { mode, ease,
 * easeScope }` (README, "Timing"; a member left out takes its default). There is no version 0
 * (nothing was saved before 1), so a bare Track without the `{ v: 1 }` wrapper is 'notADocument'. A later
 * format bumps `v` and adds its reading here; this build refuses it as 'newerVersion' instead of guessing.
 */

export const MAX_KEYS = 1000;
/**
 * The largest |coordinate| (and |time|, |quaternion component|, camera coordinate): the core's limits
 * (web/core/trackLimits.ts), far beyond any scene, within which every method gives finite poses.
 */
export const MAX_MAGNITUDE = Math.min(LARGEST_COORDINATE, LARGEST_KEY_TIME);
/** A built-in model's name: the app's registry decides whether it exists; this only bounds its form. */
const MODEL_NAME = /^[A-Za-z0-9_-]{1,64}$/;




export type ParseResult =
  | { readonly ok: true; readonly document: SavedDocument; readonly notes: readonly Note[] }
  // `empty` tells this apart from a link with no document in it (DocumentCodec's NoDocumentInLink).
  | { readonly ok: false; readonly error: DocumentError; readonly empty?: false };

/** A failed ParseResult. */
export function refusal(reason: ErrorReason, path = '', params: ReasonParams = {}): ParseResult {
  return { ok: false, error: documentError(reason, path, params) };
}

// Valibot messages are strings, so each rule's message carries its reason code and params as JSON.
const because = (reason: ErrorReason, params: ReasonParams = {}): string => JSON.stringify([reason, params]);
/** `what` is a token the UI can translate too: see EXPECTED in documentReasons. */
const expected = (what: Expected): string => because('badField', { expected: what });

/** An object straight from JSON.parse (or a literal): no inherited fields can sneak in through a prototype. */
function isPlainObject(x: unknown): x is Record<string, unknown> {
  if (typeof x !== 'object' || x === null) return false;
  const proto: unknown = Object.getPrototypeOf(x);
  return proto === Object.prototype || proto === null;
}

/** A plain object with `entries`; unknown fields are dropped. */
function record<E extends v.ObjectEntries>(entries: E) {
  return v.pipe(v.custom<Record<string, unknown>>(isPlainObject, expected('object')), v.object(entries, expected('object')));
}

const finiteNumber = v.pipe(v.number(because('badNumber')), v.finite(because('badNumber')));

/** A finite number within min … max. */
function ranged(min: number, max: number) {
  const outOfRange = because('outOfRange', { min, max });
  return v.pipe(finiteNumber, v.minValue(min, outOfRange), v.maxValue(max, outOfRange));
}

/** One of `names`; the field is named in the error. */
function method<const T extends readonly string[]>(field: string, names: T) {
  return v.picklist(names, (issue) => because('unknownMethod', { field, value: shortDescription(issue.input) }));
}

/** The offending value, short enough to show. */
function shortDescription(value: unknown): string {
  return typeof value === 'string' ? value.slice(0, 40) : value === null ? 'null' : typeof value;
}

/** A view flag that takes its default when absent. */
function flag(name: 'showTrajectory' | 'showKeys' | 'showLabels' | 'loop') {
  return v.optional(v.boolean(expected('boolean')), DEFAULT_VIEW[name]);
}

const coordinate = ranged(-MAX_MAGNITUDE, MAX_MAGNITUDE);
const vec3 = v.strictTuple([coordinate, coordinate, coordinate], expected('threeNumbers'));
const quat = v.pipe(
  v.strictTuple([coordinate, coordinate, coordinate, coordinate], expected('fourNumbers')),
  v.check((q) => q.some((c) => c !== 0), because('zeroRotation')),
);
const isTcbValue = (x: unknown): boolean => typeof x === 'number' && Number.isFinite(x) && Math.abs(x) <= 1;
const tcb = v.pipe(
  v.custom<Vec3>((x) => Array.isArray(x) && x.length === 3, expected('threeNumbers')),
  v.check((t) => t.every(isTcbValue), because('badTcb')),
);
const keyV1 = record({ time: coordinate, position: vec3, rotation: quat });
const keyV2 = record({ time: coordinate, position: vec3, rotation: quat, tcb: v.optional(tcb) });

type ParsedKey = v.InferOutput<typeof keyV2>;

/** Reports the first key whose time is not after the previous key's by the smallest gap, as the core checks. */
function checkKeyGaps({ dataset, addIssue }: v.RawCheckContext<ParsedKey[]>): void {
  if (!dataset.typed) return;
  const keys = dataset.value;
  const at = keys.findIndex((k, i) => i > 0 && !(k.time - keys[i - 1].time >= SMALLEST_STORED_GAP));
  if (at < 0) return;
  const increasing = keys[at].time > keys[at - 1].time;
  addIssue({
    message: increasing ? because('keysTooClose', { previous: at, gap: SMALLEST_KEY_GAP }) : because('timesNotIncreasing', { previous: at }),
    path: [
      { type: 'array', origin: 'value', input: keys, key: at, value: keys[at] },
      { type: 'object', origin: 'value', input: keys[at], key: 'time', value: keys[at].time },
    ],
  });
}

function keys(key: typeof keyV1 | typeof keyV2) {
  return v.pipe(
    v.custom<unknown[]>(Array.isArray, expected('array')),
    v.minLength(1, because('noKeys')),
    // Counted before any element is visited, so an oversized array costs nothing.
    v.maxLength(MAX_KEYS, (issue) => because('tooManyKeys', { count: issue.input.length, max: MAX_KEYS })),
    v.array(key),
    v.rawCheck(checkKeyGaps),
  );
}

/** A track whose keys are `key`s, whose orientation and tangents are among the names a version knows, and its `later` fields. */
function trackOf<E extends v.ObjectEntries>(key: typeof keyV1 | typeof keyV2, orientations: readonly string[], tangents: readonly string[], later: E = {} as E) {
  return record({
    keys: keys(key),
    position: method('position', POSITION_METHODS),
    orientation: method('orientation', orientations),
    tangents: v.optional(method('tangents', tangents)),
    eulerOrder: v.optional(method('eulerOrder', EULER_ORDERS)),
    ...later,
  });
}

const trackV1 = trackOf(keyV1, LECTURE_ORIENTATION_METHODS, LECTURE_TANGENT_MODES);
const trackV2 = trackOf(keyV2, ORIENTATION_METHODS.filter((m) => !V3_ORIENTATION_METHODS.includes(m)), TANGENT_MODES);

// A member left out takes its default; an unknown one is refused naming it ('timing.ease').
const timing = record({
  mode: v.optional(method('timing.mode', TIMING_MODES), KEYS_TIMING.mode),
  ease: v.optional(method('timing.ease', EASES), KEYS_TIMING.ease),
  easeScope: v.optional(method('timing.easeScope', EASE_SCOPES), KEYS_TIMING.easeScope),
});
const trackV3 = trackOf(keyV2, ORIENTATION_METHODS, TANGENT_MODES, { timing: v.optional(timing) });

const view = record({
  showTrajectory: flag('showTrajectory'),
  showKeys: flag('showKeys'),
  showLabels: flag('showLabels'),
  playbackSpeed: v.optional(ranged(MIN_PLAYBACK_SPEED, MAX_PLAYBACK_SPEED), DEFAULT_VIEW.playbackSpeed),
  loop: flag('loop'),
});

const camera = v.pipe(
  record({ position: vec3, target: vec3 }),
  // Orbit controls cannot look from a point at itself.
  v.check((c) => c.position.some((x, i) => x !== c.target[i]), because('cameraAtTarget')),
);

const model = record({
  kind: v.literal('builtin', expected('builtin')),
  name: v.pipe(v.string(expected('modelName')), v.regex(MODEL_NAME, expected('modelName'))),
});

function documentSchema<V extends FormatVersion>(version: V, track: v.GenericSchema) {
  return record({
    v: v.literal(version, because('notADocument')), // checked first by readVersion
    track,
    view: v.optional(view, () => ({})),
    camera: v.optional(camera),
    model: v.optional(model),
  }) as unknown as v.GenericSchema<unknown, SavedDocument>;
}

const DOCUMENT_SCHEMAS: Readonly<Record<FormatVersion, v.GenericSchema<unknown, SavedDocument>>> = {
  1: documentSchema(1, trackV1),
  2: documentSchema(2, trackV2),
  3: documentSchema(3, trackV3),
};

/** The document `json` holds (a fresh object, unknown fields dropped), or why it cannot be loaded. Never throws. */
export function parseDocument(json: unknown): ParseResult {
  try {
    const version = readVersion(json);
    if (version === undefined) return refusal('notADocument');
    if (version > CURRENT_VERSION) return refusal('newerVersion', 'v', { version, supported: CURRENT_VERSION });
    const result = v.safeParse(DOCUMENT_SCHEMAS[version as FormatVersion], json, { abortEarly: true });
    return result.success ? withUnitRotations(result.output) : { ok: false, error: toDocumentError(result.issues[0]) };
  } catch {
    // Only input that JSON.parse cannot make gets here (a throwing getter, a hostile proxy).
    return refusal('notADocument');
  }
}

/** The format version `v` of a would-be document; undefined when it is none. */
function readVersion(json: unknown): number | undefined {
  const version = isPlainObject(json) ? json.v : undefined;
  return typeof version === 'number' && Number.isInteger(version) && version >= 1 ? version : undefined;
}

/** Accepts `document` (fresh from valibot, so ours to change) with non-unit rotations normalized, one note each. */
function withUnitRotations(document: SavedDocument): ParseResult {
  const notes: Note[] = [];
  document.track.keys.forEach((k, i) => {
    if (isUnitQuat(k.rotation)) return;
    k.rotation = normalizeQuat(k.rotation);
    notes.push(documentNote('rotationNormalized', `track.keys[${i}].rotation`, { key: i + 1 }));
  });
  return { ok: true, document, notes };
}

/** The typed error for valibot's first issue: its reason from the message, `key` (1-based) from the path. */
function toDocumentError(issue: v.BaseIssue<unknown>): DocumentError {
  const items = issue.path ?? [];
  const names = items.map((item) => item.key as string | number);
  const path = formatPath(names);
  // valibot reports an absent field with the message of the object that lacks it.
  if (items.at(-1)?.origin === 'key') return documentError('missingField', path, { ...keyParam(names), field: String(names.at(-1)) });
  const [reason, params] = JSON.parse(issue.message) as [ErrorReason, ReasonParams];
  return documentError(reason, path, { ...keyParam(names), ...params });
}

/** `{ key }`, 1-based, when the path is inside a key. */
function keyParam(names: readonly (string | number)[]): ReasonParams {
  const index = names[names.indexOf('keys') + 1];
  return names[0] === 'track' && typeof index === 'number' ? { key: index + 1 } : {};
}

/** 'track.keys[3].time' from ['track', 'keys', 3, 'time']. */
function formatPath(names: readonly (string | number)[]): string {
  return names.reduce<string>((path, name) => (typeof name === 'number' ? `${path}[${name}]` : path ? `${path}.${name}` : name), '');
}
