// A link's zlib frame is exactly a header, one DEFLATE stream and its Adler-32: nothing before the checksum or after it.
import { constants, deflateRawSync, deflateSync } from 'node:zlib';
import fc from 'fast-check';
import { deflateSync as fflateDeflate, zlibSync } from 'fflate';
import { describe, expect, it } from 'vitest';
import { encodeBase64url } from '../../web/state/persistence/base64url';
import { inflateBounded } from '../../web/state/persistence/boundedInflate';
import { decodeHash, encodeToHash } from '../../web/state/persistence/DocumentCodec';
import type { SavedDocument } from '../../web/state/persistence/savedDocument';
import { defaultDocument } from '../../web/state/document/StudioDocument';
import { adler32 } from '../../web/state/persistence/zlibFrame';

const sample: SavedDocument = { v: 1, ...structuredClone(defaultDocument()), model: { kind: 'builtin', name: 'airplane' } };
const json = new TextEncoder().encode(JSON.stringify(sample));
const frame = zlibSync(json, { level: 9 });
const BAD_LINK = { ok: false, error: { reason: 'badLink', params: { stage: 'deflate' } } };

const link = (bytes: Uint8Array): string => `#d=${encodeBase64url(bytes)}`;
const concat = (...parts: readonly Uint8Array[]): Uint8Array => new Uint8Array(Buffer.concat(parts));
const hex = (bytes: Uint8Array): string => Buffer.from(bytes).toString('hex');
/** The bytes `data` expands to as hex (deep equality of long arrays is slow), or the reason it does not. */
const expanded = (data: Uint8Array): string => {
  const result = inflateBounded(data, 1 << 22);
  return result.ok ? hex(result.bytes) : result.reason;
};
const bigEndian = (value: number): Uint8Array => new Uint8Array([value >>> 24, (value >>> 16) & 255, (value >>> 8) & 255, value & 255]);
/** A zlib frame of `deflated` (raw DEFLATE), with `junk` before a checksum that is right for `content`. */
const framed = (deflated: Uint8Array, content: Uint8Array, junk: Uint8Array = new Uint8Array()): Uint8Array =>
  concat(frame.subarray(0, 2), deflated, junk, bigEndian(adler32(content)));

describe('the zlib frame of a link', () => {
  it('opens when the frame is exact', () => {
    expect(decodeHash(link(frame))).toMatchObject({ ok: true });
    expect(decodeHash(link(framed(fflateDeflate(json), json)))).toMatchObject({ ok: true });
  });

  it('is refused with bytes appended after the checksum', () => {
    for (const tail of [[0], [1, 2, 3], [0, 0, 0, 0], [...frame.subarray(-4)], [...frame]]) {
      expect(decodeHash(link(concat(frame, new Uint8Array(tail))))).toMatchObject(BAD_LINK);
    }
  });

  it('is refused with junk inserted before a checksum that is right for the content', () => {
    const deflated = fflateDeflate(json, { level: 9 });
    for (const junk of [[0], [0xff], [3, 0], [...deflated.subarray(0, 8)], [...frame.subarray(-4)]]) {
      expect(decodeHash(link(framed(deflated, json, new Uint8Array(junk))))).toMatchObject(BAD_LINK);
    }
  });

  it('is refused when the payload is doubled, as bytes or as text', () => {
    expect(decodeHash(link(concat(frame, frame)))).toMatchObject(BAD_LINK);
    const payload = encodeToHash(sample).slice(3);
    expect(decodeHash(`#d=${payload}${payload}`)).toMatchObject({ ok: false, error: { reason: 'badLink' } });
    // A frame of a whole number of 3-byte groups doubles as text into exactly the doubled bytes.
    const aligned = Array.from({ length: 30 }, (_, spaces) => zlibSync(new TextEncoder().encode(JSON.stringify(sample) + ' '.repeat(spaces)), { level: 9 }))
      .find((bytes) => bytes.length % 3 === 0)!;
    expect(decodeHash(link(aligned))).toMatchObject({ ok: true });
    expect(decodeHash(`${link(aligned)}${link(aligned).slice(3)}`)).toMatchObject(BAD_LINK);
  });

  it('is refused after a stored (uncompressed) final block too, whose end is byte-aligned', () => {
    const stored = fflateDeflate(json, { level: 0 });
    expect(decodeHash(link(framed(stored, json)))).toMatchObject({ ok: true });
    expect(decodeHash(link(framed(stored, json, new Uint8Array([0]))))).toMatchObject(BAD_LINK);
    expect(decodeHash(link(concat(framed(stored, json), new Uint8Array([7]))))).toMatchObject(BAD_LINK);
  });

  it('opens frames from another encoder (zlib), at every level and strategy, multi-block ones too', () => {
    const big = new TextEncoder().encode(JSON.stringify({ ...sample, notes: Array.from({ length: 3000 }, (_, i) => Math.sin(i) * 1e6) }));
    for (const content of [json, big]) {
      for (const level of [0, 1, 6, 9]) {
        for (const strategy of [constants.Z_DEFAULT_STRATEGY, constants.Z_FIXED, constants.Z_HUFFMAN_ONLY, constants.Z_RLE]) {
          const zlibFrame = new Uint8Array(deflateSync(content, { level, strategy }));
          expect(expanded(zlibFrame.subarray(2, -4))).toBe(hex(content));
          expect(decodeHash(link(concat(zlibFrame, new Uint8Array([0]))))).toMatchObject(BAD_LINK);
        }
      }
    }
  });

  it('is refused with any non-empty tail after any DEFLATE stream, and opens without it', () => {
    fc.assert(fc.property(fc.uint8Array({ maxLength: 3000 }), fc.integer({ min: 0, max: 9 }), fc.uint8Array({ minLength: 1, maxLength: 40 }), (content, level, tail) => {
      const deflated = new Uint8Array(deflateRawSync(content, { level }));
      expect(expanded(deflated)).toBe(hex(content));
      expect(expanded(concat(deflated, tail))).toBe('invalid');
    }), { numRuns: 500 });
  });

  it('refuses every stream cut short, blocks of every kind (what the end check stands on)', () => {
    fc.assert(fc.property(fc.uint8Array({ maxLength: 400 }), fc.integer({ min: 0, max: 9 }), fc.constantFrom(1, 9), (content, level, memLevel) => {
      const deflated = new Uint8Array(deflateRawSync(content, { level, memLevel }));
      for (let length = 0; length < deflated.length; length++) expect(expanded(deflated.subarray(0, length))).toBe('invalid');
    }), { numRuns: 300 });
  });
});
