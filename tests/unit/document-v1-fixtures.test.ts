// Version 1 documents as the build before version 2 wrote them (a file, a link, an autosave slot) open
// to the documents that build read from them.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { decodeHash, encodeToHash, parseDocumentText, serializeDocument } from '../../web/state/persistence/DocumentCodec';

const dir = 'tests/fixtures/documents/v1';
const read = (name: string): string => readFileSync(`${dir}/${name}`, 'utf8');
const opened = JSON.parse(read('opened.json')) as Record<'file' | 'link' | 'autosaveSlot', unknown>;

describe('version 1 fixtures', () => {
  const cases = [
    ['file', () => parseDocumentText(read('file.json'))],
    ['link', () => decodeHash(read('link.txt').trim())],
    ['autosaveSlot', () => parseDocumentText(read('autosave-slot.txt'))],
  ] as const;
  it.each(cases)('the %s opens to the same document', (name, open) => {
    const result = open();
    expect(result.ok).toBe(true);
    if (result.ok) expect(result.document).toEqual(opened[name]);
  });

  it('is written back as version 1, byte for byte', () => {
    const file = parseDocumentText(read('file.json'));
    const link = decodeHash(read('link.txt').trim());
    if (!file.ok || !link.ok) throw new Error('refused');
    expect(serializeDocument(file.document)).toBe(read('file.json'));
    expect(encodeToHash(link.document)).toBe(read('link.txt').trim());
  });
});
