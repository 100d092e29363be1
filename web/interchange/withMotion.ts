import type { GltfAsset, GltfJson } from './glbContainer';
import type { GltfMotion, SamplerArrays } from './gltfMotion';

const FLOAT = 5126;

/**
 * `asset` with one animation added: `motion`'s translation and rotation drive node `node`, whose own
 * translation and rotation become the first key's (what a viewer shows without playing).
 */
export function withMotion(asset: GltfAsset, node: number, motion: GltfMotion, name: string): GltfAsset {
  const json: GltfJson = structuredClone(asset.json);
  const parts: Uint8Array[] = [asset.bin];
  let length = asset.bin.length;
  const add = (data: Float32Array, type: 'SCALAR' | 'VEC3' | 'VEC4', withRange: boolean): number => {
    const pad = (4 - (length % 4)) % 4;
    if (pad) parts.push(new Uint8Array(pad));
    length += pad;
    const bytes = new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
    const views = (json.bufferViews ??= []);
    views.push({ buffer: 0, byteOffset: length, byteLength: bytes.length });
    parts.push(bytes);
    length += bytes.length;
    const accessors = (json.accessors ??= []);
    const components = type === 'SCALAR' ? 1 : type === 'VEC3' ? 3 : 4;
    accessors.push({
      bufferView: views.length - 1, componentType: FLOAT, count: data.length / components, type,
      ...(withRange && { min: [data[0]], max: [data[data.length - 1]] }),
    });
    return accessors.length - 1;
  };
  const sampler = (s: SamplerArrays, type: 'VEC3' | 'VEC4') => ({
    input: add(s.input, 'SCALAR', true), output: add(s.output, type, false), interpolation: s.interpolation,
  });
  const samplers = [sampler(motion.translation, 'VEC3'), sampler(motion.rotation, 'VEC4')];
  (json.animations ??= []).push({
    name,
    channels: [{ sampler: 0, target: { node, path: 'translation' } }, { sampler: 1, target: { node, path: 'rotation' } }],
    samplers,
  });
  const target = json.nodes![node];
  delete target.matrix;
  const t = motion.translation;
  const first = t.interpolation === 'CUBICSPLINE' ? 3 : 0;
  target.translation = Array.from(t.output.subarray(first, first + 3));
  target.rotation = Array.from(motion.rotation.output.subarray(0, 4));
  const bin = concat(parts, length);
  json.buffers = [{ ...(json.buffers?.[0] ?? {}), byteLength: bin.length }];
  return { json, bin };
}

function concat(parts: readonly Uint8Array[], length: number): Uint8Array {
  const out = new Uint8Array(length);
  let at = 0;
  for (const p of parts) {
    out.set(p, at);
    at += p.length;
  }
  return out;
}
