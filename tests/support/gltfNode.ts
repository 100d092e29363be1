// What three's GLTFExporter and GLTFLoader need in Node and a browser has: FileReader over Blob, ProgressEvent.
class NodeFileReader {
  result: ArrayBuffer | string | null = null;
  onloadend: (() => void) | null = null;
  readAsArrayBuffer(blob: Blob): void {
    void blob.arrayBuffer().then((b) => this.done(b));
  }
  readAsDataURL(blob: Blob): void {
    void blob.arrayBuffer().then((b) => this.done(`data:${blob.type || 'application/octet-stream'};base64,${Buffer.from(b).toString('base64')}`));
  }
  private done(result: ArrayBuffer | string): void {
    this.result = result;
    this.onloadend?.();
  }
}

/** Installs the shims once (they only fill what Node lacks). */
export function installGltfShims(): void {
  const g = globalThis as Record<string, unknown>;
  g.FileReader ??= NodeFileReader;
  g.ProgressEvent ??= class ProgressEvent extends Event {
    readonly lengthComputable: boolean;
    readonly loaded: number;
    readonly total: number;
    constructor(type: string, init: { lengthComputable?: boolean; loaded?: number; total?: number } = {}) {
      super(type);
      this.lengthComputable = init.lengthComputable ?? false;
      this.loaded = init.loaded ?? 0;
      this.total = init.total ?? 0;
    }
  };
}
