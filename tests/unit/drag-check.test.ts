// The drag step's check (checkDragStep) against the format's whole check (checkSavable): over documents made
// from savable ones by preview edits (and by any edit), one accepts exactly what the other accepts, and a
// refusal has the same reason, path, parameters and message.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { Quat, Vec3 } from '../../web/core/types';
import { applyEdit } from '../../web/state/document/applyEdit';
import type { Edit } from '../../web/state/document/Edit';
import { defaultDocument, freezeDocument, MAX_PLAYBACK_SPEED, type StudioDocument } from '../../web/state/document/StudioDocument';
import { canonicalStudioDocument } from '../../web/state/persistence/canonicalStudioDocument';
import { MAX_KEYS, MAX_MAGNITUDE } from '../../web/state/persistence/documentSchema';
import { checkDragStep, checkSavable, UnsavableDocument } from '../../web/state/persistence/savableDocument';
import { trackArb } from '../support/arbitraries';

/** What a check says of `doc`: null, or the refusal's DocumentError. */
function verdict(check: (doc: StudioDocument) => void, doc: StudioDocument): unknown {
  try {
    check(doc);
    return null;
  } catch (error) {
    if (!(error instanceof UnsavableDocument)) throw error;
    return { ...error.error, text: error.message };
  }
}

/** Numbers a drag can produce, and the ones just past what the format holds. */
const number = fc.oneof(
  fc.double({ min: -10, max: 10, noNaN: true }),
  fc.double({ noNaN: false }),
  fc.constantFrom(0, -0, MAX_MAGNITUDE, -MAX_MAGNITUDE, MAX_MAGNITUDE + 1, 1.0000049e6, 1.000005e6, NaN, Infinity, -Infinity, 1e-7),
);
const vec3 = fc.tuple(number, number, number) as fc.Arbitrary<Vec3>;
const quat = fc.oneof(fc.tuple(number, number, number, number), fc.constant([0, 0, 0, 0])) as fc.Arbitrary<Quat>;
const index = fc.integer({ min: 0, max: 11 });
const time = fc.oneof(number, fc.double({ min: 0, max: 12, noNaN: true }));

/** The edits a drag previews: gizmo moves and turns, timeline drags (clamped), the speed slider. */
const previewEdit: fc.Arbitrary<Edit> = fc.oneof(
  fc.record({ type: fc.constant('moveKey' as const), index, position: vec3 }),
  fc.record({ type: fc.constant('rotateKey' as const), index, rotation: quat }),
  fc.record({ type: fc.constant('retimeKey' as const), index, time, clamp: fc.constant(true) }),
  fc.record({ type: fc.constant('setView' as const), options: fc.record({ playbackSpeed: fc.oneof(number, fc.double({ min: 0, max: MAX_PLAYBACK_SPEED + 1 })) }) }),
);
/** Every other edit the store takes, for good measure. */
const anyEdit: fc.Arbitrary<Edit> = fc.oneof(
  previewEdit,
  fc.record({ type: fc.constant('retimeKey' as const), index, time, clamp: fc.constant(false) }),
  fc.record({ type: fc.constant('addKey' as const), position: vec3, rotation: quat, after: fc.option(index, { nil: undefined }) }),
  fc.record({ type: fc.constant('deleteKey' as const), index }),
);

/** A savable canonical document, as the store holds. */
const savable = trackArb(1, 12).map((track) => canonicalStudioDocument(freezeDocument({ track, view: defaultDocument().view })))
  .filter((doc) => verdict(checkSavable, doc) === null);

/** The document the store would check after `edit` (null when the edit itself refuses). */
function candidate(doc: StudioDocument, edit: Edit): StudioDocument | null {
  try {
    return canonicalStudioDocument(applyEdit(doc, edit), doc);
  } catch {
    return null;
  }
}

describe('checkDragStep', () => {
  it('accepts and refuses exactly as checkSavable over preview edits of savable documents, with the same error', () => {
    fc.assert(fc.property(savable, fc.array(previewEdit, { minLength: 1, maxLength: 6 }), (start, edits) => {
      let doc = start;
      for (const edit of edits) {
        const next = candidate(doc, edit);
        if (!next) continue;
        const full = verdict(checkSavable, next);
        expect(verdict(checkDragStep, next)).toEqual(full);
        if (full === null) doc = next; // the store goes on from an accepted step only
      }
    }), { numRuns: 300 });
  });

  it('agrees with checkSavable after any edit too', () => {
    fc.assert(fc.property(savable, anyEdit, (doc, edit) => {
      const next = candidate(doc, edit);
      if (next) expect(verdict(checkDragStep, next)).toEqual(verdict(checkSavable, next));
    }), { numRuns: 300 });
  });

  it('refuses what each rule of the format refuses, with its reason', () => {
    const base = defaultDocument();
    const keys = base.track.keys;
    const withKeys = (k: typeof keys) => canonicalStudioDocument({ ...base, track: { ...base.track, keys: k } });
    const cases: [StudioDocument, string][] = [
      [withKeys([]), 'noKeys'],
      [withKeys(Array.from({ length: MAX_KEYS + 1 }, (_, i) => ({ ...keys[0], time: i }))), 'tooManyKeys'],
      [withKeys([keys[0], { ...keys[1], time: keys[0].time + 5e-7 }]), 'keysTooClose'],
      [withKeys([keys[0], { ...keys[1], time: keys[0].time }]), 'timesNotIncreasing'],
      [withKeys([{ ...keys[0], position: [2e6, 0, 0] }]), 'outOfRange'],
      [withKeys([{ ...keys[0], time: NaN }]), 'badNumber'],
      [withKeys([{ ...keys[0], rotation: [0, 0, 0, 0] }]), 'zeroRotation'],
      [canonicalStudioDocument({ ...base, view: { ...base.view, playbackSpeed: 100 } }), 'outOfRange'],
    ];
    for (const [doc, reason] of cases) {
      const full = verdict(checkSavable, doc) as { reason: string };
      expect(full.reason).toBe(reason);
      expect(verdict(checkDragStep, doc)).toEqual(full);
    }
  });
});
