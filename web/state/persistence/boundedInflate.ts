import { Inflate } from 'fflate';
import { concatChunks, INFLATE_STEP as STEP, type InflateResult } from './inflateResult';

/**
 * Raw DEFLATE `data` expanded, stopping as soon as the output passes `maxBytes` (a deflate bomb
 * costs a few steps, not its full size). 'invalid' for corrupt or truncated data, and for data that
 * goes on after the stream's final block: `data` must be exactly one stream.
 */
export function inflateBounded(data: Uint8Array, maxBytes: number): InflateResult {
  const result = expand(data, maxBytes);
  return result.ok && endsEarly(data, maxBytes) ? { ok: false, reason: 'invalid' } : result;
}

/**
 * True when the stream in `data` is over before its last byte. fflate ignores bytes after the final
 * block and does not tell where it ended, but it refuses a stream cut short (it checks each code
 * against the end of its input), and a stream decodes the same from any input that holds all of it:
 * so the stream ends within `data`'s last byte exactly when `data` without that byte fails.
 */
function endsEarly(data: Uint8Array, maxBytes: number): boolean {
  return expand(data.subarray(0, data.length - 1), maxBytes).ok;
}

function expand(data: Uint8Array, maxBytes: number): InflateResult {
  const chunks: Uint8Array[] = [];
  let size = 0;
  let ended = false;
  const inflate = new Inflate((chunk, final) => {
    chunks.push(chunk);
    size += chunk.length;
    ended ||= final;
  });
  try {
    for (let at = 0; at < data.length && size <= maxBytes; at += STEP) {
      inflate.push(data.subarray(at, at + STEP), at + STEP >= data.length);
    }
  } catch {
    return { ok: false, reason: 'invalid' };
  }
  if (size > maxBytes) return { ok: false, reason: 'tooLarge' };
  if (!ended) return { ok: false, reason: 'invalid' };
  return { ok: true, bytes: concatChunks(chunks, size) };
}
