// The batch and WASM memory: views re-acquired after the memory grows (by the batch or by anything else),
// results still right; and steady use never grows the memory.
import { describe, expect, it } from 'vitest';
import { ReferenceTrack } from '../../web/core/reference';
import { loadCore, type Key } from '../../web/core/index';
import { createBatch } from '../../web/core/batches';
import { COMBINATIONS, randomKeys, trackOf } from '../support/adversarialTracks';
import { batchOn, batchPaths, relativeError } from '../support/batchPaths';
import { TOLERANCE } from '../support/core';
import { mulberry32 } from './random';

const paths = await batchPaths();
const random = mulberry32(0x6e0);
const pool = COMBINATIONS.map((c) => {
  const { keys, scale } = randomKeys(random);
  return { track: trackOf(keys, c), scale, reference: new ReferenceTrack(trackOf(keys, c)) };
});

describe.each(paths)('the batch on the $name', (path) => {
  it('re-acquires its views when the memory grows mid-run, and still samples right', async () => {
    const core = await loadCore({ variant: path.core.variant }); // a fresh, small memory
    const batch = createBatch(core, { simd: path.simd });
    const entries = pool.slice(0, 7);
    entries.forEach(({ track }, i) => batch.add(track, i / 7));
    const expected = new Float64Array(16);
    /** Samples at `time`; checks the first slots and every 499th against the reference. */
    const check = (time: number) => {
      const matrices = batch.sample(time);
      expect(matrices).toHaveLength(16 * batch.size);
      for (let i = 0; i < entries.length; i += i < 7 ? 1 : 499) {
        entries[i].reference.sample(time + batch.offsets[i], expected);
        expect(relativeError(matrices, 16 * i, expected, entries[i].scale)).toBeLessThanOrEqual(TOLERANCE);
      }
    };
    check(0.5);

    // The batch grows the memory itself, adding between frames.
    const start = core.memoryBytes;
    for (let round = 0; core.memoryBytes === start; round++) {
      for (let i = 0; i < 500; i++) entries.push(pool[(round + i) % pool.length]);
      entries.slice(-500).forEach(({ track }) => batch.add(track, 0.25));
      check(2.5 + round);
    }
    const oldMatrices = batch.matrices;
    const oldOffsets = batch.offsets;
    const offsets = Array.from(oldOffsets);

    // Something else grows the memory: a huge single track.
    const bytes = core.memoryBytes;
    const keys: Key[] = Array.from({ length: 300_000 }, (_, i) => ({ time: i, position: [i, 0, 0], rotation: [0, 0, 0, 1] }));
    const huge = core.compile({ keys, position: 'bspline-interpolating', orientation: 'slerp' });
    expect(core.memoryBytes).toBeGreaterThan(bytes);
    expect([oldMatrices.length, oldOffsets.length]).toEqual([0, 0]); // detached with the old buffer
    expect(batch.matrices === oldMatrices).toBe(false);
    expect(Array.from(batch.offsets)).toEqual(offsets);
    check(1.5);
    huge.dispose();
    check(-3);
    batch.dispose();
  });

  it('a million sample calls (and 100,000 curve calls) leave the memory size where it was', () => {
    const batch = batchOn(path, { loop: true });
    pool.slice(0, 5).forEach(({ track }) => batch.add(track));
    const curve = new Float32Array(3 * 37);
    batch.sample(0);
    batch.sampleCurve(0, -1, 5, 37, curve);
    const before = path.core.memoryBytes;
    for (let i = 0; i < 1_000_000; i++) batch.sample(i * 0.013);
    for (let i = 0; i < 100_000; i++) batch.sampleCurve(i % 5, -1, 5 + (i % 7), 37, curve);
    expect(path.core.memoryBytes).toBe(before);
    batch.dispose();
  });

  it('adding, replacing and removing tracks again and again does not grow the memory', () => {
    const batch = batchOn(path);
    const round = (i: number) => {
      batch.add(pool[i % pool.length].track);
      batch.replace(batch.size - 1, pool[(i * 7) % pool.length].track);
      if (batch.size > 20) batch.remove(i % batch.size);
      batch.sample(i * 0.1);
    };
    for (let i = 0; i < 2000; i++) round(i);
    const before = path.core.memoryBytes;
    for (let i = 0; i < 50_000; i++) round(i);
    expect(path.core.memoryBytes).toBe(before);
    batch.dispose();
  });
});
