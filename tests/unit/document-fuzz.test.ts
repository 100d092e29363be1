// Whatever a link, a file or storage holds, the reader answers with a valid document or a typed error.
import fc from 'fast-check';
import { zlibSync } from 'fflate';
import { describe, expect, it } from 'vitest';
import { decodeBase64url, encodeBase64url } from '../../web/state/persistence/base64url';
import { decodeHash, encodeToHash, type LinkResult, parseDocumentText } from '../../web/state/persistence/DocumentCodec';
import { ERROR_REASONS } from '../../web/state/persistence/documentReasons';
import { parseDocument } from '../../web/state/persistence/documentSchema';
import { type SavedDocument } from '../../web/state/persistence/savedDocument';
import { defaultDocument } from '../../web/state/document/StudioDocument';

const BASE64URL = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';
const sample: SavedDocument = {
  v: 1,
  ...structuredClone(defaultDocument()),
  camera: { position: [0, 6, 14], target: [0, 2, 0] },
  model: { kind: 'builtin', name: 'airplane' },
};
const sampleHash = encodeToHash(sample);
const deflated = (bytes: Uint8Array): string => `#d=${encodeBase64url(zlibSync(bytes, { level: 9 }))}`;
const deflatedText = (text: string): string => deflated(new TextEncoder().encode(text));

/** An accepted document is valid as it stands (again accepted, unchanged, no notes); a refusal is typed. */
function expectWellFormed(result: LinkResult): void {
  if (result.ok) {
    expect(parseDocument(result.document)).toEqual({ ok: true, document: result.document, notes: [] });
  } else if (!result.empty) {
    expect(ERROR_REASONS).toContain(result.error.reason);
    expect(typeof result.error.path).toBe('string');
    expect(typeof result.error.message).toBe('string');
  }
}

