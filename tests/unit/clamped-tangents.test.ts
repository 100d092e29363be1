// No-overshoot ('clamped') Hermite tangents: every segment stays within its two keys in each coordinate,
// a key that is an extremum of a coordinate gets a flat tangent in it, on the reference and both WASM builds.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { ReferenceTrack } from '../../web/core/ReferenceTrack';
import type { Key, TangentMode, Track } from '../../web/core/types';
import { keysArb } from '../support/arbitraries';
import { translation } from '../support/poseMath';
import { allSamplers } from '../support/allSamplers';

const samplers = await allSamplers();
const STEPS = 97;
const hermite = (keys: Key[], tangents: TangentMode): Track => ({ keys, position: 'hermite', orientation: 'slerp', tangents });

/** The largest distance (relative to the keys' scale) by which a segment leaves its keys' range in a coordinate. */
function worstOvershoot(keys: Key[], at: (time: number) => ArrayLike<number>): number {
  let worst = 0;
  for (let i = 0; i + 1 < keys.length; i++) {
    const [a, b] = [keys[i], keys[i + 1]];
    for (let k = 0; k <= STEPS; k++) {
      const p = at(a.time + ((b.time - a.time) * k) / STEPS);
      for (let axis = 0; axis < 3; axis++) {
        const lo = Math.min(a.position[axis], b.position[axis]);
        const hi = Math.max(a.position[axis], b.position[axis]);
        const scale = 1 + Math.abs(lo) + Math.abs(hi);
        worst = Math.max(worst, (lo - p[axis]) / scale, (p[axis] - hi) / scale);
      }
    }
  }
  return worst;
}

/** Keys whose middle one is a peak in y and whose x rises unevenly: Catmull-Rom overshoots both. */
const EXAMPLE: Key[] = [
  { time: 0, position: [0, 0, 0], rotation: [0, 0, 0, 1] },
  { time: 1, position: [0.1, 2, 0], rotation: [0, 0, 0, 1] },
  { time: 1.2, position: [4, 1.9, 0], rotation: [0, 0, 0, 1] },
  { time: 3, position: [4.2, 0, 0], rotation: [0, 0, 0, 1] },
];

describe.each(samplers)('$name', (sampler) => {
  const sampled = (track: Track) => {
    const f = sampler.prepare(track);
    return (time: number) => translation(f(time, new Float64Array(16)));
  };

  it('clamped: no segment leaves the range of its two keys in any coordinate (random uneven keys)', () => {
    fc.assert(fc.property(keysArb(2, 12), (keys) => {
      expect(worstOvershoot(keys, sampled(hermite(keys, 'clamped')))).toBeLessThan(1e-12);
    }), { numRuns: 300 });
  });

  it('the example: Catmull-Rom overshoots, clamped does not', () => {
    expect(worstOvershoot(EXAMPLE, sampled(hermite(EXAMPLE, 'catmull-rom')))).toBeGreaterThan(0.01);
    expect(worstOvershoot(EXAMPLE, sampled(hermite(EXAMPLE, 'clamped')))).toBeLessThan(1e-12);
  });
});

describe('clamped tangents (reference)', () => {
  it('are flat in a coordinate where the key is its extremum, and Catmull-Rom\'s where that is within 3× both slopes', () => {
    fc.assert(fc.property(keysArb(3, 12), (keys) => {
      const clamped = new ReferenceTrack(hermite(keys, 'clamped')).tangents;
      const catmullRom = new ReferenceTrack(hermite(keys, 'catmull-rom')).tangents;
      for (let i = 1; i + 1 < keys.length; i++) {
        for (let axis = 0; axis < 3; axis++) {
          const a = (keys[i].position[axis] - keys[i - 1].position[axis]) / (keys[i].time - keys[i - 1].time);
          const b = (keys[i + 1].position[axis] - keys[i].position[axis]) / (keys[i + 1].time - keys[i].time);
          const m = catmullRom[i][axis];
          if (a * b <= 0) expect(clamped[i][axis]).toBe(0);
          else if (Math.abs(m) <= 3 * Math.min(Math.abs(a), Math.abs(b))) expect(clamped[i][axis]).toBe(m);
          else expect(Math.abs(clamped[i][axis])).toBeCloseTo(3 * Math.min(Math.abs(a), Math.abs(b)), 12);
        }
      }
      expect(clamped[0]).toEqual(catmullRom[0]);
      expect(clamped.at(-1)).toEqual(catmullRom.at(-1));
    }), { numRuns: 300 });
  });
});
