// The WASM core (both variants) against the TS reference: every position x orientation pair, both
// tangent modes, all six Euler orders, on thousands of seeded random tracks with adversarial rotations,
// sampled before, inside, exactly at and after the keys. Worst error relative to the scene's scale.
import { afterAll, describe, expect, it } from 'vitest';
import { ReferenceTrack } from '../../web/core/reference';
import type { CoreVariant, Track } from '../../web/core/index';
import { CORE_VARIANTS, loadBothCores, TOLERANCE } from '../support/core';
import { COMBINATIONS, randomKeys, sampleTimes } from '../support/adversarialTracks';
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

  afterAll(() => {
    console.log(`worst |core - reference| / (max |position| + 1), ${TRACKS_PER_COMBINATION} tracks per combination:`);
    console.table(Object.fromEntries(worst));
  });
});
