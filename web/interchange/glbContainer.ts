import { errorDetail } from '../core/errorDetail';

/** A glTF asset in memory: its JSON and its one binary buffer. */
export interface GltfAsset {
  readonly json: GltfJson;
  readonly bin: Uint8Array;
}

/** The parts of glTF's JSON this code reads or writes; everything else passes through untouched. */
export interface GltfJson {
  asset: { version: string; generator?: string; [k: string]: unknown };
  buffers?: { byteLength: number; uri?: string; [k: string]: unknown }[];
  bufferViews?: { buffer: number; byteOffset?: number; byteLength: number; byteStride?: number; target?: number; [k: string]: unknown }[];
  accessors?: { bufferView?: number; byteOffset?: number; componentType: number; count: number; type: string; min?: number[]; max?: number[]; normalized?: boolean; [k: string]: unknown }[];
  nodes?: { name?: string; children?: number[]; translation?: number[]; rotation?: number[]; scale?: number[]; matrix?: number[]; mesh?: number; [k: string]: unknown }[];
  scenes?: { nodes?: number[]; [k: string]: unknown }[];
  scene?: number;
  animations?: { name?: string; channels: { sampler: number; target: { node?: number; path: string } }[]; samplers: { input: number; output: number; interpolation?: string }[]; extras?: Record<string, unknown> }[];
  extensionsUsed?: string[];
  extensionsRequired?: string[];
  images?: { uri?: string; bufferView?: number; [k: string]: unknown }[];
  [k: string]: unknown;
}

const MAGIC = 0x46546c67; // 'glTF'
const CHUNK_JSON = 0x4e4f534a;
const CHUNK_BIN = 0x004e4942;

/** Why bytes are not a glTF asset this code can open. */
export class GltfFormatError extends Error {
  constructor(readonly detail: string) {
    super(detail);
    this.name = 'GltfFormatError';
  }
}

export function isGlb(bytes: Uint8Array): boolean {
  return bytes.length >= 12 && new DataView(bytes.buffer, bytes.byteOffset, 12).getUint32(0, true) === MAGIC;
}

/** The JSON and binary chunks of a .glb file. */
export function readGlb(bytes: Uint8Array): GltfAsset {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (!isGlb(bytes)) throw new GltfFormatError('not a .glb file');
  if (view.getUint32(4, true) !== 2) throw new GltfFormatError(`glTF version ${view.getUint32(4, true)}`);
  const length = view.getUint32(8, true);
  if (length > bytes.length) throw new GltfFormatError(`the file is cut short (${bytes.length} of ${length} bytes)`);
  let json: GltfJson | null = null;
  let bin: Uint8Array = new Uint8Array(0);
  for (let at = 12; at + 8 <= length;) {
    const chunkLength = view.getUint32(at, true);
    const type = view.getUint32(at + 4, true);
    const start = at + 8;
    if (start + chunkLength > length) throw new GltfFormatError('a chunk runs past the end of the file');
    const chunk = bytes.subarray(start, start + chunkLength);
    if (type === CHUNK_JSON && json === null) json = parseJson(new TextDecoder().decode(chunk));
    else if (type === CHUNK_BIN) bin = chunk;
    at = start + chunkLength;
  }
  if (!json) throw new GltfFormatError('no JSON chunk');
  return { json, bin };
}

/** The JSON of a .gltf text file. */
export function parseJson(text: string): GltfJson {
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch (error) {
    throw new GltfFormatError(errorDetail(error));
  }
  if (typeof json !== 'object' || json === null || typeof (json as GltfJson).asset?.version !== 'string') {
    throw new GltfFormatError('no glTF "asset"');
  }
  return json as GltfJson;
}

/** A .glb file: the JSON chunk (padded with spaces) and the binary chunk (padded with zeros). */
export function writeGlb(asset: GltfAsset): Uint8Array {
  const json = padded(new TextEncoder().encode(JSON.stringify(withoutBufferUri(asset))), 0x20);
  const bin = padded(asset.bin, 0);
  const hasBin = asset.bin.length > 0;
  const total = 12 + 8 + json.length + (hasBin ? 8 + bin.length : 0);
  const out = new Uint8Array(total);
  const view = new DataView(out.buffer);
  view.setUint32(0, MAGIC, true);
  view.setUint32(4, 2, true);
  view.setUint32(8, total, true);
  view.setUint32(12, json.length, true);
  view.setUint32(16, CHUNK_JSON, true);
  out.set(json, 20);
  if (hasBin) {
    const at = 20 + json.length;
    view.setUint32(at, bin.length, true);
    view.setUint32(at + 4, CHUNK_BIN, true);
    out.set(bin, at + 8);
  }
  return out;
}

/** A .gltf text file with its buffer embedded as a base64 data URI. */
export function writeEmbeddedGltf(asset: GltfAsset): string {
  const json = structuredClone(asset.json);
  if (json.buffers?.[0]) json.buffers[0].uri = `data:application/octet-stream;base64,${base64(asset.bin)}`;
  return JSON.stringify(json);
}

function withoutBufferUri(asset: GltfAsset): GltfJson {
  const json = structuredClone(asset.json);
  if (json.buffers?.[0]) delete json.buffers[0].uri;
  return json;
}

function padded(bytes: Uint8Array, fill: number): Uint8Array {
  const length = Math.ceil(bytes.length / 4) * 4;
  if (length === bytes.length) return bytes;
  const out = new Uint8Array(length).fill(fill);
  out.set(bytes);
  return out;
}

function base64(bytes: Uint8Array): string {
  let text = '';
  const CHUNK = 0x8000;
  for (let at = 0; at < bytes.length; at += CHUNK) text += String.fromCharCode(...bytes.subarray(at, at + CHUNK));
  return btoa(text);
}
