// The continuity the lecture talks about, classified at each key from the core's left and right derivatives
// (what the motion plots mark): linear C0, Hermite C1, B-splines C2, Bézier joints C0 unless collinear.
import { describe, expect, it } from 'vitest';
import { ContinuityScratch, orientationContinuityAt, positionContinuityAt } from '../../web/core/continuity';
import type { Key, Quat, Track, Vec3 } from '../../web/core/index';
import { TANGENT_MODES } from '../../web/core/types';
import { CORE_VARIANTS, loadBothCores } from '../support/core';
import { ReferenceTrack } from '../../web/core/reference';
import { rotationVector } from '../../web/core/ReferenceTrack';
import { quat } from 'gl-matrix';
import { quatFromYawPitchRoll } from '../../web/state/document/StudioDocument';
import { mulberry32 } from './random';

const cores = await loadBothCores();
const IDENTITY: Quat = [0, 0, 0, 1];

const TRIALS = 40;

/**
 * Generic keys (seeded): a zigzag in 3D so no three neighbours are collinear, rotations turning by different
 * amounts about different axes; `uneven` spaces the times 0.3–2 s apart, else 1 s as in the lecture.
 */
function genericKeys(random: () => number, count: number, uneven: boolean): Key[] {
  const u = (lo: number, hi: number) => lo + (hi - lo) * random();
  let time = 1;
  return Array.from({ length: count }, (_, i): Key => {
    if (i > 0) time += uneven ? u(0.3, 2) : 1;
    const length = u(0.5, 2.5);
    const position: Vec3 = [i * length, (i % 2) * 2 * length, ((i >> 1) % 2) * 1.5 * length];
    return { time, position, rotation: quatFromYawPitchRoll(u(-170, 170), u(-80, 80), u(-170, 170)) };
  });
}

const key = (time: number, position: Vec3, rotation: Quat = IDENTITY): Key => ({ time, position, rotation });

describe.each(cores)('the $variant core\'s continuity at the keys', (core) => {
  const scratch = new ContinuityScratch();
  const positionsAt = (track: Track) => {
    const compiled = core.compile(track);
    const kinds = track.keys.slice(1, -1).map((k) => positionContinuityAt(compiled, k.time, scratch));
    compiled.dispose();
    return kinds;
  };
  const orientationsAt = (track: Track) => {
    const compiled = core.compile(track);
    const kinds = track.keys.slice(1, -1).map((k) => orientationContinuityAt(compiled, k.time, scratch));
    compiled.dispose();
    return kinds;
  };

  it.each([
    ['linear', 'C0'], ['hermite', 'C1'], ['bspline', 'C2'], ['bspline-interpolating', 'C2'],
  ] as const)('%s is %s at every inner key of evenly timed keys', (position, expected) => {
    const random = mulberry32(0xc0de);
    for (let n = 0; n < TRIALS; n++) {
      const tangents = TANGENT_MODES[n % TANGENT_MODES.length]; // each mode: one tangent per key, so Hermite stays C1
      expect(positionsAt({ keys: genericKeys(random, 6, false), position, orientation: 'slerp', tangents })).toEqual([expected, expected, expected, expected]);
    }
  });

  it('keys at uneven times: Hermite stays C1 (its tangents are per second), the B-splines become G1 (each segment runs its s at its own rate)', () => {
    const random = mulberry32(0xbeef);
    for (let n = 0; n < TRIALS; n++) {
      const keys = genericKeys(random, 6, true);
      expect(positionsAt({ keys, position: 'hermite', orientation: 'slerp' })).toEqual(['C1', 'C1', 'C1', 'C1']);
      expect(positionsAt({ keys, position: 'bspline', orientation: 'slerp' })).toEqual(['G1', 'G1', 'G1', 'G1']);
      expect(positionsAt({ keys, position: 'bspline-interpolating', orientation: 'slerp' })).toEqual(['G1', 'G1', 'G1', 'G1']);
    }
  });

  it('keys at uneven times: next-difference stays C1 (per second); the sample code\'s axis is G1 (one unit tangent per key in each segment\'s s: the same direction, the speed 1/d jumps)', () => {
    const random = mulberry32(0xface);
    for (let n = 0; n < TRIALS; n++) {
      const keys = genericKeys(random, 6, true);
      expect(positionsAt({ keys, position: 'hermite', orientation: 'slerp', tangents: 'next-difference' })).toEqual(['C1', 'C1', 'C1', 'C1']);
      expect(positionsAt({ keys, position: 'hermite', orientation: 'slerp', tangents: 'sample-code-axis' })).toEqual(['G1', 'G1', 'G1', 'G1']);
    }
  });

  it('Bézier is C2 inside a group, and at a joint C0 unless the points around it are collinear (G1), C1 when evenly spaced too', () => {
    const at = (p2: Vec3, p4: Vec3) => positionsAt({
      keys: [key(1, [0, 0, 0]), key(2, [1, 2, 0]), key(3, p2), key(4, [4, 2, 0]), key(5, p4), key(6, [7, 0, 1]), key(7, [8, 1, 2])],
      position: 'bezier', orientation: 'slerp',
    });
    expect(at([3, 3, 0], [5, 3, 0])).toEqual(['C2', 'C2', 'C0', 'C2', 'C2']); // a corner at key 4
    expect(at([3, 1, 0], [6, 4, 0])).toEqual(['C2', 'C2', 'G1', 'C2', 'C2']); // collinear, handles 1:2: the speed jumps
    expect(at([3, 1, 0], [5, 3, 0])).toEqual(['C2', 'C2', 'C1', 'C2', 'C2']); // collinear and even: smooth
  });

  it('orientation none steps at every key; Euler and slerp turn at a new rate there (C0), except a steady turn about one axis (C1)', () => {
    const random = mulberry32(0xf00d);
    for (let n = 0; n < TRIALS; n++) {
      const keys = genericKeys(random, 5, n % 2 === 1);
      expect(orientationsAt({ keys, position: 'linear', orientation: 'none' })).toEqual(['step', 'step', 'step']);
      expect(orientationsAt({ keys, position: 'linear', orientation: 'slerp' })).toEqual(['C0', 'C0', 'C0']);
      expect(orientationsAt({ keys, position: 'linear', orientation: 'euler', eulerOrder: 'ZYX' })).toEqual(['C0', 'C0', 'C0']);
    }
    const aboutY = (degrees: number): Quat => [0, Math.sin((degrees * Math.PI) / 360), 0, Math.cos((degrees * Math.PI) / 360)];
    const steady = [0, 40, 80, 120].map((a, i) => key(i + 1, [i, 0, 0], aboutY(a)));
    expect(orientationsAt({ keys: steady, position: 'linear', orientation: 'slerp' })).toEqual(['C1', 'C1']);
    expect(orientationsAt({ keys: steady, position: 'linear', orientation: 'euler', eulerOrder: 'YXZ' })).toEqual(['C1', 'C1']);
  });
});

