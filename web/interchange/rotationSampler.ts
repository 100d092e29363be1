import { quat } from 'gl-matrix';
import { v4 } from '../core/float64';
import { slerpShortest, type ReferenceTrack } from '../core/ReferenceTrack';
import type { MotionSampler } from './positionSampler';
import { alignHemisphere, rotationAngleBetween } from './quatAngle';

/** The orientation's glTF keys, with what it cost to write them. */
export interface RotationSampler extends MotionSampler {
  /** True when the keys give the document's orientation exactly (up to float precision). */
  readonly exact: boolean;
  /** Keys added beyond the document's own. */
  readonly insertedKeys: number;
  /** The largest angle (radians) between the document's orientation and the keys' (0 when exact). */
  readonly maxError: number;
}

/** A key pair this close to a half turn (|q₀·q₁|) gets a key between: glTF's shortest arc is ambiguous there. */
const NEAR_HALF_TURN = 1e-3;
/** Points checked inside each resampled interval. */
const CHECKS = 16;
/** Intervals are split until their error is under this share of the tolerance (the checks fall between the worst points). */
const SAFETY = 0.9;
const MAX_DEPTH = 24;

/**
 * The orientation as glTF keys. None: STEP on the keys (exact). Slerp: LINEAR, which glTF defines as the
 * shortest-arc slerp (exact; a key is added halfway through a turn of nearly 180°, where the short way
 * is undecided). Euler angles and squad are no path glTF has: LINEAR keys resampled adaptively until the
 * largest angle error is under `tolerance` radians.
 */
export function rotationSampler(ref: ReferenceTrack, tolerance: number): RotationSampler {
  const method = ref.keyCount === 1 ? 'none' : ref.track.orientation;
  if (method === 'euler' || method === 'squad') return resampledSampler(ref, tolerance);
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

/** LINEAR keys at the document's keys and, within each key interval, halving it until the slerp between keys is within `tolerance`. */
function resampledSampler(ref: ReferenceTrack, tolerance: number): RotationSampler {
  const times = [ref.times[0]];
  const quats = [[...ref.rotationAt(v4(), ref.times[0])]];
  let maxError = 0;
  const subdivide = (ta: number, qa: number[], tb: number, qb: number[], depth: number): void => {
    const error = intervalError(ref, ta, qa, tb, qb);
    if (error > tolerance * SAFETY && depth < MAX_DEPTH) {
      const tm = (ta + tb) / 2;
      const qm = [...ref.rotationAt(v4(), tm)];
      subdivide(ta, qa, tm, qm, depth + 1);
      subdivide(tm, qm, tb, qb, depth + 1);
      return;
    }
    maxError = Math.max(maxError, error);
    times.push(tb);
    quats.push(qb);
  };
  for (let i = 0; i + 1 < ref.keyCount; i++) {
    subdivide(ref.times[i], quats[quats.length - 1], ref.times[i + 1], [...ref.rotationAt(v4(), ref.times[i + 1])], 0);
  }
  return {
    times, values: alignedValues(quats), interpolation: 'LINEAR',
    exact: false, insertedKeys: times.length - ref.keyCount, maxError,
  };
}

/** The largest angle between the document's orientation and the slerp from qa to qb, at CHECKS points inside [ta, tb]. */
function intervalError(ref: ReferenceTrack, ta: number, qa: number[], tb: number, qb: number[]): number {
  const a = quat.fromValues(qa[0], qa[1], qa[2], qa[3]);
  const b = quat.fromValues(qb[0], qb[1], qb[2], qb[3]);
  const wanted = v4();
  const written = v4();
  let worst = 0;
  for (let j = 1; j < CHECKS; j++) {
    const s = j / CHECKS;
    ref.rotationAt(wanted, ta + s * (tb - ta));
    slerpShortest(written, a, b, s);
    worst = Math.max(worst, rotationAngleBetween(wanted, written));
  }
  return worst;
}

/** The quaternions flattened, each in the hemisphere of the one before (so even a plain lerp would turn the short way). */
function alignedValues(quats: number[][]): number[] {
  const out: number[] = [];
  let previous: number[] | null = null;
  for (const q of quats) {
    previous = alignHemisphere([...q], previous);
    out.push(...previous);
  }
  return out;
}
