import { GltfFormatError, type GltfAsset, type GltfJson } from './glbContainer';

const DATA_URI = /^data:([^;,]*)(;base64)?,(.*)$/s;

/** True for a URI that names a file beside the glTF (not data in it). */
export function isExternalUri(uri: string): boolean {
  return !uri.startsWith('data:');
}

/**
 * The asset of a .gltf whose buffers and images are all data URIs, with that data moved into one binary
 * buffer (as in a .glb): the page's content security policy lets nothing fetch a data: URI.
 */
export function embeddedToBinary(source: GltfJson): GltfAsset {
  const json: GltfJson = structuredClone(source);
  const pieces: { bytes: Uint8Array; at: number }[] = [];
  let length = 0;
  /** Places `bytes` at the next 4-byte boundary; returns where. */
  const append = (bytes: Uint8Array): number => {
    const at = Math.ceil(length / 4) * 4;
    pieces.push({ bytes, at });
    length = at + bytes.length;
    return at;
  };
  const bufferOffsets = (json.buffers ?? []).map((b) => {
    const bytes = decodeDataUri(b.uri ?? '').bytes;
    if (bytes.length < b.byteLength) throw new GltfFormatError('a buffer is shorter than its byteLength');
    return append(bytes.subarray(0, b.byteLength));
  });
  for (const view of json.bufferViews ?? []) {
    view.byteOffset = (view.byteOffset ?? 0) + (bufferOffsets[view.buffer] ?? 0);
    view.buffer = 0;
  }
  for (const image of json.images ?? []) {
    if (image.uri === undefined) continue;
    const { bytes, mimeType } = decodeDataUri(image.uri);
    (json.bufferViews ??= []).push({ buffer: 0, byteOffset: append(bytes), byteLength: bytes.length });
    image.bufferView = json.bufferViews.length - 1;
    image.mimeType = mimeType;
    delete image.uri;
  }
  const bin = new Uint8Array(length);
  for (const { bytes, at } of pieces) bin.set(bytes, at);
  json.buffers = length > 0 ? [{ byteLength: length }] : [];
  return { json, bin };
}

function decodeDataUri(uri: string): { bytes: Uint8Array; mimeType: string } {
  const match = DATA_URI.exec(uri);
  if (!match) throw new GltfFormatError('a resource is not embedded data');
  const [, mimeType, base64, body] = match;
  try {
    const text = base64 ? atob(body) : decodeURIComponent(body);
    return { bytes: Uint8Array.from(text, (c) => c.charCodeAt(0)), mimeType: mimeType || 'application/octet-stream' };
  } catch {
    throw new GltfFormatError('a data URI cannot be decoded');
  }
}