/** The one-sided angular velocities at `time` from the reference's poses alone: the turn over ε before and after it. */
function oneSidedOmegas(track: ReferenceTrack, time: number, epsilon: number): [Float64Array, Float64Array] {
  const at = (t: number) => track.rotationAt(new Float64Array(4), t);
  const turn = (from: quat, to: quat) => rotationVector(new Float64Array(3), quat.multiply(new Float64Array(4), to, quat.conjugate(new Float64Array(4), from)));
  const scale = (v: Float64Array) => v.map((c) => c / epsilon) as Float64Array;
  return [scale(turn(at(time - epsilon), at(time)) as Float64Array), scale(turn(at(time), at(time + epsilon)) as Float64Array)];
}

describe('squad at the keys', () => {
  const gap = (a: ArrayLike<number>, b: ArrayLike<number>) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
  const size = (a: ArrayLike<number>) => Math.hypot(a[0], a[1], a[2]);

  it.each([false, true])('passes through every key, and its one-sided angular velocities agree at the inner keys where slerp\'s differ (uneven times: %s)', (uneven) => {
    const random = mulberry32(uneven ? 0x5ad2 : 0x5ad1);
    for (let n = 0; n < TRIALS; n++) {
      const keys = genericKeys(random, 5, uneven);
      const squad = new ReferenceTrack({ keys, position: 'linear', orientation: 'squad' });
      const slerp = new ReferenceTrack({ keys, position: 'linear', orientation: 'slerp' });
      keys.forEach((k, i) => {
        const q = squad.rotationAt(new Float64Array(4), k.time);
        expect(Math.abs(quat.dot(q, squad.rotations[i]))).toBeCloseTo(1, 12);
      });
      for (const k of keys.slice(1, -1)) {
        const epsilon = 1e-6;
        const [left, right] = oneSidedOmegas(squad, k.time, epsilon);
        expect(gap(left, right)).toBeLessThan(1e-4 * (1 + size(left)));
        const [slerpLeft, slerpRight] = oneSidedOmegas(slerp, k.time, epsilon);
        expect(gap(slerpLeft, slerpRight)).toBeGreaterThan(0.05 * size(slerpLeft));
        // The reference's own ω on each side (the core's formula) agrees with the poses'.
        expect(gap(squad.angularVelocityAt(new Float64Array(3), k.time, 'left'), left)).toBeLessThan(1e-4 * (1 + size(left)));
        expect(gap(squad.angularVelocityAt(new Float64Array(3), k.time, 'right'), right)).toBeLessThan(1e-4 * (1 + size(right)));
      }
    }
  });

  it.each(cores)('the $variant core marks squad C1 at every inner key and C0 at the ends, even and uneven times', (core) => {
    const random = mulberry32(0x5ad3);
    const scratch = new ContinuityScratch();
    for (let n = 0; n < TRIALS; n++) {
      const keys = genericKeys(random, 5, n % 2 === 1);
      const compiled = core.compile({ keys, position: 'linear', orientation: 'squad' });
      expect(keys.map((k) => orientationContinuityAt(compiled, k.time, scratch))).toEqual(['C0', 'C1', 'C1', 'C1', 'C0']);
      compiled.dispose();
    }
  });
});
