import { probeStageCanvas } from '../scene/stageCanvas';

/** What the app needs from the browser, and whether it is there. */
export interface Capabilities {
  readonly webgl2: boolean;
  readonly wasm: boolean;
}

/** Checks WebGL 2 (on the canvas the first stage then draws on) and WebAssembly, before any renderer is made. */
export function checkCapabilities(stageContainer: HTMLElement): Capabilities {
  let webgl2 = false;
  try {
    webgl2 = probeStageCanvas(stageContainer);
  } catch {
    webgl2 = false;
  }
  const wasm = typeof WebAssembly === 'object' && typeof WebAssembly.instantiate === 'function';
  return { webgl2, wasm };
}
