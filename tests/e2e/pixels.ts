// Pixels of a screenshot: a small PNG decoder (8-bit RGB/RGBA, as Chromium writes them) and the
// comparisons the browser tests make (changed pixels in a region, distinct colours, mean colour).
import { inflateSync } from 'node:zlib';

/** An RGBA image, 4 bytes a pixel, rows top to bottom. */
export interface Image {
  readonly width: number;
  readonly height: number;
  readonly data: Uint8Array;
}

/** A rectangle in image pixels (CSS pixels when the device pixel ratio is 1). */
export interface Rect {
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

const SIGNATURE = [137, 80, 78, 71, 13, 10, 26, 10];

/** Decodes a non-interlaced 8-bit truecolour PNG (with or without alpha). Throws on anything else. */
export function decodePng(png: Uint8Array): Image {
  if (!SIGNATURE.every((b, i) => png[i] === b)) throw new Error('not a PNG');
  const view = new DataView(png.buffer, png.byteOffset, png.byteLength);
  let width = 0, height = 0, channels = 0;
  const idat: Uint8Array[] = [];
  for (let at = 8; at < png.length;) {
    const length = view.getUint32(at);
    const type = String.fromCharCode(...png.subarray(at + 4, at + 8));
    const body = png.subarray(at + 8, at + 8 + length);
    if (type === 'IHDR') {
      width = view.getUint32(at + 8);
      height = view.getUint32(at + 12);
      const [depth, colour, , , interlace] = body.subarray(8, 13);
      channels = colour === 6 ? 4 : colour === 2 ? 3 : 0;
      if (depth !== 8 || !channels || interlace !== 0) throw new Error(`unsupported PNG (depth ${depth}, colour type ${colour}, interlace ${interlace})`);
    } else if (type === 'IDAT') idat.push(body);
    else if (type === 'IEND') break;
    at += 12 + length;
  }
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  if (raw.length < height * (stride + 1)) throw new Error('truncated PNG');
  const rows = new Uint8Array(height * stride);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    const src = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    const row = rows.subarray(y * stride, (y + 1) * stride);
    const up = y > 0 ? rows.subarray((y - 1) * stride, y * stride) : new Uint8Array(stride);
    for (let i = 0; i < stride; i++) {
      const a = i >= channels ? row[i - channels] : 0;
      const b = up[i];
      const c = i >= channels ? up[i - channels] : 0;
      row[i] = (src[i] + predictor(filter, a, b, c)) & 0xff;
    }
  }
  const data = new Uint8Array(width * height * 4);
  for (let p = 0; p < width * height; p++) {
    data[p * 4] = rows[p * channels];
    data[p * 4 + 1] = rows[p * channels + 1];
    data[p * 4 + 2] = rows[p * channels + 2];
    data[p * 4 + 3] = channels === 4 ? rows[p * channels + 3] : 255;
  }
  return { width, height, data };
}

function predictor(filter: number, a: number, b: number, c: number): number {
  switch (filter) {
    case 0: return 0;
    case 1: return a;
    case 2: return b;
    case 3: return (a + b) >> 1;
    case 4: {
      const p = a + b - c;
      const pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
      return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
    }
    default: throw new Error(`bad PNG filter ${filter}`);
  }
}

/** The square of side 2·half around a point, cut to the image. */
export function around(point: { x: number; y: number }, half: number): Rect {
  return { x: Math.round(point.x - half), y: Math.round(point.y - half), width: 2 * half, height: 2 * half };
}

/** Calls `visit` with the byte offset of every pixel of `rect` inside the image. */
function eachPixel(image: Image, rect: Rect, visit: (offset: number) => void): number {
  const x0 = Math.max(0, Math.floor(rect.x)), y0 = Math.max(0, Math.floor(rect.y));
  const x1 = Math.min(image.width, Math.ceil(rect.x + rect.width)), y1 = Math.min(image.height, Math.ceil(rect.y + rect.height));
  let count = 0;
  for (let y = y0; y < y1; y++) for (let x = x0; x < x1; x++, count++) visit((y * image.width + x) * 4);
  return count;
}

/** The fraction of the pixels of `rect` whose colour differs between `a` and `b` by more than `tolerance` in a channel. */
export function changedFraction(a: Image, b: Image, rect: Rect, tolerance = 24): number {
  if (a.width !== b.width || a.height !== b.height) throw new Error('images of different sizes');
  let changed = 0;
  const total = eachPixel(a, rect, (o) => {
    if (Math.abs(a.data[o] - b.data[o]) > tolerance || Math.abs(a.data[o + 1] - b.data[o + 1]) > tolerance || Math.abs(a.data[o + 2] - b.data[o + 2]) > tolerance) changed++;
  });
  if (total === 0) throw new Error(`region ${JSON.stringify(rect)} is outside the image`);
  return changed / total;
}

/** How many distinct colours `rect` holds, each channel cut to `levels` levels (so noise does not count). */
export function distinctColours(image: Image, rect: Rect = { x: 0, y: 0, width: image.width, height: image.height }, levels = 32): number {
  const seen = new Set<number>();
  const q = (v: number) => Math.floor((v * levels) / 256);
  eachPixel(image, rect, (o) => seen.add((q(image.data[o]) * levels + q(image.data[o + 1])) * levels + q(image.data[o + 2])));
  return seen.size;
}

/** The mean colour [r, g, b] of `rect`. */
export function meanColour(image: Image, rect: Rect): [number, number, number] {
  const sum = [0, 0, 0];
  const total = eachPixel(image, rect, (o) => {
    for (let c = 0; c < 3; c++) sum[c] += image.data[o + c];
  });
  return sum.map((s) => s / total) as [number, number, number];
}

/** The fraction of the pixels of `rect` that are strongly coloured (one channel well above another). */
export function saturatedFraction(image: Image, rect: Rect, spread = 80): number {
  let saturated = 0;
  const total = eachPixel(image, rect, (o) => {
    const r = image.data[o], g = image.data[o + 1], b = image.data[o + 2];
    if (Math.max(r, g, b) - Math.min(r, g, b) > spread) saturated++;
  });
  return saturated / total;
}

/** How many pixels of `rect` satisfy `test(r, g, b)`. */
export function countPixels(image: Image, rect: Rect, test: (r: number, g: number, b: number) => boolean): number {
  let count = 0;
  eachPixel(image, rect, (o) => {
    if (test(image.data[o], image.data[o + 1], image.data[o + 2])) count++;
  });
  return count;
}
