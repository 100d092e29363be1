import { mat4, quat } from 'gl-matrix';
import { normalizeKeyRotation } from '../../core/quaternion';
import { slerpArc } from '../../core/ReferenceTrack';
import type { Track } from '../../core/types';

/**
 * Slerp as a first attempt writes it: from q_i straight to q_{i+1} as stored, with no check of the dot product's
 * sign. Where q_i · q_{i+1} < 0 (a key stored as −q) it turns the long way round, 2·acos(q_i · q_{i+1}) > 180°,
 * where the core's slerp flips q_{i+1} and turns the short 2·acos|q_i · q_{i+1}|. For the q and −q example only:
 * the core's slerp is left as it is.
 */
export class NaiveSlerp {
  private readonly times: readonly number[];
  private readonly rotations: readonly quat[];
  private readonly q = quat.create();

  constructor(track: Track) {
    this.times = track.keys.map((k) => k.time);
    this.rotations = track.keys.map((k) => normalizeKeyRotation(quat.create(), k.rotation));
  }

  get segmentCount(): number {
    return Math.max(0, this.times.length - 1);
  }

  /** The segment under `time` (keys i, i+1), clamped to the first and last; `left` takes the one ending at a key. */
  segmentAt(time: number, left = false): number {
    const t = this.times;
    let i = 0;
    while (i < t.length - 2 && (left ? time > t[i + 1] : time >= t[i + 1])) i++;
    return i;
  }

  /** q_i · q_{i+1} over segment i, as stored. */
  dot(i: number): number {
    return quat.dot(this.rotations[i], this.rotations[i + 1]);
  }

  /** The angle naive slerp turns over segment i (radians): the long way when the dot product is negative. */
  turn(i: number): number {
    return 2 * Math.acos(Math.min(1, Math.max(-1, this.dot(i))));
  }

  /** The angle slerp along the shorter arc turns over segment i (radians). */
  shortestTurn(i: number): number {
    return 2 * Math.acos(Math.min(1, Math.abs(this.dot(i))));
  }

  /** |ω| at `time` (rad/s): constant over a segment, 0 before the first key and after the last. */
  angularSpeed(time: number, left = false): number {
    const t = this.times;
    if (t.length < 2 || time < t[0] || time > t[t.length - 1] || (!left && time === t[t.length - 1]) || (left && time === t[0])) return 0;
    const i = this.segmentAt(time, left);
    return this.turn(i) / (t[i + 1] - t[i]);
  }

  /** The pose at `time`: naive slerp's rotation with the translation of `pose` (column-major 4×4). */
  sample(time: number, pose: ArrayLike<number>, out: mat4): mat4 {
    const t = this.times;
    const i = this.segmentAt(time);
    const s = t.length < 2 ? 0 : Math.min(1, Math.max(0, (time - t[i]) / (t[i + 1] - t[i])));
    const q = t.length < 2 ? quat.copy(this.q, this.rotations[0]) : slerpArc(this.q, this.rotations[i], this.rotations[i + 1], s);
    mat4.fromQuat(out, q);
    out[12] = pose[12];
    out[13] = pose[13];
    out[14] = pose[14];
    return out;
  }
}
