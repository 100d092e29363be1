/** What the app needs from the browser, and whether it is there. */
export interface Capabilities {
  readonly webgl2: boolean;
  readonly wasm: boolean;
}

/** Checks WebGL 2 (on a throwaway canvas) and WebAssembly, before any renderer is made. */
export function checkCapabilities(): Capabilities {
  let webgl2 = false;
  try {
    const canvas = document.createElement('canvas');
    const gl = canvas.getContext('webgl2');
    webgl2 = gl !== null;
    gl?.getExtension('WEBGL_lose_context')?.loseContext();
  } catch {
    webgl2 = false;
  }
  const wasm = typeof WebAssembly === 'object' && typeof WebAssembly.instantiate === 'function';
  return { webgl2, wasm };
}
