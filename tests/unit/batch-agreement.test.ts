// The batch sampler (every path) against the TS reference and the single-track core: random mixes of every
// method combination (both tangent modes, all Euler orders) with adversarial rotations in one batch, each
// track at its own times (through the offsets: before, at, between and after its keys).
import { describe, expect, it } from 'vitest';
import { ReferenceTrack } from '../../web/core/reference';
import type { CompiledTrack } from '../../web/core/index';
import { COMBINATIONS, pick, randomKeys, sampleTimes, squadStressKeys, trackOf } from '../support/adversarialTracks';
import { batchOn, batchPaths, relativeError, worstBatchError } from '../support/batchPaths';
import { TOLERANCE } from '../support/core';
import { mulberry32 } from './random';

const TRACKS = 1500;
const ROUNDS = 40;
const paths = await batchPaths();

/** The batch's tracks: references, the single-track core's compiled tracks, their sample times and scales. */
function mix(seed: number) {
  const random = mulberry32(seed);
  const tracks = Array.from({ length: TRACKS }, () => {
    const combination = pick(random, COMBINATIONS);
    const { keys, scale } = randomKeys(random);
    const track = trackOf(keys, combination);
    return { track, combination, reference: new ReferenceTrack(track), times: sampleTimes(random, keys), scale };
  });
  expect(new Set(tracks.map((t) => t.combination)).size).toBe(COMBINATIONS.length); // every combination is in the mix
  return tracks;
}

describe.each(paths)('the batch on the $name', (path) => {
  it('agrees with the TS reference and the single-track core on a random mix of every method', () => {
    const tracks = mix(0xba7c4);
    const batch = batchOn(path, { capacity: TRACKS });
    tracks.forEach(({ track }) => batch.add(track));
    const singles: CompiledTrack[] = tracks.map(({ track }) => path.core.compile(track));
    const expected = new Float64Array(16);
    const single = new Float64Array(16);
    let worstReference = 0;
    let worstSingle = 0;
    for (let round = 0; round < ROUNDS; round++) {
      const offsets = batch.offsets;
      tracks.forEach(({ times }, i) => (offsets[i] = times[(round * 7 + i) % times.length]));
      const matrices = batch.sample(0);
      tracks.forEach(({ reference, scale }, i) => {
        reference.sample(offsets[i], expected);
        singles[i].sample(offsets[i], single);
        worstReference = Math.max(worstReference, relativeError(matrices, 16 * i, expected, scale));
        worstSingle = Math.max(worstSingle, relativeError(matrices, 16 * i, single, scale));
      });
    }
    singles.forEach((s) => s.dispose());
    batch.dispose();
    console.log(`${path.name}: worst relative error vs reference ${worstReference.toExponential(2)}, vs single-track core ${worstSingle.toExponential(2)}`);
    expect(worstReference).toBeLessThanOrEqual(TOLERANCE);
    expect(worstSingle).toBeLessThanOrEqual(TOLERANCE);
  });
});

describe.each(paths)('squad in the batch on the $name', (path) => {
  it('agrees with the TS reference on keys that stress it (opposite inner points, 1e-6 s beside 1e5 s gaps, 1 and 2 keys)', () => {
    const random = mulberry32(0x50ad);
    const tracks = Array.from({ length: 300 }, () => {
      const { keys, scale } = squadStressKeys(random);
      const track = { keys, position: 'linear', orientation: 'squad' } as const;
      return { track, reference: new ReferenceTrack(track), times: sampleTimes(random, keys), scale };
    });
    const worst = worstBatchError(path, tracks, 30);
    console.log(`${path.name}: squad stress, worst relative error vs reference ${worst.toExponential(2)}`);
    expect(worst).toBeLessThanOrEqual(TOLERANCE);
  });
});

describe('the SIMD path', () => {
  it('equals the scalar path within the tolerance (and in practice bit for bit: the same float operations)', () => {
    const tracks = mix(0x51d);
    const [, scalarPath, simdPath] = paths;
    const batches = [batchOn(scalarPath), batchOn(simdPath)];
    for (const batch of batches) tracks.forEach(({ track }) => batch.add(track));
    let worst = 0;
    let differing = 0;
    for (let round = 0; round < ROUNDS; round++) {
      const [a, b] = batches.map((batch) => {
        tracks.forEach(({ times }, i) => (batch.offsets[i] = times[(round * 5 + i) % times.length]));
        return Float32Array.from(batch.sample(0));
      });
      tracks.forEach(({ scale }, i) => {
        const error = relativeError(a, 16 * i, b.subarray(16 * i, 16 * i + 16), scale);
        worst = Math.max(worst, error);
        if (error > 0) differing++;
      });
    }
    batches.forEach((batch) => batch.dispose());
    console.log(`SIMD vs scalar: worst ${worst.toExponential(2)}, ${differing} of ${ROUNDS * TRACKS} poses not bit-identical`);
    expect(worst).toBeLessThanOrEqual(TOLERANCE);
  });
});
