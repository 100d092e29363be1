// The benchmark's tracks: seeded, 8 keys a second apart (jittered), positions in a 20-unit box, unit
// rotations turning up to ~100° per key; the same keys feed every contender.
import { mulberry32 } from '../web/core/mulberry32';
import type { EulerOrder, Key, OrientationMethod, PositionMethod, Quat, TangentMode, Track } from '../web/core/types';

/** A method pair the benchmark runs. */
export interface MethodPair {
  position: PositionMethod;
  orientation: OrientationMethod;
  tangents?: TangentMode;
  eulerOrder?: EulerOrder;
}

export const KEYS_PER_TRACK = 8;
/** The span every track's keys cover at least: [0, SPAN_START + 7). */
export const SPAN_START = 0.2;

/** q turned by a random rotation of up to `maxAngle` radians, normalized. */
function turn(random: () => number, q: Quat, maxAngle: number): Quat {
  const axis = [random() - 0.5, random() - 0.5, random() - 0.5];
  const length = Math.hypot(axis[0], axis[1], axis[2]) || 1;
  const half = (random() * maxAngle) / 2;
  const s = Math.sin(half) / length;
  const [bx, by, bz, bw] = [axis[0] * s, axis[1] * s, axis[2] * s, Math.cos(half)];
  const [ax, ay, az, aw] = q;
  const r: Quat = [aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz];
  const n = Math.hypot(...r);
  return r.map((c) => c / n) as Quat;
}

/** `count` tracks of `pair`, the same keys for the same seed whatever the pair. */
export function benchTracks(count: number, pair: MethodPair, seed = 1): Track[] {
  const random = mulberry32(seed);
  const tracks: Track[] = [];
  for (let n = 0; n < count; n++) {
    const keys: Key[] = [];
    let rotation = turn(random, [0, 0, 0, 1], Math.PI);
    for (let i = 0; i < KEYS_PER_TRACK; i++) {
      const time = i === 0 ? 0 : i + SPAN_START * (random() - 0.5) + SPAN_START;
      keys.push({ time, position: [20 * random() - 10, 20 * random() - 10, 20 * random() - 10], rotation });
      rotation = turn(random, rotation, 1.8);
    }
    tracks.push({ keys, ...pair });
  }
  return tracks;
}

/** Per-track time offsets in [0, 1): instances out of step, as in a crowd. */
export function benchOffsets(count: number, seed = 2): Float64Array {
  const random = mulberry32(seed);
  return Float64Array.from({ length: count }, () => random());
}
