// The lecture's two ways to a Hermite key velocity, as the slides state them: next-difference (方法1, the difference
// to the next key) and sample-code-axis (方法2, the sample code's negated column 2 of the key's rotation, unit length
// in the segment's own s). Checked on the reference's and both cores' analytic velocity at each key.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { mat3 } from 'gl-matrix';
import { ReferenceTrack } from '../../web/core/reference';
import type { MotionSide } from '../../web/core/Core';
import { normalizeKeyRotation } from '../../web/core/quaternion';
import type { Key, TangentMode, Track, Vec3 } from '../../web/core/types';
import { keysArb } from '../support/arbitraries';
import { loadBothCores } from '../support/core';
import { maxDiff, translation } from '../support/poseMath';

const cores = await loadBothCores();
const RUNS = 100;

type Velocity = (time: number, side: MotionSide) => ArrayLike<number>;
interface Prepared { velocity: Velocity; position: (time: number) => ArrayLike<number>; dispose(): void }

const samplers: { name: string; prepare(track: Track): Prepared }[] = [
  {
    name: 'reference',
    prepare(track) {
      const r = new ReferenceTrack(track);
      return {
        velocity: (time, side) => r.positionDerivativeAt(new Float64Array(3), time, 1, side),
        position: (time) => r.positionAt(new Float64Array(3), time),
        dispose: () => undefined,
      };
    },
  },
  ...cores.map((core) => ({
    name: `wasm-${core.variant}`,
    prepare(track: Track): Prepared {
      const c = core.compile(track);
      return {
        velocity: (time: number, side: MotionSide) => c.sampleMotion(time, side, new Float64Array(9)).subarray(0, 3),
        position: (time: number) => translation(c.sample(time, new Float64Array(16))),
        dispose: () => c.dispose(),
      };
    },
  })),
];

const hermite = (keys: Key[], tangents: TangentMode): Track => ({ keys, position: 'hermite', orientation: 'slerp', tangents });

/** −(column 2 of the key's rotation matrix), as the sample code's getColumn(2) and negate(). */
function negatedColumn2(k: Key): Vec3 {
  const m = mat3.fromQuat(new Float64Array(9) as unknown as mat3, normalizeKeyRotation(new Float64Array(4), k.rotation));
  return [-m[6], -m[7], -m[8]];
}

const scaled = (a: ArrayLike<number>, k: number): Vec3 => [a[0] * k, a[1] * k, a[2] * k];
const size = (a: ArrayLike<number>) => Math.hypot(a[0], a[1], a[2]);
/** The velocity of the straight line from key `a` to key `b`: (p_b - p_a) / (t_b - t_a). */
const chordVelocity = (a: Key, b: Key): Vec3 => scaled([0, 1, 2].map((c) => b.position[c] - a.position[c]), 1 / (b.time - a.time));

describe.each(samplers)('$name', (sampler) => {
  it('next-difference passes through every key, and at key i < n-1 its velocity is (p_{i+1} - p_i) / d_i', () => {
    fc.assert(fc.property(keysArb(2, 10), (keys) => {
      const f = sampler.prepare(hermite(keys, 'next-difference'));
      for (const k of keys) expect(maxDiff(f.position(k.time), k.position)).toBeLessThan(1e-8);
      for (let i = 0; i < keys.length - 1; i++) {
        const expected = chordVelocity(keys[i], keys[i + 1]);
        expect(maxDiff(f.velocity(keys[i].time, 'right'), expected)).toBeLessThan(1e-7 * (1 + size(expected)));
      }
      // The last key takes the last segment's difference.
      const n = keys.length;
      const last = chordVelocity(keys[n - 2], keys[n - 1]);
      expect(maxDiff(f.velocity(keys[n - 1].time, 'left'), last)).toBeLessThan(1e-7 * (1 + size(last)));
      f.dispose();
    }), { numRuns: RUNS });
  });

  it('sample-code-axis: in s the velocity at each key is −column 2 of its rotation (unit), so dp/dt is that / d', () => {
    fc.assert(fc.property(keysArb(2, 10), (keys) => {
      const f = sampler.prepare(hermite(keys, 'sample-code-axis'));
      for (const k of keys) expect(maxDiff(f.position(k.time), k.position)).toBeLessThan(1e-8);
      for (let i = 0; i < keys.length - 1; i++) {
        const d = keys[i + 1].time - keys[i].time;
        const start = negatedColumn2(keys[i]);
        const end = negatedColumn2(keys[i + 1]);
        expect(size(start)).toBeCloseTo(1, 12);
        expect(maxDiff(scaled(f.velocity(keys[i].time, 'right'), d), start)).toBeLessThan(1e-7);
        expect(maxDiff(scaled(f.velocity(keys[i + 1].time, 'left'), d), end)).toBeLessThan(1e-7);
      }
      f.dispose();
    }), { numRuns: RUNS });
  });
});

describe('the two ways differ from the existing modes', () => {
  it('next-difference is not Catmull-Rom and sample-code-axis is not forward-axis (the sign and the speed)', () => {
    const keys: Key[] = [
      { time: 0, position: [0, 0, 0], rotation: [0, 0, 0, 1] },
      { time: 2, position: [2, 1, 0], rotation: [0, 0.3826834, 0, 0.9238795] },
      { time: 3, position: [3, 0, 2], rotation: [0, 0.7071068, 0, 0.7071068] },
    ];
    const at = (tangents: TangentMode) => new ReferenceTrack(hermite(keys, tangents)).positionDerivativeAt(new Float64Array(3), 2, 1, 'right');
    expect(maxDiff(at('next-difference'), at('catmull-rom'))).toBeGreaterThan(0.1);
    expect(maxDiff(at('sample-code-axis'), at('forward-axis'))).toBeGreaterThan(0.1);
  });
});
