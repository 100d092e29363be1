import { ReferenceTrack } from '../../web/core/reference';
import type { Track } from '../../web/core/types';

/** Something that turns a track into a pose function: the TS reference or a WASM core variant. */
export interface Sampler {
  name: string;
  /** Prepares `track` once; the returned function writes the pose at `time` into `out`. */
  prepare(track: Track): (time: number, out: Float64Array) => Float64Array;
}

export const referenceSampler: Sampler = {
  name: 'reference',
  prepare(track) {
    const prepared = new ReferenceTrack(track);
    return (time, out) => prepared.sample(time, out) as Float64Array;
  },
};
