/**
 * The zlib frame (RFC 1950) around raw DEFLATE: a 2-byte header and an Adler-32 of the content at
 * the end. fflate writes it but does not verify the checksum when reading, so we do: a link with one
 * character changed then fails as a bad link instead of loading as another document.
 */

/** The Adler-32 checksum of `bytes`. */
export function adler32(bytes: Uint8Array): number {
  let a = 1;
  let b = 0;
  const MOD = 65521;
  // 5552 is the longest run whose sums cannot overflow before the modulo (as zlib does).
  for (let start = 0; start < bytes.length; start += 5552) {
    const end = Math.min(start + 5552, bytes.length);
    for (let i = start; i < end; i++) {
      a += bytes[i];
      b += a;
    }
    a %= MOD;
    b %= MOD;
  }
  return ((b << 16) | a) >>> 0;
}

/**
 * The bytes between the header and the checksum of a zlib frame (they must be one raw DEFLATE stream
 * exactly, which inflateBounded checks), or undefined when the header is not zlib's (deflate, no preset dictionary).
 */
export function unwrapZlib(frame: Uint8Array): { body: Uint8Array; checksum: number } | undefined {
  if (frame.length < 6) return undefined;
  const cmf = frame[0];
  const flg = frame[1];
  if ((cmf & 0x0f) !== 8 || (cmf >> 4) > 7 || ((cmf << 8) | flg) % 31 !== 0 || (flg & 0x20) !== 0) return undefined;
  const n = frame.length;
  const checksum = ((frame[n - 4] << 24) | (frame[n - 3] << 16) | (frame[n - 2] << 8) | frame[n - 1]) >>> 0;
  return { body: frame.subarray(2, n - 4), checksum };
}
