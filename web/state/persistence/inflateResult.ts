// What both inflaters of a link give back (boundedInflate.ts with fflate, streamInflate.ts with the browser's own)
// and the pieces they share. Both stop once the output passes a bound and refuse anything but exactly one stream.

export type InflateResult =
  | { readonly ok: true; readonly bytes: Uint8Array }
  | { readonly ok: false; readonly reason: 'tooLarge' | 'invalid' };

/** Compressed bytes fed per step: deflate expands at most ~1032×, so one step adds ~1 MB at worst. */
export const INFLATE_STEP = 1024;

/** The chunks an inflater gave, `size` bytes in all, as one array. */
export function concatChunks(chunks: readonly Uint8Array[], size: number): Uint8Array {
  const bytes = new Uint8Array(size);
  let at = 0;
  for (const chunk of chunks) {
    bytes.set(chunk, at);
    at += chunk.length;
  }
  return bytes;
}
