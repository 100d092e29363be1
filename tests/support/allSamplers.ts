import type { WasmCore } from '../../web/core/index';
import { loadBothCores } from './core';
import { referenceSampler, type Sampler } from './samplers';

/** A WASM core build as a sampler (tracks compiled once, kept for the test run). */
function coreSampler(core: WasmCore): Sampler {
  return {
    name: `wasm-${core.variant}`,
    prepare(track) {
      const compiled = core.compile(track);
      return (time, out) => compiled.sample(time, out);
    },
  };
}

/** The reference and every WASM core build, as samplers. */
export async function allSamplers(): Promise<Sampler[]> {
  return [referenceSampler, ...(await loadBothCores()).map(coreSampler)];
}
