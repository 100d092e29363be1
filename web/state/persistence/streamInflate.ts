import { concatChunks, INFLATE_STEP, type InflateResult } from './inflateResult';

/**
 * inflateBounded (boundedInflate.ts) with the browser's own inflater (DecompressionStream), so that the embedded
 * player reads its link without fflate in its first load; with fflate, fetched then, where the browser has no raw
 * DEFLATE stream. The same answers: the bound, and 'invalid' for corrupt or truncated data and for data that goes on
 * after the stream's final block, by the same test (the stream without its last byte must fail).
 */
export async function inflateStreamBounded(data: Uint8Array, maxBytes: number): Promise<InflateResult> {
  if (!hasRawInflate()) return (await import('./boundedInflate')).inflateBounded(data, maxBytes);
  const whole = await expand(data, maxBytes);
  return whole.ok && (await expand(data.subarray(0, data.length - 1), maxBytes)).ok ? { ok: false, reason: 'invalid' } : whole;
}

function hasRawInflate(): boolean {
  try {
    new DecompressionStream('deflate-raw');
    return true;
  } catch {
    return false;
  }
}

async function expand(data: Uint8Array, maxBytes: number): Promise<InflateResult> {
  const stream = new DecompressionStream('deflate-raw');
  const writer = stream.writable.getWriter();
  const reader = stream.readable.getReader();
  const chunks: Uint8Array[] = [];
  let size = 0;
  // A step at a time, the next once the last one's output is read: a deflate bomb stops within a step of the bound.
  const feeding = (async () => {
    for (let at = 0; at < data.length && size <= maxBytes; at += INFLATE_STEP) await writer.write(data.slice(at, at + INFLATE_STEP));
    await writer.close();
  })();
  feeding.catch(() => {}); // a broken stream fails the reading below too
  try {
    for (let part = await reader.read(); !part.done; part = await reader.read()) {
      chunks.push(part.value);
      size += part.value.length;
      if (size > maxBytes) {
        void reader.cancel().catch(() => {});
        return { ok: false, reason: 'tooLarge' };
      }
    }
  } catch {
    return { ok: false, reason: 'invalid' };
  }
  return { ok: true, bytes: concatChunks(chunks, size) };
}
