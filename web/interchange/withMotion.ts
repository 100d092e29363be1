import type { GltfAsset, GltfJson } from './glbContainer';
import type { GltfMotion, SamplerArrays } from './gltfMotion';

const FLOAT = 5126;
const COMPONENTS = { SCALAR: 1, VEC3: 3, VEC4: 4 } as const;

/**
 * `asset` with one animation added: `motion`'s translation and rotation drive node `node`, whose own
 * translation and rotation become the first key's (what a viewer shows without playing).
 */
export function withMotion(asset: GltfAsset, node: number, motion: GltfMotion, name: string): GltfAsset {
  const json: GltfJson = structuredClone(asset.json);
  const { translation, rotation } = motion;
  const data = [translation.input, translation.output, rotation.input, rotation.output];
  const types = ['SCALAR', 'VEC3', 'SCALAR', 'VEC4'] as const;
  // Each array starts on a 4-byte boundary after the model's data.
  let length = asset.bin.length;
  const offsets = data.map((array) => {
    const at = Math.ceil(length / 4) * 4;
    length = at + array.byteLength;
    return at;
  });
  const bin = new Uint8Array(length);
  bin.set(asset.bin);
  const views = (json.bufferViews ??= []);
  const accessors = (json.accessors ??= []);
  const first = accessors.length;
  data.forEach((array, k) => {
    bin.set(new Uint8Array(array.buffer, array.byteOffset, array.byteLength), offsets[k]);
    views.push({ buffer: 0, byteOffset: offsets[k], byteLength: array.byteLength });
    const isInput = types[k] === 'SCALAR';
    accessors.push({
      bufferView: views.length - 1, componentType: FLOAT, count: array.length / COMPONENTS[types[k]], type: types[k],
      // glTF wants the range of every animation input.
      ...(isInput && { min: [array[0]], max: [array[array.length - 1]] }),
    });
  });
  const sampler = (s: SamplerArrays, at: number) => ({ input: first + at, output: first + at + 1, interpolation: s.interpolation });
  (json.animations ??= []).push({
    name,
    channels: [{ sampler: 0, target: { node, path: 'translation' } }, { sampler: 1, target: { node, path: 'rotation' } }],
    samplers: [sampler(translation, 0), sampler(rotation, 2)],
    // The methods, so that opening the file here again picks the same one where several give this curve.
    extras: { keyframeStudio: motion.report.methods },
  });
  const target = json.nodes![node];
  delete target.matrix;
  const value = translation.interpolation === 'CUBICSPLINE' ? 3 : 0;
  target.translation = Array.from(translation.output.subarray(value, value + 3));
  target.rotation = Array.from(rotation.output.subarray(0, 4));
  json.buffers = [{ ...(json.buffers?.[0] ?? {}), byteLength: bin.length }];
  return { json, bin };
}
