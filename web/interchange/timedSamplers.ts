import { mat4, quat } from 'gl-matrix';
import { v3, v4 } from '../core/float64';
import type { ReferenceTrack } from '../core/ReferenceTrack';
import { adaptiveKeys, type AdaptiveLimits, type LinearChannel } from './adaptiveKeys';
import type { CheckedSampler } from './positionSampler';
import { alignedValues, resampledRotation } from './rotationSampler';

/** Points per segment the path's size is measured at. */
const SIZE_POINTS = 16;

/*
 * A timing other than the keys' own moves along the same curve at another pace, so no glTF key at a key's time
 * holds it: both channels are resampled through the warped time, from the times the motion passes each key, where
 * the warp and the curve may turn a corner. The poses come from `pose` (the core, as the app shows them) when it is
 * given, else from the TS reference (whose time warp costs some 30 µs a pose under constant speed).
 */

/** A timed pose at `time` as a column-major 4x4 (CompiledTrack.sample). */
export type PoseSource = (time: number, out: Float64Array) => Float64Array;

/** What the app shows, per channel: the position and the unit rotation at a time. */
export interface ShownMotion {
  position(time: number): number[];
  rotation(time: number): number[];
}

export function shownMotion(ref: ReferenceTrack, pose?: PoseSource): ShownMotion {
  if (!pose) return { position: (t) => [...ref.positionAt(v3(), t)], rotation: (t) => [...ref.rotationAt(v4(), t)] };
  const m = new Float64Array(16);
  const q = v4();
  return {
    position: (t) => {
      pose(t, m);
      return [m[12], m[13], m[14]];
    },
    rotation: (t) => [...quat.normalize(q, mat4.getRotation(q, pose(t, m)))],
  };
}

/** The times the motion passes the keys, those closer than the file's gap merged into the later (the first kept). */
export function passingBreaks(ref: ReferenceTrack, gap: (time: number) => number): number[] {
  const times = ref.warp ? ref.warp.keyPassingTimes() : [...ref.times];
  const out = [times[0]];
  for (const t of times.slice(1)) {
    if (t - out[out.length - 1] >= gap(t)) out.push(t);
    else if (out.length > 1) out[out.length - 1] = t;
  }
  return out;
}

/** The diagonal of the box around the path: its positions at the keys' passing times and SIZE_POINTS between each two. */
export function pathDiagonal(shown: ShownMotion, breaks: readonly number[]): number {
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  breaks.forEach((t, k) => {
    const next = breaks[k + 1] ?? t;
    for (let j = 0; j < (k + 1 < breaks.length ? SIZE_POINTS : 1); j++) {
      const p = shown.position(t + ((next - t) * j) / SIZE_POINTS);
      for (let c = 0; c < 3; c++) [lo[c], hi[c]] = [Math.min(lo[c], p[c]), Math.max(hi[c], p[c])];
    }
  });
  return Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
}

/** The timed position as LINEAR keys (null: see adaptiveKeys). */
export function timedPosition(shown: ShownMotion, breaks: readonly number[], limits: AdaptiveLimits): CheckedSampler | null {
  const channel: LinearChannel = {
    valueAt: shown.position,
    between: (out, a, b, s) => {
      for (let c = 0; c < 3; c++) out[c] = a[c] + s * (b[c] - a[c]);
      return out;
    },
    distance: (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]),
  };
  const keys = adaptiveKeys(channel, breaks, limits);
  if (!keys) return null;
  return { times: keys.times, values: keys.values.flat(), interpolation: 'LINEAR', exact: false, insertedKeys: keys.times.length - breaks.length, maxError: keys.maxError };
}

/**
 * The timed orientation: none holds each key's rotation from the time the motion passes it, which STEP keys there
 * give exactly; every other method is resampled as LINEAR keys (null: see adaptiveKeys).
 */
export function timedRotation(ref: ReferenceTrack, shown: ShownMotion, breaks: readonly number[], limits: AdaptiveLimits): CheckedSampler | null {
  if (ref.track.orientation !== 'none') return resampledRotation(shown.rotation, breaks, limits);
  // Each key's rotation is read inside the time it is held: at a break itself, rounding may still show the one before.
  const values = alignedValues(breaks.map((t, k) => shown.rotation(k + 1 < breaks.length ? (t + breaks[k + 1]) / 2 : t)));
  return { times: [...breaks], values, interpolation: 'STEP', exact: true, insertedKeys: 0, maxError: 0 };
}
