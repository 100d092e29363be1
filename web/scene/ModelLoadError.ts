export type ModelLoadReason = 'noObj' | 'empty' | 'binary' | 'noVertices' | 'tooLarge' | 'broken' | 'gltfBroken' | 'gltfExternal' | 'gltfExtension';

/** A model file that could not be used; `reason` and `params` name a message in web/ui/strings.ts. */
export class ModelLoadError extends Error {
  constructor(readonly reason: ModelLoadReason, readonly params: Record<string, string>) {
    super(`model not loaded: ${reason}`);
    this.name = 'ModelLoadError';
  }
}
