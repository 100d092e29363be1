// The embedded player's link reader (readLink: the browser's own inflater, no fflate) gives decodeHash's answer for
// every hash: the same document, or the same refusal with the same reason, stage and bound.
import { deflateRawSync } from 'node:zlib';
import fc from 'fast-check';
import { zlibSync } from 'fflate';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { encodeBase64url } from '../../web/state/persistence/base64url';
import { inflateBounded } from '../../web/state/persistence/boundedInflate';
import { decodeHash, encodeToHash, MAX_DOCUMENT_BYTES } from '../../web/state/persistence/DocumentCodec';
import { readLink } from '../../web/state/persistence/linkReader';
import { inflateStreamBounded } from '../../web/state/persistence/streamInflate';
import { defaultDocument } from '../../web/state/document/StudioDocument';

const sampleHash = encodeToHash({ v: 1, ...structuredClone(defaultDocument()), camera: { position: [0, 6, 14], target: [0, 2, 0] } });
const concat = (a: Uint8Array, b: Uint8Array): Uint8Array => new Uint8Array([...a, ...b]);
/** Both inflaters' answers on `data`, bytes as hex (deep equality of long arrays is slow). */
async function bothInflaters(data: Uint8Array, max: number): Promise<[string, string]> {
  const text = (r: Awaited<ReturnType<typeof inflateStreamBounded>>) => (r.ok ? Buffer.from(r.bytes).toString('hex') : r.reason);
  return [text(await inflateStreamBounded(data, max)), text(inflateBounded(data, max))];
}
async function expectSameAnswer(hash: string): Promise<void> {
  expect(await readLink(hash), hash.slice(0, 80)).toEqual(decodeHash(hash));
}

describe('the player\'s link reader', () => {
  afterEach(() => vi.unstubAllGlobals());

  it('expands any DEFLATE stream as fflate does, and refuses it cut short or with anything after it', async () => {
    await fc.assert(fc.asyncProperty(fc.uint8Array({ maxLength: 3000 }), fc.integer({ min: 0, max: 9 }), fc.uint8Array({ minLength: 1, maxLength: 20 }), fc.nat(), async (content, level, tail, cut) => {
      const stream = new Uint8Array(deflateRawSync(content, { level }));
      const [whole, same] = await bothInflaters(stream, 1 << 22);
      expect(whole).toBe(Buffer.from(content).toString('hex'));
      expect(same).toBe(whole);
      const [tailed, fflateTailed] = await bothInflaters(concat(stream, tail), 1 << 22);
      expect([tailed, fflateTailed]).toEqual(['invalid', 'invalid']);
      const [short, fflateShort] = await bothInflaters(stream.subarray(0, cut % stream.length), 1 << 22);
      expect([short, fflateShort]).toEqual(['invalid', 'invalid']);
    }), { numRuns: 300 });
  });

  it('refuses random bytes as fflate does, and stops past the bound as it does', async () => {
    await fc.assert(fc.asyncProperty(fc.uint8Array({ maxLength: 200 }), async (bytes) => {
      const [stream, fflate] = await bothInflaters(bytes, 1 << 16);
      expect(stream).toBe(fflate);
    }), { numRuns: 300 });
    const bomb = zlibSync(new Uint8Array(50_000_000));
    const started = performance.now();
    expect(await readLink(`#d=${encodeBase64url(bomb)}`)).toMatchObject({ ok: false, error: { reason: 'tooLong', params: { limit: 'documentBytes', max: MAX_DOCUMENT_BYTES } } });
    expect(performance.now() - started, 'a bomb stops early').toBeLessThan(2000);
  });

  it('answers as decodeHash for a real link, each character of it changed, left out or cut, and no link at all', async () => {
    await expectSameAnswer(sampleHash);
    expect(await readLink(sampleHash)).toMatchObject({ ok: true });
    for (const hash of ['', '#embed=1', '#d=', '#d=AAAA', `#d=${'A'.repeat(200_001)}`, `${sampleHash}&autoplay`]) await expectSameAnswer(hash);
    for (let at = 3; at < sampleHash.length; at += 2) {
      await expectSameAnswer(`${sampleHash.slice(0, at)}${sampleHash[at] === 'A' ? 'B' : 'A'}${sampleHash.slice(at + 1)}`);
      await expectSameAnswer(sampleHash.slice(0, at) + sampleHash.slice(at + 1));
      await expectSameAnswer(sampleHash.slice(0, at));
    }
  });

  it('falls back on fflate where the browser has no raw DEFLATE stream', async () => {
    vi.stubGlobal('DecompressionStream', class { constructor() { throw new TypeError('Unsupported compression format'); } });
    for (const hash of [sampleHash, '#d=AAAA', sampleHash.slice(0, -3)]) await expectSameAnswer(hash);
    vi.stubGlobal('DecompressionStream', undefined);
    await expectSameAnswer(sampleHash);
  });
});
