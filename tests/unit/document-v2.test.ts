// Format version 2: the tangent modes beyond the lecture and each key's TCB values; written as version 1
// when the track needs nothing of version 2.
import { describe, expect, it } from 'vitest';
import { decodeHash, encodeToHash, parseDocumentText, serializeDocument } from '../../web/state/persistence/DocumentCodec';
import { parseDocument } from '../../web/state/persistence/documentSchema';
import { canonicalize } from '../../web/state/persistence/canonicalDocument';
import { CURRENT_VERSION, type SavedDocument } from '../../web/state/persistence/savedDocument';
import { DEFAULT_VIEW } from '../../web/state/document/StudioDocument';
import type { Key, Track } from '../../web/core/types';

const KEYS: Key[] = [
  { time: 0, position: [0, 0, 0], rotation: [0, 0, 0, 1] },
  { time: 1, position: [1, 2, 0], rotation: [0, 0, 0, 1], tcb: [0.5, -1, 0.25] },
  { time: 2, position: [3, 0, 1], rotation: [0, 0, 0, 1] },
];
const saved = (track: Track): SavedDocument => canonicalize({ v: 2, track, view: DEFAULT_VIEW });
const json = (v: number, track: unknown): unknown => ({ v, track, view: {} });

describe('format version 2', () => {
  it('a track with TCB values or a new tangent mode is written as 2, one with the lecture\'s methods only as 1', () => {
    expect(saved({ keys: KEYS, position: 'hermite', orientation: 'slerp', tangents: 'tcb' }).v).toBe(2);
    expect(saved({ keys: KEYS, position: 'linear', orientation: 'slerp' }).v).toBe(2);
    const plain = KEYS.map(({ tcb: _, ...k }) => k);
    expect(saved({ keys: plain, position: 'hermite', orientation: 'slerp', tangents: 'clamped' }).v).toBe(2);
    expect(saved({ keys: plain, position: 'hermite', orientation: 'slerp', tangents: 'sample-code-axis' }).v).toBe(1);
  });

  it('keeps the TCB values through a link and a file', () => {
    const doc = saved({ keys: KEYS, position: 'hermite', orientation: 'euler', tangents: 'tcb' });
    const link = decodeHash(encodeToHash(doc));
    const file = parseDocumentText(serializeDocument(doc));
    expect(link.ok && link.document).toEqual(doc);
    expect(file.ok && file.document).toEqual(doc);
    expect(doc.track.keys[1].tcb).toEqual([0.5, -1, 0.25]);
  });

  it.each([
    ['above 1', [0, 1.01, 0]],
    ['below −1', [-2, 0, 0]],
    ['not finite (JSON null)', [0, null, 0]],
    ['a string', ['0', 0, 0]],
  ])('refuses TCB values %s, naming the key', (_, tcb) => {
    const result = parseDocument(json(2, { keys: [KEYS[0], { ...KEYS[1], tcb }], position: 'hermite', orientation: 'slerp', tangents: 'tcb' }));
    expect(result.ok).toBe(false);
    if (!result.ok) expect(result.error).toMatchObject({ reason: 'badTcb', path: 'track.keys[1].tcb', params: { key: 2 } });
  });

  it('refuses TCB values that are not three', () => {
    const result = parseDocument(json(2, { keys: [{ ...KEYS[0], tcb: [0, 0] }], position: 'linear', orientation: 'none' }));
    expect(!result.ok && result.error).toMatchObject({ reason: 'badField', params: { expected: 'threeNumbers', key: 1 } });
  });

  it('reads version 1 as before: the new tangent modes unknown there, a tcb field dropped', () => {
    const clamped = parseDocument(json(1, { keys: KEYS.slice(0, 1), position: 'hermite', orientation: 'slerp', tangents: 'clamped' }));
    expect(!clamped.ok && clamped.error).toMatchObject({ reason: 'unknownMethod', params: { field: 'tangents', value: 'clamped' } });
    const dropped = parseDocument(json(1, { keys: KEYS, position: 'hermite', orientation: 'slerp' }));
    expect(dropped.ok && dropped.document.track.keys[1]).toEqual({ time: 1, position: [1, 2, 0], rotation: [0, 0, 0, 1] });
    expect(dropped.ok && dropped.document.v).toBe(1);
  });

  it('refuses a version after the current one as newer', () => {
    const result = parseDocument(json(CURRENT_VERSION + 1, { keys: KEYS, position: 'linear', orientation: 'none' }));
    expect(!result.ok && result.error).toMatchObject({ reason: 'newerVersion', params: { version: CURRENT_VERSION + 1, supported: CURRENT_VERSION } });
  });
});
