// How smooth a compiled track's motion is at a key, read from the core's left and right derivatives there:
// the continuity the lecture talks about (linear's corners, Bézier joints, Hermite's acceleration jumps).
import type { CompiledTrack } from './Core';

/**
 * The smoothness of the motion at one instant, weakest first:
 * - 'step': the pose itself jumps (orientation 'none' at a key);
 * - 'C0': continuous, but the velocity (for orientation: the angular velocity) jumps — a corner;
 * - 'G1': the velocity keeps its direction but its length jumps (a smooth path, a jump in speed);
 * - 'C1': the velocity is continuous, the acceleration jumps;
 * - 'C2': the acceleration is continuous too. (Orientation stops at 'C1': the core gives no angular acceleration.)
 */
export type Continuity = 'step' | 'C0' | 'G1' | 'C1' | 'C2';

/** Relative tolerance of a jump: far above the core's rounding (~1e-13), far below anything visible. */
const JUMP_TOLERANCE = 1e-6;
/** Time before a key at which the pose's left limit is read (relative to the time's size). */
const LEFT_LIMIT = 1e-9;

/** Scratch for the classifiers: two motion samples and two poses (reused, so classifying allocates nothing). */
export class ContinuityScratch {
  readonly left = new Float64Array(9);
  readonly right = new Float64Array(9);
  readonly before = new Float64Array(16);
  readonly at = new Float64Array(16);
}

/** Whether the 3-vectors at `offset` of a and b differ by more than the tolerance, relative to their size. */
export function jumps(a: ArrayLike<number>, b: ArrayLike<number>, offset: number): boolean {
  const size = Math.max(length3(a, offset), length3(b, offset));
  const gap = Math.hypot(a[offset] - b[offset], a[offset + 1] - b[offset + 1], a[offset + 2] - b[offset + 2]);
  return gap > JUMP_TOLERANCE * (1 + size);
}

/** Whether the 3-vectors at `offset` of a and b point the same way (both nonzero, angle below the tolerance). */
function sameDirection(a: ArrayLike<number>, b: ArrayLike<number>, offset: number): boolean {
  const la = length3(a, offset);
  const lb = length3(b, offset);
  if (!(la > 0 && lb > 0)) return false;
  const cross = Math.hypot(
    a[offset + 1] * b[offset + 2] - a[offset + 2] * b[offset + 1],
    a[offset + 2] * b[offset] - a[offset] * b[offset + 2],
    a[offset] * b[offset + 1] - a[offset + 1] * b[offset],
  );
  const dot = a[offset] * b[offset] + a[offset + 1] * b[offset + 1] + a[offset + 2] * b[offset + 2];
  return dot > 0 && cross <= JUMP_TOLERANCE * la * lb;
}

function length3(a: ArrayLike<number>, offset: number): number {
  return Math.hypot(a[offset], a[offset + 1], a[offset + 2]);
}

/** The continuity of the position at `time` (a key's time): from the core's velocity and acceleration on both sides. */
export function positionContinuityAt(track: CompiledTrack, time: number, scratch: ContinuityScratch): Continuity {
  const { left, right } = scratch;
  track.sampleMotion(time, 'left', left);
  track.sampleMotion(time, 'right', right);
  if (jumps(left, right, 0)) return sameDirection(left, right, 0) ? 'G1' : 'C0';
  return jumps(left, right, 3) ? 'C1' : 'C2';
}

/** The continuity of the orientation at `time`: a step when the rotation itself jumps, C0 when the angular velocity does. */
export function orientationContinuityAt(track: CompiledTrack, time: number, scratch: ContinuityScratch): Continuity {
  const { left, right, before, at } = scratch;
  track.sample(time - LEFT_LIMIT * Math.max(1, Math.abs(time)), before);
  track.sample(time, at);
  if (rotationJumps(before, at)) return 'step';
  track.sampleMotion(time, 'left', left);
  track.sampleMotion(time, 'right', right);
  return jumps(left, right, 6) ? 'C0' : 'C1';
}

/** Whether the rotation parts (upper 3x3) of two poses differ by more than the tolerance. */
function rotationJumps(a: ArrayLike<number>, b: ArrayLike<number>): boolean {
  let squared = 0;
  for (let column = 0; column < 3; column++) {
    for (let row = 0; row < 3; row++) squared += (a[column * 4 + row] - b[column * 4 + row]) ** 2;
  }
  return Math.sqrt(squared) > JUMP_TOLERANCE * 10;
}
