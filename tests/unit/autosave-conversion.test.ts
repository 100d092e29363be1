// The editor's document and the saved one: the store keeps documents canonical, so whatever the user
// made comes back from a link, a file or the autosave with exactly the same numbers.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { canonicalize } from '../../web/state/persistence/canonicalDocument';
import { canonicalStudioDocument } from '../../web/state/persistence/canonicalStudioDocument';
import { decodeHash, encodeToHash, parseDocumentText, serializeDocument } from '../../web/state/persistence/DocumentCodec';
import { fromSavedDocument, sceneOf, toSavedDocument, workKey } from '../../web/state/persistence/documentIo';
import { MAX_KEYS } from '../../web/state/persistence/documentSchema';
import { type SavedDocument } from '../../web/state/persistence/savedDocument';
import type { Edit } from '../../web/state/document/Edit';
import { checkSavable, UnsavableDocument } from '../../web/state/persistence/savableDocument';
import { defaultDocument, freezeDocument } from '../../web/state/document/StudioDocument';
import { quatArb, trackArb, vec3Arb } from '../support/arbitraries';
import { newStore } from '../support/newStore';


const camera = { position: [7.4, 7.2, 13.6], target: [1.2, 1.9, 0.6] } as SavedDocument['camera'];
const model = { kind: 'builtin' as const, name: 'airplane' };

/** Edits as a gizmo or a typed field makes them: any numbers, full precision. */
const editArb: fc.Arbitrary<Edit> = fc.oneof(
  fc.record({ type: fc.constant('moveKey' as const), index: fc.integer({ min: 0, max: 4 }), position: vec3Arb }),
  fc.record({ type: fc.constant('rotateKey' as const), index: fc.integer({ min: 0, max: 4 }), rotation: quatArb }),
  fc.record({ type: fc.constant('retimeKey' as const), index: fc.integer({ min: 0, max: 4 }), time: fc.double({ min: 0, max: 8, noNaN: true }), clamp: fc.constant(true) }),
  fc.record({ type: fc.constant('addKey' as const), position: vec3Arb, rotation: quatArb, after: fc.integer({ min: -1, max: 5 }) }),
  fc.record({ type: fc.constant('setView' as const), options: fc.record({ playbackSpeed: fc.double({ min: 0.1, max: 4, noNaN: true }) }) }),
);

describe('the store keeps canonical documents', () => {
  it('so that a link, a file and the autosave give back exactly the edited document', () => {
    fc.assert(fc.property(fc.array(editArb, { minLength: 1, maxLength: 12 }), (edits) => {
      const store = newStore();
      for (const edit of edits) store.apply(edit);
      const doc = store.document;
      const saved = toSavedDocument(doc, { camera, model });
      const fromLink = decodeHash(encodeToHash(saved));
      const fromFile = parseDocumentText(serializeDocument(saved));
      const fromStorage = parseDocumentText(JSON.stringify(saved));
      for (const result of [fromLink, fromFile, fromStorage]) {
        expect(result.ok).toBe(true);
        if (!result.ok) return;
        expect(result.notes).toEqual([]);
        expect(fromSavedDocument(result.document)).toEqual(doc);
        expect(sceneOf(result.document)).toEqual({ camera, model });
      }
    }), { numRuns: 200 });
  });

  it('rounds what an edit brings in (6 significant digits), and leaves times exact', () => {
    const store = newStore();
    store.apply({ type: 'moveKey', index: 1, position: [1.23456789, -0.000123456789, 100.0000001] });
    store.apply({ type: 'retimeKey', index: 1, time: 2.123456789, clamp: false });
    expect(store.document.track.keys[1].position).toEqual([1.23457, -0.000123457, 100]);
    expect(store.document.track.keys[1].time).toBe(2.123456789);
  });

  it('keeps the unchanged parts of a document as they are (no recompile for a view edit)', () => {
    const store = newStore();
    const { track } = store.document;
    store.apply({ type: 'setView', options: { showLabels: false } });
    expect(store.document.track).toBe(track);
    store.apply({ type: 'moveKey', index: 3, position: [1, 2, 3] });
    const keys = store.document.track.keys;
    expect(keys.filter((k, i) => k === track.keys[i]).length).toBe(4);
    expect(Object.isFrozen(keys[3])).toBe(true);
  });

  it('canonicalStudioDocument is canonicalize on the editor\'s fields, and idempotent', () => {
    fc.assert(fc.property(trackArb(1, 12), (track) => {
      const doc = freezeDocument({ track, view: defaultDocument().view });
      const canonical = canonicalStudioDocument(doc);
      const { v: _, ...expected } = canonicalize({ v: 1, ...doc });
      expect(canonical).toEqual(expected);
      expect(canonicalStudioDocument(canonical, canonical)).toBe(canonical);
    }), { numRuns: 200 });
  });
});

describe('documentIo', () => {
  it('workKey compares the work, not the camera', () => {
    const a = toSavedDocument(defaultDocument(), { camera });
    const b = toSavedDocument(defaultDocument(), { camera: { position: [0, 5, 5], target: [0, 0, 0] } });
    expect(workKey(a)).toBe(workKey(b));
    expect(workKey(a)).toBe(workKey(fromSavedDocument(a)));
    expect(workKey(a)).not.toBe(workKey({ ...a, view: { ...a.view, loop: false } }));
  });

  it('sceneOf leaves out what a document does not have', () => {
    expect(sceneOf(toSavedDocument(defaultDocument()))).toEqual({});
  });
});

describe('checkSavable', () => {
  it('refuses an edit that would make a document the format cannot hold', () => {
    const store = newStore();
    const refusals: unknown[] = [];
    store.onRefused(({ error }) => refusals.push(error));
    const keys = Array.from({ length: MAX_KEYS }, (_, i) => ({ time: i, position: [0, 0, 0] as [number, number, number], rotation: [0, 0, 0, 1] as [number, number, number, number] }));
    expect(store.apply({ type: 'replaceDocument', document: { ...defaultDocument(), track: { ...defaultDocument().track, keys } } })).toBe(true);
    expect(store.apply({ type: 'addKey', position: [0, 0, 0], rotation: [0, 0, 0, 1] })).toBe(false);
    expect(refusals[0]).toBeInstanceOf(UnsavableDocument);
    expect((refusals[0] as UnsavableDocument).error).toMatchObject({ reason: 'tooManyKeys', params: { count: MAX_KEYS + 1, max: MAX_KEYS } });
    expect(store.document.track.keys).toHaveLength(MAX_KEYS);
  });
});
