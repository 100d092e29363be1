import { KEYS_TIMING, type Key, type Timing, type Track, type Vec3 } from '../../core/types';
import type { Edit } from './Edit';
import { MAX_MAGNITUDE } from '../persistence/documentSchema';
import { EditRefused } from './EditRefused';
import { freezeDocument, MAX_PLAYBACK_SPEED, MIN_KEY_GAP, MIN_PLAYBACK_SPEED, TIME_STEP, type StudioDocument } from './StudioDocument';

/**
 * The document after `edit`: a new frozen object sharing every unchanged part with `doc`
 * (a view edit keeps the same `track`, so nothing is recompiled). Throws EditRefused.
 */
export function applyEdit(doc: StudioDocument, edit: Edit): StudioDocument {
  switch (edit.type) {
    case 'addKey':
      return withKeys(doc, insertKey(doc.track.keys, edit.after ?? doc.track.keys.length - 1, {
        time: 0, position: [...edit.position], rotation: [...edit.rotation],
      }));
    case 'deleteKey':
      checkIndex(doc, edit.index);
      if (doc.track.keys.length === 1) throw new EditRefused('lastKey');
      return withKeys(doc, doc.track.keys.filter((_, i) => i !== edit.index));
    case 'moveKey':
      checkIndex(doc, edit.index);
      checkNumbers(edit.position);
      return withKey(doc, edit.index, { position: [...edit.position] });
    case 'rotateKey':
      checkIndex(doc, edit.index);
      checkNumbers(edit.rotation);
      return withKey(doc, edit.index, { rotation: [...edit.rotation] });
    case 'retimeKey':
      checkIndex(doc, edit.index);
      checkNumbers([edit.time]);
      return withKey(doc, edit.index, { time: retime(doc.track.keys, edit.index, edit.time, edit.clamp) });
    case 'setKeyTimes':
      if (edit.times.length !== doc.track.keys.length) throw new EditRefused('noSuchKey', { key: Math.min(edit.times.length, doc.track.keys.length) + 1 });
      checkNumbers(edit.times);
      return withKeys(doc, doc.track.keys.map((k, i) => ({ ...k, time: edit.times[i] })));
    case 'setPositionMethod':
      return withTrack(doc, { position: edit.method });
    case 'setOrientationMethod':
      return withTrack(doc, { orientation: edit.method });
    case 'setTangentMode':
      return withTrack(doc, { tangents: edit.mode });
    case 'setEulerOrder':
      return withTrack(doc, { eulerOrder: edit.order });
    case 'setTiming': // the canonical form drops the default timing (so the document needs no newer format)
      return withTrack(doc, { timing: { ...KEYS_TIMING, ...doc.track.timing, ...edit.timing } as Timing });
    case 'setKeyTcb':
      checkIndex(doc, edit.index);
      checkNumbers(edit.tcb);
      return withKeys(doc, doc.track.keys.map((k, i) => (i === edit.index ? withTcb(k, edit.tcb) : k)));
    case 'setView': {
      const view = { ...doc.view, ...edit.options };
      view.playbackSpeed = Math.min(MAX_PLAYBACK_SPEED, Math.max(MIN_PLAYBACK_SPEED, view.playbackSpeed));
      return freezeDocument({ track: doc.track, view });
    }
    case 'replaceDocument':
      return freezeDocument(structuredClone(edit.document));
  }
}

/**
 * Where a key at `index` may be put in time: after the previous key and before the next by MIN_KEY_GAP,
 * not before 0 and within the format's limit. An opened document may hold keys closer than that, or
 * before 0 (the format allows it): such a key may stay where it is and move away, never past a neighbour.
 */
export function timeRange(keys: readonly Key[], index: number): { min: number; max: number } {
  const time = keys[index].time;
  const prev = keys[index - 1]?.time;
  const next = keys[index + 1]?.time;
  const min = prev !== undefined ? prev + Math.min(MIN_KEY_GAP, time - prev) : Math.min(0, time);
  const max = next !== undefined ? next - Math.min(MIN_KEY_GAP, next - time) : MAX_MAGNITUDE;
  return { min, max };
}

function retime(keys: readonly Key[], index: number, time: number, clamp: boolean): number {
  const { min, max } = timeRange(keys, index);
  // A drag of the first key is bounded by the timeline instead, which starts at 0 or at an opened document's earlier first key.
  if (clamp) return Math.min(max, Math.max(index === 0 ? -MAX_MAGNITUDE : min, time));
  if (time < min || time > max) {
    throw new EditRefused('timeCollision', { key: index + 1, min: shown(min), max: shown(max) });
  }
  return time;
}

/** Inserts `key` one time step after keys[after]; shifts the later keys when the next one is too close. */
function insertKey(keys: readonly Key[], after: number, key: Key): Key[] {
  const at = Math.min(Math.max(after, -1), keys.length - 1) + 1;
  const time = at === 0 ? (keys.length > 0 ? keys[0].time : TIME_STEP) : keys[at - 1].time + TIME_STEP;
  const next = keys[at];
  // The key that was first moves back one step; a following key that is too close moves on one step.
  const shift = at === 0 ? TIME_STEP : next && next.time < time + MIN_KEY_GAP ? time + TIME_STEP - next.time : 0;
  const later = keys.slice(at).map((k) => (shift ? { ...k, time: k.time + shift } : k));
  return [...keys.slice(0, at), { ...key, time }, ...later];
}

function withKeys(doc: StudioDocument, keys: Key[]): StudioDocument {
  return withTrack(doc, { keys });
}

function withKey(doc: StudioDocument, index: number, patch: Partial<Key>): StudioDocument {
  return withKeys(doc, doc.track.keys.map((k, i) => (i === index ? { ...k, ...patch } : k)));
}

/** `key` with `tcb` clamped to [−1, 1], or without a `tcb` when all three are 0 (so the document needs no newer format). */
function withTcb(key: Key, tcb: Vec3): Key {
  const { tcb: _, ...plain } = key;
  const clamped = tcb.map((x) => Math.min(1, Math.max(-1, x)) + 0) as Vec3;
  return clamped.every((x) => x === 0) ? plain : { ...plain, tcb: clamped };
}

function withTrack(doc: StudioDocument, patch: Partial<Track>): StudioDocument {
  return freezeDocument({ track: { ...doc.track, ...patch }, view: doc.view });
}

function checkIndex(doc: StudioDocument, index: number): void {
  if (!Number.isInteger(index) || index < 0 || index >= doc.track.keys.length) throw new EditRefused('noSuchKey', { key: index + 1 });
}

function checkNumbers(values: readonly number[]): void {
  if (!values.every(Number.isFinite)) throw new EditRefused('notANumber');
}

/**
 * A bound for the message: to 2 decimals (the timeline's resolution), or whole where that would move it
 * (an opened document's keys closer than 0.01 s), so that a bound is never shown as a neighbour's time.
 */
function shown(t: number): number {
  const rounded = Math.round(t * 100) / 100;
  return Math.abs(rounded - t) <= 1e-9 ? rounded : t;
}
