import { DoubleSide, LoadingManager, Mesh, type Group, type Material } from 'three';
import { MTLLoader } from 'three/examples/jsm/loaders/MTLLoader.js';
import { OBJLoader } from 'three/examples/jsm/loaders/OBJLoader.js';
import { fitModel, hasFaces } from './fitModel';
import { ModelLoadError } from './ModelLoadError';
import { errorDetail } from '../core/errorDetail';


export interface LoadedModel {
  readonly model: Group;
  readonly name: string;
  /** Name of a material file that was given but could not be read (plain materials were used). */
  readonly brokenMaterialFile: string | null;
}

/** A blank pixel for a texture the MTL names but the user did not give (instead of a failing request). */
const BLANK_PIXEL = 'data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAQAAAC1HAwCAAAAC0lEQVR42mP8/x8AAwMCAO+ip1sAAAAASUVORK5CYII=';
const MAX_FILE_BYTES = 64 * 1024 * 1024;

/** Loads an OBJ (with its MTL and textures when given among `files`), fitted to the standard size. */
export class ObjModelLoader {
  async load(files: readonly File[]): Promise<LoadedModel> {
    const obj = files.find((f) => /\.obj$/i.test(f.name));
    if (!obj) throw new ModelLoadError('noObj', {});
    const name = obj.name;
    if (obj.size > MAX_FILE_BYTES) throw new ModelLoadError('tooLarge', { name, size: String(Math.round(obj.size / 1e6)), limit: String(MAX_FILE_BYTES / 1024 / 1024) });
    const text = await obj.text();
    checkObjText(text, name);

    const blobUrls: string[] = [];
    try {
      const manager = textureManager(files, blobUrls);
      const loader = new OBJLoader(manager);
      const mtl = files.find((f) => /\.mtl$/i.test(f.name));
      let brokenMaterialFile: string | null = null;
      if (mtl) {
        try {
          const materials = new MTLLoader(manager).parse(await mtl.text(), '');
          materials.preload();
          loader.setMaterials(materials);
        } catch {
          brokenMaterialFile = mtl.name;
        }
      }
      let parsed: Group;
      try {
        parsed = loader.parse(text);
      } catch (error) {
        throw new ModelLoadError('broken', { name, detail: errorDetail(error) });
      }
      if (!hasFaces(parsed)) throw new ModelLoadError('empty', { name });
      const model = fitModel(parsed);
      if (!model) throw new ModelLoadError('empty', { name });
      makeDoubleSided(model);
      return { model, name, brokenMaterialFile };
    } finally {
      // Textures have started loading from the blob URLs by now; revoke them once they are in.
      setTimeout(() => blobUrls.forEach((u) => URL.revokeObjectURL(u)), 10_000);
    }
  }
}

/** Refuses what is clearly not an OBJ text (binary data, no vertices or no faces) before parsing. */
function checkObjText(text: string, name: string): void {
  if (text.slice(0, 4096).includes('\u0000')) throw new ModelLoadError('binary', { name });
  const vertices = /^v\s+\S+\s+\S+\s+\S+/m.test(text);
  const faces = /^f\s+\S+\s+\S+\s+\S+/m.test(text);
  if (!vertices) throw new ModelLoadError('noVertices', { name });
  if (!faces) throw new ModelLoadError('empty', { name });
}

/** A loading manager that finds textures named in the MTL among the given files (by file name). */
function textureManager(files: readonly File[], blobUrls: string[]): LoadingManager {
  const byName = new Map(files.map((f) => [f.name.toLowerCase(), f]));
  const manager = new LoadingManager();
  manager.setURLModifier((url) => {
    if (url.startsWith('data:') || url.startsWith('blob:')) return url;
    const base = decodeURIComponent(url.split(/[\\/]/).pop() ?? '').toLowerCase();
    const file = byName.get(base);
    if (!file) return BLANK_PIXEL;
    const blobUrl = URL.createObjectURL(file);
    blobUrls.push(blobUrl);
    return blobUrl;
  });
  return manager;
}

/** Many hand-made OBJ files have inconsistent winding; show both sides. */
function makeDoubleSided(root: Group): void {
  root.traverse((o) => {
    if (!(o instanceof Mesh)) return;
    const materials: Material[] = Array.isArray(o.material) ? o.material : [o.material];
    for (const m of materials) m.side = DoubleSide;
  });
}
