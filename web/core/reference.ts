import { ReferenceTrack } from './ReferenceTrack';
import type { Track } from './types';

export { ReferenceTrack } from './ReferenceTrack';

/** The pose of `track` at `time` as 16 numbers (column-major 4x4), computed plainly in double precision. */
export function sample(track: Track, time: number): Float64Array {
  return new ReferenceTrack(track).sample(time, new Float64Array(16)) as Float64Array;
}