describe('decodeHash', () => {
  it('finds no document in an empty hash or one without `d`', () => {
    for (const hash of ['', '#', '#embed=1', '#x=1&y=2']) expect(decodeHash(hash)).toEqual({ ok: false, empty: true });
    expect(decodeHash('#d=')).toMatchObject({ ok: false, error: { reason: 'badLink' } });
  });

  it('reads `d` among other parameters, with or without the #', () => {
    const payload = sampleHash.slice(1);
    for (const hash of [payload, `#embed=1&${payload}`, `${sampleHash}&autoplay`]) expect(decodeHash(hash)).toMatchObject({ ok: true });
  });

  it('survives random strings', () => {
    fc.assert(fc.property(fc.string({ unit: 'binary', maxLength: 300 }), (text) => {
      expectWellFormed(decodeHash(text));
      expectWellFormed(decodeHash(`#d=${text}`));
    }), { numRuns: 3000 });
  });

  it('survives random base64url text and random bytes', () => {
    const base64urlText = fc.string({ unit: fc.constantFrom(...BASE64URL), maxLength: 400 });
    fc.assert(fc.property(base64urlText, fc.uint8Array({ maxLength: 400 }), (text, bytes) => {
      expectWellFormed(decodeHash(`#d=${text}`));
      expectWellFormed(decodeHash(`#d=${encodeBase64url(bytes)}`));
      expectWellFormed(decodeHash(deflated(bytes)));
    }), { numRuns: 3000 });
  });

  it('survives every single-character change, deletion and truncation of a real link', () => {
    for (let at = 3; at < sampleHash.length; at++) {
      for (const char of ['A', 'z', '-', '_', '0', '=', '%']) {
        expectWellFormed(decodeHash(sampleHash.slice(0, at) + char + sampleHash.slice(at + 1)));
      }
      expectWellFormed(decodeHash(sampleHash.slice(0, at) + sampleHash.slice(at + 1)));
      expectWellFormed(decodeHash(sampleHash.slice(0, at)));
    }
  });

  it('never loads a changed link as another document (the zlib checksum catches it)', () => {
    const original = decodeHash(sampleHash);
    let refused = 0;
    for (let at = 3; at < sampleHash.length; at++) {
      for (const char of 'AQgw09-_') {
        if (char === sampleHash[at]) continue;
        const result = decodeHash(sampleHash.slice(0, at) + char + sampleHash.slice(at + 1));
        if (result.ok) expect(result).toEqual(original);
        else refused++;
      }
    }
    expect(refused).toBeGreaterThan(0);
  });

  it('refuses a truncated link rather than loading part of it', () => {
    for (let length = 3; length < sampleHash.length; length++) {
      expect(decodeHash(sampleHash.slice(0, length)).ok).toBe(false);
    }
  });

  it('survives deflated non-JSON and deflated JSON of any shape', () => {
    fc.assert(fc.property(fc.string({ maxLength: 200 }), fc.jsonValue(), (text, json) => {
      expectWellFormed(decodeHash(deflatedText(text)));
      expectWellFormed(decodeHash(deflatedText(JSON.stringify(json))));
      expectWellFormed(decodeHash(deflatedText(JSON.stringify({ v: 1, track: json, view: json }))));
    }), { numRuns: 1000 });
  });

  it('survives a real document with any part replaced by any JSON', () => {
    const paths = [['track'], ['view'], ['camera'], ['model'], ['track', 'keys'], ['track', 'keys', 2], ['track', 'keys', 1, 'rotation'],
      ['track', 'keys', 0, 'time'], ['track', 'keys', 3, 'position', 1], ['view', 'playbackSpeed'], ['camera', 'target'], ['model', 'name']];
    fc.assert(fc.property(fc.constantFrom(...paths), fc.jsonValue(), (path, json) => {
      const copy = structuredClone(sample) as unknown as Record<string | number, unknown>;
      const parent = path.slice(0, -1).reduce<Record<string | number, unknown>>((node, name) => node[name] as Record<string | number, unknown>, copy);
      parent[path[path.length - 1]] = json;
      expectWellFormed(decodeHash(deflatedText(JSON.stringify(copy))));
    }), { numRuns: 2000 });
  });

  it('stops a deflate bomb (50 MB of zeros in ~50 KB) early', () => {
    const bomb = deflated(new Uint8Array(50_000_000));
    const started = performance.now();
    expect(decodeHash(bomb)).toMatchObject({ ok: false, error: { reason: 'tooLong', params: { limit: 'documentBytes' } } });
    expect(bomb.length).toBeLessThan(100_000);
    expect(performance.now() - started).toBeLessThan(1000);
  });

  it('drops __proto__ keys and pollutes nothing', () => {
    const text = JSON.stringify(sample)
      .replace('{"v":1', '{"__proto__":{"polluted":true},"v":1')
      .replace('"view":{', '"view":{"__proto__":{"loop":"x"},');
    const result = decodeHash(deflatedText(text));
    expectWellFormed(result);
    expect(result).toMatchObject({ ok: true, document: { view: { loop: true } } });
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
  });
});

describe('parseDocument and parseDocumentText', () => {
  it('survive any value, any text', () => {
    fc.assert(fc.property(fc.anything({ withNullPrototype: true, withObjectString: true }), fc.string({ maxLength: 200 }), (value, text) => {
      expectWellFormed(parseDocument(value));
      expectWellFormed(parseDocument({ v: 1, track: value, view: value }));
      expectWellFormed(parseDocumentText(text));
    }), { numRuns: 2000 });
  });
});

describe('base64url', () => {
  it('round-trips any bytes and has one text per byte string', () => {
    fc.assert(fc.property(fc.uint8Array({ maxLength: 100 }), (bytes) => {
      const text = encodeBase64url(bytes);
      expect(text).toMatch(/^[A-Za-z0-9_-]*$/);
      expect(decodeBase64url(text)).toEqual(bytes);
      expect(text).toBe(Buffer.from(bytes).toString('base64url'));
    }));
    expect(decodeBase64url('AB')).toBeNull(); // the unused low bits of 'B' are not zero
    expect(decodeBase64url('A')).toBeNull();
  });
});
