import { quat } from 'gl-matrix';
import { v4 } from '../core/float64';
import { slerpShortest, type ReferenceTrack } from '../core/ReferenceTrack';
import { adaptiveKeys, type AdaptiveLimits, type LinearChannel } from './adaptiveKeys';
import type { CheckedSampler } from './positionSampler';
import { alignHemisphere, rotationAngleBetween } from './quatAngle';

/** A key pair this close to a half turn (|q₀·q₁|) gets a key between: glTF's shortest arc is ambiguous there. */
const NEAR_HALF_TURN = 1e-3;

/**
 * The orientation as glTF keys. None: STEP on the keys (exact). Slerp: LINEAR, which glTF defines as the
 * shortest-arc slerp (exact; a key is added halfway through a turn of nearly 180°, where the short way
 * is undecided). Euler angles and squad are no path glTF has: LINEAR keys resampled adaptively until the
 * largest angle error is under `limits.tolerance` radians (null when the cap on keys is hit).
 */
export function rotationSampler(ref: ReferenceTrack, limits: AdaptiveLimits): CheckedSampler | null {
  const method = ref.keyCount === 1 ? 'none' : ref.track.orientation;
  if (method === 'euler' || method === 'squad') return resampledRotation((t) => [...ref.rotationAt(v4(), t)], ref.times, limits);
  const times: number[] = [];
  const quats: number[][] = [];
  ref.rotations.forEach((q, i) => {
    if (method === 'slerp' && i > 0 && Math.abs(quat.dot(ref.rotations[i - 1], q)) < NEAR_HALF_TURN) {
      times.push((ref.times[i - 1] + ref.times[i]) / 2);
      quats.push([...slerpShortest(v4(), ref.rotations[i - 1], q, 0.5)]);
    }
    times.push(ref.times[i]);
    quats.push([...q]);
  });
  return {
    times, values: alignedValues(quats), interpolation: method === 'slerp' ? 'LINEAR' : 'STEP',
    exact: true, insertedKeys: times.length - ref.keyCount, maxError: 0,
  };
}

/** An orientation (`valueAt`: a unit quaternion at a time) as a channel of glTF LINEAR rotation keys (shortest-arc slerp), compared by angle. */
export function rotationChannel(valueAt: (time: number) => number[]): LinearChannel {
  const a = v4();
  const b = v4();
  const q = v4();
  return {
    valueAt,
    between: (out, qa, qb, s) => {
      slerpShortest(q, quat.copy(a, qa as quat), quat.copy(b, qb as quat), s);
      for (let c = 0; c < 4; c++) out[c] = q[c];
      return out;
    },
    distance: rotationAngleBetween,
  };
}

/** LINEAR keys at `breaks`, and between them where the slerp misses the orientation `valueAt` (null: see adaptiveKeys). */
export function resampledRotation(valueAt: (time: number) => number[], breaks: readonly number[], limits: AdaptiveLimits): CheckedSampler | null {
  const keys = adaptiveKeys(rotationChannel(valueAt), breaks, limits);
  if (!keys) return null;
  return {
    times: keys.times, values: alignedValues(keys.values), interpolation: 'LINEAR',
    exact: false, insertedKeys: keys.times.length - breaks.length, maxError: keys.maxError,
  };
}

/** The quaternions flattened, each in the hemisphere of the one before (so even a plain lerp would turn the short way). */
export function alignedValues(quats: number[][]): number[] {
  const out: number[] = [];
  let previous: number[] | null = null;
  for (const q of quats) {
    previous = alignHemisphere([...q], previous);
    out.push(...previous);
  }
  return out;
}
