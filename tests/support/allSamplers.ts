import { loadCore, type CoreVariant } from '../../web/core/index';
import { referenceSampler, type Sampler } from './samplers';

/** A WASM core variant as a sampler (tracks compiled once, kept for the test run). */
async function coreSampler(variant: CoreVariant): Promise<Sampler> {
  const core = await loadCore({ variant });
  return {
    name: `wasm-${variant}`,
    prepare(track) {
      const compiled = core.compile(track);
      return (time, out) => compiled.sample(time, out);
    },
  };
}

/** The reference and every WASM core variant, as samplers. */
export async function allSamplers(): Promise<Sampler[]> {
  return [referenceSampler, await coreSampler('scalar'), await coreSampler('simd')];
}
