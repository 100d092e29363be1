// Format version 3's orientation 'squad': a track with it is written as version 3 (the oldest that holds it),
// versions 1 and 2 do not know it, and a version 3 file and link with it open and are written back unchanged.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { decodeHash, encodeToHash, parseDocumentText, serializeDocument } from '../../web/state/persistence/DocumentCodec';
import { parseDocument } from '../../web/state/persistence/documentSchema';
import { canonicalize } from '../../web/state/persistence/canonicalDocument';
import { CURRENT_VERSION } from '../../web/state/persistence/savedDocument';
import { DEFAULT_VIEW } from '../../web/state/document/StudioDocument';
import type { Key } from '../../web/core/types';

const KEYS: Key[] = [
  { time: 0, position: [0, 0, 0], rotation: [0, 0, 0, 1] },
  { time: 1, position: [1, 2, 0], rotation: [0, 0.6, 0, 0.8] },
];
const json = (v: number, orientation: string): unknown => ({ v, track: { keys: KEYS, position: 'linear', orientation }, view: {} });
const read = (name: string): string => readFileSync(`tests/fixtures/documents/v3/${name}`, 'utf8');

describe('the squad orientation in the format', () => {
  it('makes a document version 3; slerp beside it stays at 1', () => {
    expect(canonicalize({ v: 3, track: { keys: KEYS, position: 'linear', orientation: 'squad' }, view: DEFAULT_VIEW }).v).toBe(3);
    expect(canonicalize({ v: 3, track: { keys: KEYS, position: 'linear', orientation: 'slerp' }, view: DEFAULT_VIEW }).v).toBe(1);
  });

  it.each([1, 2])('is an unknown orientation in version %i', (version) => {
    const result = parseDocument(json(version, 'squad'));
    expect(!result.ok && result.error).toMatchObject({ reason: 'unknownMethod', path: 'track.orientation', params: { field: 'orientation', value: 'squad' } });
  });

  it('the version 3 fixtures (a file and a link) open to squad and are written back byte for byte', () => {
    const file = parseDocumentText(read('squad-file.json'));
    const link = decodeHash(read('squad-link.txt').trim());
    if (!file.ok || !link.ok) throw new Error('refused');
    expect(file.document.track.orientation).toBe('squad');
    expect(link.document).toEqual(file.document);
    expect(serializeDocument(file.document)).toBe(read('squad-file.json'));
    expect(encodeToHash(link.document)).toBe(read('squad-link.txt').trim());
  });

  it('refuses a version after this one as newer', () => {
    const result = parseDocument(json(CURRENT_VERSION + 1, 'squad'));
    expect(!result.ok && result.error).toMatchObject({ reason: 'newerVersion', params: { version: CURRENT_VERSION + 1, supported: CURRENT_VERSION } });
  });
});
