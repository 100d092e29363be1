// The core's motion turned into plot arrays: sample times laid out per segment (each key twice, its left and
// right limits, so a jump plots as a vertical step, not a slope), filled from CompiledTrack.sampleMotion.
import type { CompiledTrack } from '../../core/Core';

/** Which part of the motion (the offset into sampleMotion's 9 numbers). */
export const VELOCITY = 0;
export const ACCELERATION = 3;
export const ANGULAR_VELOCITY = 6;

/** The plots' sample times, rebuilt in place when the key times change. */
export class MotionTimeline {
  /** Times, non-decreasing; a key inside the track appears twice. */
  x = new Float64Array(0);
  /** 1 where the sample is a segment's end (take the left derivative), else 0. */
  left = new Uint8Array(0);
  count = 0;
  private keyTimes: readonly number[] = [];

  /** Lays out about `target` samples over the keys' span, each segment getting its share by duration (at least 2). */
  build(times: readonly number[], target: number): void {
    if (sameTimes(times, this.keyTimes)) return;
    this.keyTimes = times.slice();
    const last = times.length - 1;
    const span = times[last] - times[0];
    const perSegment = (i: number) => Math.max(2, Math.round((target * (times[i + 1] - times[i])) / span));
    let count = last === 0 ? 1 : 0;
    for (let i = 0; i < last; i++) count += perSegment(i) + 1;
    if (this.x.length < count) {
      this.x = new Float64Array(count);
      this.left = new Uint8Array(count);
    }
    let k = 0;
    if (last === 0) this.put(k++, times[0], 0);
    for (let i = 0; i < last; i++) {
      const n = perSegment(i);
      const a = times[i];
      const d = times[i + 1] - a;
      for (let j = 0; j < n; j++) this.put(k++, a + (d * j) / n, 0);
      this.put(k++, times[i + 1], 1);
    }
    this.count = k;
  }

  private put(k: number, time: number, left: number): void {
    this.x[k] = time;
    this.left[k] = left;
  }
}

function sameTimes(a: readonly number[], b: readonly number[]): boolean {
  return a.length === b.length && a.every((t, i) => t === b[i]);
}

const motion = new Float64Array(9);
const pose = new Float64Array(16);

/** out[k] = |part of the motion| × scale at each timeline sample (left limits at segment ends). */
export function fillMagnitude(track: CompiledTrack, timeline: MotionTimeline, part: number, scale: number, out: Float64Array): Float64Array {
  for (let k = 0; k < timeline.count; k++) {
    track.sampleMotion(timeline.x[k], timeline.left[k] ? 'left' : 'right', motion);
    out[k] = scale * Math.hypot(motion[part], motion[part + 1], motion[part + 2]);
  }
  return out;
}

/** out[axis][k] = the position's coordinate `axis` at each timeline sample. */
export function fillPosition(track: CompiledTrack, timeline: MotionTimeline, out: readonly Float64Array[]): void {
  for (let k = 0; k < timeline.count; k++) {
    track.sample(timeline.x[k], pose);
    for (let axis = 0; axis < 3; axis++) out[axis][k] = pose[12 + axis];
  }
}

/** |part of the motion| × scale at `time` (the right side: what the object does from now on). */
export function magnitudeAt(track: CompiledTrack, time: number, part: number, scale: number): number {
  track.sampleMotion(time, 'right', motion);
  return scale * Math.hypot(motion[part], motion[part + 1], motion[part + 2]);
}
