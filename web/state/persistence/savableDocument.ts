import { SMALLEST_KEY_GAP, SMALLEST_STORED_GAP } from '../../core/trackLimits';
import { EULER_ORDERS, ORIENTATION_METHODS, POSITION_METHODS, TANGENT_MODES } from '../../core/types';
import { documentError, type DocumentError, type ReasonParams } from './documentReasons';
import { toSavedDocument } from './documentIo';
import { MAX_KEYS, MAX_MAGNITUDE, parseDocument } from './documentSchema';
import { MAX_PLAYBACK_SPEED, MIN_PLAYBACK_SPEED, type StudioDocument } from '../document/StudioDocument';

/** An edit would make a document that the format cannot hold (e.g. more than MAX_KEYS keys). */
export class UnsavableDocument extends Error {
  constructor(readonly error: DocumentError) {
    super(`the document could not be saved: ${error.message}`);
    this.name = 'UnsavableDocument';
  }
}

/**
 * Throws UnsavableDocument unless `doc` passes the one validator, so that every document the store
 * holds can be autosaved, shared and opened again (the core alone accepts more keys and larger times).
 */
export function checkSavable(doc: StudioDocument): void {
  const result = parseDocument(toSavedDocument(doc));
  if (!result.ok) throw new UnsavableDocument(result.error);
}

/**
 * checkSavable for a canonical document, without the format parse: a drag step's check (O(keys), no
 * allocation unless it refuses). A canonical StudioDocument is typed plain data, so all the parse can refuse
 * in it is a number (finite, within ±MAX_MAGNITUDE; the speed within its range), the key count, a zero rotation,
 * the gap between keys and a method name; these are checked in the parse's order with its reasons, paths and
 * messages, so a refusal reads the same. tests/unit/drag-check.test.ts holds it to checkSavable.
 */
export function checkDragStep(doc: StudioDocument): void {
  const error = dragStepError(doc);
  if (error) throw new UnsavableDocument(error);
}

function dragStepError(doc: StudioDocument): DocumentError | null {
  const { track, view } = doc;
  const keys = track.keys;
  if (keys.length < 1) return documentError('noKeys', 'track.keys');
  if (keys.length > MAX_KEYS) return documentError('tooManyKeys', 'track.keys', { count: keys.length, max: MAX_KEYS });
  for (let i = 0; i < keys.length; i++) {
    const { time, position, rotation } = keys[i];
    const key = i + 1;
    if (!inRange(time, MAX_MAGNITUDE)) return numberError(time, `track.keys[${i}].time`, MAX_MAGNITUDE, { key });
    for (let j = 0; j < 3; j++) {
      if (!inRange(position[j], MAX_MAGNITUDE)) return numberError(position[j], `track.keys[${i}].position[${j}]`, MAX_MAGNITUDE, { key });
    }
    for (let j = 0; j < 4; j++) {
      if (!inRange(rotation[j], MAX_MAGNITUDE)) return numberError(rotation[j], `track.keys[${i}].rotation[${j}]`, MAX_MAGNITUDE, { key });
    }
    if (rotation[0] === 0 && rotation[1] === 0 && rotation[2] === 0 && rotation[3] === 0) {
      return documentError('zeroRotation', `track.keys[${i}].rotation`, { key });
    }
  }
  for (let i = 1; i < keys.length; i++) {
    if (keys[i].time - keys[i - 1].time >= SMALLEST_STORED_GAP) continue;
    const path = `track.keys[${i}].time`;
    return keys[i].time > keys[i - 1].time
      ? documentError('keysTooClose', path, { key: i + 1, previous: i, gap: SMALLEST_KEY_GAP })
      : documentError('timesNotIncreasing', path, { key: i + 1, previous: i });
  }
  const method = (field: string, value: string | undefined, names: readonly string[]): DocumentError | null =>
    value === undefined || names.includes(value) ? null : documentError('unknownMethod', `track.${field}`, { field, value: String(value).slice(0, 40) });
  const refused = method('position', track.position, POSITION_METHODS) ?? method('orientation', track.orientation, ORIENTATION_METHODS)
    ?? method('tangents', track.tangents, TANGENT_MODES) ?? method('eulerOrder', track.eulerOrder, EULER_ORDERS);
  if (refused) return refused;
  const speed = view.playbackSpeed;
  if (!(Number.isFinite(speed) && speed >= MIN_PLAYBACK_SPEED && speed <= MAX_PLAYBACK_SPEED)) {
    return Number.isFinite(speed)
      ? documentError('outOfRange', 'view.playbackSpeed', { min: MIN_PLAYBACK_SPEED, max: MAX_PLAYBACK_SPEED })
      : documentError('badNumber', 'view.playbackSpeed');
  }
  return null;
}

/** True when `x` is a finite number within ±max. */
function inRange(x: number, max: number): boolean {
  return Number.isFinite(x) && x >= -max && x <= max;
}

/** The parse's error for a number that is not finite or outside ±max. */
function numberError(x: number, path: string, max: number, params: ReasonParams): DocumentError {
  return Number.isFinite(x) ? documentError('outOfRange', path, { ...params, min: -max, max }) : documentError('badNumber', path, params);
}
