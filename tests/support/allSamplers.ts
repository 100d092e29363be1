import { referenceSampler, type Sampler } from './samplers';

/** The reference and every WASM core variant, as samplers. */
export async function allSamplers(): Promise<Sampler[]> {
  return [referenceSampler];
}
