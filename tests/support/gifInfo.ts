// Reads a GIF's structure (not its pixels): the logical screen size, and per image its delay (centiseconds).

export interface GifInfo {
  readonly width: number;
  readonly height: number;
  /** One delay per image descriptor, from the graphic control extension before it (0 when there is none). */
  readonly delays: readonly number[];
  /** Whether the file loops (a NETSCAPE2.0 application extension). */
  readonly loops: boolean;
}

/** Skips a run of data sub-blocks at `at`; returns the offset after the terminator. */
function skipSubBlocks(b: Uint8Array, at: number): number {
  while (b[at] !== 0) at += b[at] + 1;
  return at + 1;
}

export function gifInfo(b: Uint8Array): GifInfo {
  const text = (from: number, n: number) => String.fromCharCode(...b.subarray(from, from + n));
  if (!text(0, 6).startsWith('GIF8')) throw new Error('not a GIF');
  const u16 = (at: number) => b[at] | (b[at + 1] << 8);
  const tableSize = (packed: number) => (packed & 0x80 ? 3 * 2 ** ((packed & 7) + 1) : 0);
  let at = 13 + tableSize(b[10]);
  const delays: number[] = [];
  let delay = 0;
  let loops = false;
  for (;;) {
    const block = b[at];
    if (block === 0x3b) break;
    if (at >= b.length) throw new Error('GIF without a trailer');
    if (block === 0x21) {
      const label = b[at + 1];
      if (label === 0xf9) delay = u16(at + 4);
      if (label === 0xff && text(at + 3, 11) === 'NETSCAPE2.0') loops = true;
      at = skipSubBlocks(b, at + 2);
    } else if (block === 0x2c) {
      delays.push(delay);
      delay = 0;
      at += 10 + tableSize(b[at + 9]);
      at = skipSubBlocks(b, at + 1); // after the LZW minimum code size
    } else {
      throw new Error(`unknown GIF block 0x${block.toString(16)} at ${at}`);
    }
  }
  return { width: u16(6), height: u16(8), delays, loops };
}
