import type { Group } from 'three';
import { embeddedToBinary, isExternalUri } from '../interchange/embeddedGltf';
import { isGlb, parseJson, readGlb, type GltfAsset, type GltfJson } from '../interchange/glbContainer';
import { fitModel, hasFaces } from './fitModel';
import { gltfScene } from './gltfScene';
import { ModelLoadError } from './ModelLoadError';
import { GLTF_FILE } from './modelFileNames';
import type { LoadedModel } from './ObjModelLoader';
import { errorDetail } from '../core/errorDetail';

const MAX_FILE_BYTES = 64 * 1024 * 1024;
/** Extensions whose data needs a decoder this app does not ship. */
const NEEDS_DECODER = ['KHR_draco_mesh_compression', 'KHR_texture_basisu', 'EXT_meshopt_compression', 'KHR_meshopt_compression'];

/** A glTF model with whether the file holds an animation too (its motion can be opened as keys). */
export interface LoadedGltfModel extends LoadedModel {
  readonly animated: boolean;
}

/** Reads a .glb or .gltf file (everything embedded) into an asset with one binary buffer, or says why not. */
export async function readGltfFile(file: File): Promise<GltfAsset> {
  const name = file.name;
  if (file.size > MAX_FILE_BYTES) throw new ModelLoadError('tooLarge', { name, size: String(Math.round(file.size / 1e6)), limit: String(MAX_FILE_BYTES / 1024 / 1024) });
  const bytes = new Uint8Array(await file.arrayBuffer());
  try {
    if (isGlb(bytes)) {
      const asset = readGlb(bytes);
      checkResources(asset.json, name);
      return asset;
    }
    const json = parseJson(new TextDecoder().decode(bytes));
    checkResources(json, name);
    return embeddedToBinary(json);
  } catch (error) {
    if (error instanceof ModelLoadError) throw error;
    throw new ModelLoadError('gltfBroken', { name, detail: errorDetail(error) });
  }
}

/** Refuses resources outside the file and data that needs a decoder, naming them. */
function checkResources(json: GltfJson, name: string): void {
  const extension = [...(json.extensionsUsed ?? []), ...(json.extensionsRequired ?? [])].find((e) => NEEDS_DECODER.includes(e));
  if (extension) throw new ModelLoadError('gltfExtension', { name, extension });
  const required = json.extensionsRequired?.find((e) => !SUPPORTED_REQUIRED.includes(e));
  if (required) throw new ModelLoadError('gltfExtension', { name, extension: required });
  const uris = [...(json.buffers ?? []), ...(json.images ?? [])].map((r) => r.uri).filter((u): u is string => typeof u === 'string');
  const external = uris.find(isExternalUri);
  if (external) throw new ModelLoadError('gltfExternal', { name, uri: external.slice(0, 80) });
}

/** Required extensions whose absence leaves a usable model (quantized data is read; the rest only refines the look). */
const SUPPORTED_REQUIRED = ['KHR_mesh_quantization', 'KHR_materials_unlit', 'KHR_texture_transform', 'KHR_materials_emissive_strength', 'EXT_texture_webp', 'KHR_lights_punctual'];

/**
 * The keys move the whole model: a top-level node whose translation or rotation the file animates starts
 * from none (a file exported here holds the first key's pose there, which would otherwise be applied twice).
 */
function withoutRootMotion(json: GltfJson): void {
  const roots = new Set(json.scenes?.[json.scene ?? 0]?.nodes ?? []);
  for (const animation of json.animations ?? []) {
    for (const { target } of animation.channels) {
      const node = target.node === undefined || !roots.has(target.node) ? undefined : json.nodes?.[target.node];
      if (node && (target.path === 'translation' || target.path === 'rotation')) delete node[target.path];
    }
  }
}

/** Loads the first .glb / .gltf among `files` (web/scene/gltfScene.ts), fitted to the standard size. */
export class GltfModelLoader {
  async load(files: readonly File[]): Promise<LoadedGltfModel> {
    const file = files.find((f) => GLTF_FILE.test(f.name));
    if (!file) throw new ModelLoadError('noObj', {});
    const name = file.name;
    const asset = await readGltfFile(file);
    withoutRootMotion(asset.json);
    let scene: Group;
    try {
      scene = await gltfScene(asset);
    } catch (error) {
      throw new ModelLoadError('gltfBroken', { name, detail: errorDetail(error) });
    }
    const animated = (asset.json.animations?.length ?? 0) > 0;
    if (!hasFaces(scene)) throw new ModelLoadError('empty', { name });
    const model = fitModel(scene);
    if (!model) throw new ModelLoadError('empty', { name });
    return { model, name, brokenMaterialFile: null, animated };
  }
}
