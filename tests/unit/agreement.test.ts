// The WASM core (both variants) against the TS reference: every position x orientation pair, both
// tangent modes, all six Euler orders, on thousands of seeded random tracks with adversarial rotations,
// sampled before, inside, exactly at and after the keys. Worst error relative to the scene's scale.
import { afterAll, describe, expect, it } from 'vitest';
import { ReferenceTrack } from '../../web/core/reference';
import type { CoreVariant, Track } from '../../web/core/index';
import { CORE_VARIANTS, loadBothCores, TOLERANCE } from '../support/core';
import { COMBINATIONS, squadStressKeys, randomKeys, sampleTimes } from '../support/adversarialTracks';
import { mulberry32 } from './random';

const TRACKS_PER_COMBINATION = 250;
const cores = await loadBothCores();

/** Worst relative error per method pair and variant, with the case that gave it, for the report. */
const worst = new Map<string, Record<string, number | string>>();

function record(pair: string, variant: CoreVariant, error: number, where: string): void {
  const row = worst.get(pair) ?? { scalar: 0, simd: 0, 'worst case': '' };
  if (error > (row[variant] as number)) {
    row[variant] = error;
    if (error >= Math.max(row.scalar as number, row.simd as number)) row['worst case'] = where;
  }
  worst.set(pair, row);
}

describe('the WASM core agrees with the TS reference', () => {
  it.each(COMBINATIONS.map((c, index) => ({ ...c, index, label: `${c.position}${c.tangents ? `/${c.tangents}` : ''} × ${c.orientation}${c.orientation === 'euler' ? `/${c.eulerOrder}` : ''}` })))(
    '$label',
    ({ position, orientation, tangents, eulerOrder, index, label }) => {
      const random = mulberry32(0x5eed + 7919 * index);
      const pose = new Float64Array(16);
      const expected = new Float64Array(16);
      const pair = `${position} × ${orientation}`;
      const worstHere = { scalar: 0, simd: 0 };
      for (let n = 0; n < TRACKS_PER_COMBINATION; n++) {
        const { keys, scale } = randomKeys(random);
        const track: Track = { keys, position, orientation, ...(tangents ? { tangents } : {}), eulerOrder };
        const reference = new ReferenceTrack(track);
        const times = sampleTimes(random, keys);
        cores.forEach((core) => {
          const compiled = core.compile(track);
          for (const time of times) {
            reference.sample(time, expected);
            compiled.sample(time, pose);
            let error = 0;
            for (let k = 0; k < 16; k++) error = Math.max(error, Math.abs(pose[k] - expected[k]) / scale);
            if (error > worstHere[core.variant]) {
              worstHere[core.variant] = error;
              record(pair, core.variant, error, `${label}, ${keys.length} keys, track ${n}, t=${time}`);
            }
          }
          compiled.dispose();
        });
      }
      expect(worstHere.scalar).toBeLessThanOrEqual(TOLERANCE);
      expect(worstHere.simd).toBeLessThanOrEqual(TOLERANCE);
    },
  );

  it('squad on keys that stress it (opposite inner points, 1e-6 s beside 1e5 s gaps, 1 and 2 keys): poses and angular velocity', () => {
    const random = mulberry32(0x50ad);
    const pose = new Float64Array(16);
    const expected = new Float64Array(16);
    const motion = new Float64Array(9);
    const omega = new Float64Array(3);
    let worstPose = 0;
    let worstOmega = 0;
    for (let n = 0; n < 300; n++) {
      const { keys, scale } = squadStressKeys(random);
      const track: Track = { keys, position: 'linear', orientation: 'squad' };
      const reference = new ReferenceTrack(track);
      for (const core of cores) {
        const compiled = core.compile(track);
        for (const time of sampleTimes(random, keys)) {
          reference.sample(time, expected);
          compiled.sample(time, pose);
          for (let k = 0; k < 16; k++) worstPose = Math.max(worstPose, Math.abs(pose[k] - expected[k]) / scale);
          compiled.sampleMotion(time, 'right', motion);
          reference.angularVelocityAt(omega, time, 'right');
          // Relative to the segment's own rate of turning: at a turning point (back and forth by 180°) ω itself is ~0.
          const segment = reference.segmentForDerivative(time, 'right');
          const span = segment && keys.length > 1 ? reference.squadSpans[segment.index] : null;
          const rate = span ? (2 * (span.keys.theta + span.inner.theta)) / (reference.times[segment!.index + 1] - reference.times[segment!.index]) : 0;
          const size = Math.hypot(omega[0], omega[1], omega[2]) + rate;
          // The difference quotient's rounding, ~1e-16 / (2δ d) rad/s (δ = 1e-5), on top: both sides round alike but not equally.
          const d = segment ? reference.times[segment.index + 1] - reference.times[segment.index] : 1;
          const gap = Math.hypot(motion[6] - omega[0], motion[7] - omega[1], motion[8] - omega[2]);
          worstOmega = Math.max(worstOmega, Math.max(0, gap - 1e-10 / d) / (1 + size));
        }
        compiled.dispose();
      }
    }
    record('squad stress', 'scalar', worstPose, `poses; ω relative ${worstOmega.toExponential(2)}`);
    expect(worstPose).toBeLessThanOrEqual(TOLERANCE);
    expect(worstOmega).toBeLessThanOrEqual(1e-8);
  });

  afterAll(() => {
    console.log(`worst |core - reference| / (max |position| + 1), ${TRACKS_PER_COMBINATION} tracks per combination:`);
    console.table(Object.fromEntries(worst));
  });
});
