export type GltfExportReason = 'timesCollide' | 'tooManyPositionKeys' | 'tooManyOrientationKeys';

/** A document that cannot be written as glTF; `reason` and `params` name a message in web/ui/strings.ts. */
export class GltfExportError extends Error {
  constructor(readonly reason: GltfExportReason, readonly params: Record<string, string> = {}) {
    super(`glTF not written: ${reason}`);
    this.name = 'GltfExportError';
  }
}
