// The TS reference (ReferenceTrack.sample) in a tight loop: prepared tracks, one out array.
import { ReferenceTrack } from '../web/core/reference';
import type { Contender } from './contenders';

/** t wrapped into [start, start + duration), as the batch's loop mode and three.js's LoopRepeat do. */
const wrap = (t: number, start: number, duration: number) => start + ((((t - start) % duration) + duration) % duration);

export const referenceContender: Contender = {
  name: 'TS reference',
  supports: () => true,
  prepare(tracks, offsets) {
    const prepared = tracks.map((track) => new ReferenceTrack(track));
    const starts = Float64Array.from(prepared, (r) => r.times[0]);
    const durations = Float64Array.from(prepared, (r) => r.times[r.times.length - 1] - r.times[0]);
    const out = new Float64Array(16);
    let last = 0;
    return {
      frame(time) {
        last = time;
        for (let i = 0; i < prepared.length; i++) prepared[i].sample(wrap(time + offsets[i], starts[i], durations[i]), out);
      },
      pose: (i, pose) => void prepared[i].sample(wrap(last + offsets[i], starts[i], durations[i]), pose),
      dispose() {},
    };
  },
};
