import type { Object3D } from 'three';
import { GLTF_FILE } from '../../scene/modelFileNames';
import type { LoadedModel } from '../../scene/ObjModelLoader';
import { modelErrorMessage } from '../messages';
import type { Localizer } from '../strings';
import type { Toast } from '../Toast';
import { errorDetail } from '../../core/errorDetail';
import { LazyChunk } from '../../core/LazyChunk';

interface ModelLoader {
  load(files: readonly File[]): Promise<LoadedModel & { readonly animated?: boolean }>;
}

type Kind = 'obj' | 'gltf';

const LOADERS: Record<Kind, () => Promise<ModelLoader>> = {
  obj: () => import('../../scene/ObjModelLoader').then(({ ObjModelLoader }) => new ObjModelLoader()),
  gltf: () => import('../../scene/GltfModelLoader').then(({ GltfModelLoader }) => new GltfModelLoader()),
};

export interface ModelImportDeps {
  readonly localizer: Localizer;
  readonly toast: Toast;
  /** Shows a loaded model (fitted) and notes that it came from the user's files. */
  readonly show: (model: Object3D) => void;
}

/** Models from files: OBJ (+MTL, textures) or glTF, each reader fetched on first use. */
export class ModelImport {
  private readonly loaders: Readonly<Record<Kind, LazyChunk<ModelLoader>>>;

  constructor(private readonly d: ModelImportDeps) {
    const failed = (error: unknown) => d.toast.show(d.localizer.t('model.loaderFailed', { detail: errorDetail(error) }), 'error');
    this.loaders = { obj: new LazyChunk(LOADERS.obj, failed), gltf: new LazyChunk(LOADERS.gltf, failed) };
  }

  async open(files: readonly File[]): Promise<void> {
    const { localizer, toast } = this.d;
    const kind: Kind = files.some((f) => GLTF_FILE.test(f.name)) ? 'gltf' : 'obj';
    const loader = await this.loaders[kind].load();
    if (!loader) return;
    try {
      const loaded = await loader.load(files);
      this.d.show(loaded.model);
      toast.show(localizer.t('model.loaded', { name: loaded.name }), 'info');
      if (loaded.brokenMaterialFile) toast.show(localizer.t('model.mtlBroken', { name: loaded.brokenMaterialFile }), 'error');
      if (loaded.animated) toast.show(localizer.t('model.gltfAnimated', { name: loaded.name }), 'info');
    } catch (error) {
      toast.show(modelErrorMessage(localizer, error), 'error');
    }
  }
}
