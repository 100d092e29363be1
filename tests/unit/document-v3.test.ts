// Format version 3: the track's timing. Written as 3 only when the timing is not the keys' own; files and links of
// version 3 (fixtures as this build writes them) open unchanged and are written back byte for byte.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { decodeHash, encodeToHash, parseDocumentText, serializeDocument } from '../../web/state/persistence/DocumentCodec';
import { parseDocument } from '../../web/state/persistence/documentSchema';
import { canonicalize } from '../../web/state/persistence/canonicalDocument';
import { applyEdit } from '../../web/state/document/applyEdit';
import { DEFAULT_VIEW, defaultDocument } from '../../web/state/document/StudioDocument';
import { toSavedDocument } from '../../web/state/persistence/documentIo';
import { canonicalStudioDocument } from '../../web/state/persistence/canonicalStudioDocument';
import type { Track } from '../../web/core/types';

const dir = 'tests/fixtures/documents/v3';
const read = (name: string): string => readFileSync(`${dir}/${name}`, 'utf8');
const TRACK: Track = { keys: [{ time: 0, position: [0, 0, 0], rotation: [0, 0, 0, 1] }, { time: 1, position: [1, 2, 0], rotation: [0, 0, 0, 1] }], position: 'hermite', orientation: 'slerp' };

describe('format version 3', () => {
  it('the fixtures open to the same document and are written back byte for byte', () => {
    const opened = JSON.parse(read('opened.json')) as unknown;
    const file = parseDocumentText(read('file.json'));
    const link = decodeHash(read('link.txt').trim());
    expect(file.ok && file.document).toEqual(opened);
    expect(link.ok && link.document).toEqual(opened);
    if (!file.ok || !link.ok) throw new Error('refused');
    expect(serializeDocument(file.document)).toBe(read('file.json'));
    expect(encodeToHash(link.document)).toBe(read('link.txt').trim());
  });

  it('a timing is written as 3; the keys\' own timing (or none) as the oldest version that holds the rest', () => {
    const with_ = (timing: Track['timing']) => canonicalize({ v: 1, track: { ...TRACK, timing }, view: DEFAULT_VIEW });
    expect(with_({ mode: 'constant-speed', ease: 'none', easeScope: 'whole' }).v).toBe(3);
    expect(with_({ mode: 'keys', ease: 'sine', easeScope: 'segment' }).v).toBe(3);
    expect(with_({ mode: 'keys', ease: 'none', easeScope: 'whole' })).toEqual(with_(undefined));
    expect(with_(undefined).v).toBe(1);
  });

  it('a member left out takes its default; a version 2 document with a timing drops it (an unknown field there)', () => {
    const partial = parseDocument({ v: 3, track: { ...TRACK, timing: { mode: 'constant-speed' } } });
    expect(partial.ok && partial.document.track.timing).toEqual({ mode: 'constant-speed', ease: 'none', easeScope: 'whole' });
    const older = parseDocument({ v: 2, track: { ...TRACK, timing: { mode: 'constant-speed' } } });
    expect(older.ok && older.document.track.timing).toBeUndefined();
  });

  it('one edit sets a member and keeps the others; back to the default removes the field', () => {
    const speed = applyEdit(defaultDocument(), { type: 'setTiming', timing: { mode: 'constant-speed' } });
    expect(speed.track.timing).toEqual({ mode: 'constant-speed', ease: 'none', easeScope: 'whole' });
    const eased = applyEdit(speed, { type: 'setTiming', timing: { ease: 'constant-acceleration' } });
    expect(eased.track.timing).toEqual({ mode: 'constant-speed', ease: 'constant-acceleration', easeScope: 'whole' });
    expect(toSavedDocument(eased).v).toBe(3);
    const back = applyEdit(applyEdit(eased, { type: 'setTiming', timing: { mode: 'keys' } }), { type: 'setTiming', timing: { ease: 'none' } });
    expect(toSavedDocument(back).track.timing).toBeUndefined();
    expect(toSavedDocument(back).v).toBe(1);
    expect(canonicalStudioDocument(back).track.timing).toBeUndefined(); // as the store keeps it
  });
});
