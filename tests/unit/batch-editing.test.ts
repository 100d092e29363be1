// The batch's slots: sizes that are not a multiple of four, per-slot offsets, looping, add / replace /
// remove (dense slots: the last moves into a hole), and the refusals, as typed errors.
import { describe, expect, it } from 'vitest';
import { ReferenceTrack } from '../../web/core/reference';
import { BatchError, BatchErrorCode, TrackError, TrackErrorCode, type BatchSampler, type Key, type Track } from '../../web/core/index';
import { COMBINATIONS, randomKeys, trackOf } from '../support/adversarialTracks';
import { createBatch } from '../../web/core/batches';
import { batchOn, batchPaths, relativeError } from '../support/batchPaths';
import { TOLERANCE } from '../support/core';
import { mulberry32 } from './random';

const paths = await batchPaths();
const random = mulberry32(0xed17);
/** Tracks of every combination, in order, with their scales. */
const pool = COMBINATIONS.map((c) => {
  const { keys, scale } = randomKeys(random);
  return { track: trackOf(keys, c), scale };
});
const key = (time: number, position: Key['position'], rotation: Key['rotation'] = [0, 0, 0, 1]): Key => ({ time, position, rotation });

/** Worst error of every slot of `batch` (last sampled at `time`) against the reference of `tracks[slot]`. */
function worstError(batch: BatchSampler, entries: readonly { track: Track; scale: number }[], time: number): number {
  const expected = new Float64Array(16);
  const matrices = batch.matrices;
  let worst = 0;
  entries.forEach(({ track, scale }, slot) => {
    new ReferenceTrack(track).sample(time + batch.offsets[slot], expected);
    worst = Math.max(worst, relativeError(matrices, 16 * slot, expected, scale));
  });
  return worst;
}

describe.each(paths)('the batch on the $name', (path) => {
  it.each([0, 1, 3, 5, 6, 7, 13])('samples %i tracks (lane groups of four and their tails)', (n) => {
    const batch = batchOn(path);
    const entries = pool.slice(0, n);
    entries.forEach(({ track }, i) => expect(batch.add(track, 0.37 * i - 2)).toBe(i));
    expect(batch.size).toBe(n);
    const matrices = batch.sample(1.25);
    expect(matrices).toHaveLength(16 * n);
    expect(worstError(batch, entries, 1.25)).toBeLessThanOrEqual(TOLERANCE);
    batch.dispose();
  });

  it('samples each slot at time + its offset, and the offsets are a writable view', () => {
    const batch = batchOn(path);
    const entries = pool.slice(0, 11);
    entries.forEach(({ track }) => batch.add(track));
    for (const time of [-20, 0, 3.5, 40]) {
      batch.offsets.set(entries.map(() => 30 * random() - 15));
      batch.sample(time);
      expect(worstError(batch, entries, time)).toBeLessThanOrEqual(TOLERANCE);
    }
    batch.dispose();
  });

  it('loops each track over its own key span when asked', () => {
    const keys = [key(1, [0, 0, 0]), key(2, [2, 0, 0]), key(4, [2, 6, 0])]; // spans 3 s
    const batch = batchOn(path, { loop: true });
    batch.add({ keys, position: 'linear', orientation: 'slerp' });
    batch.add({ keys: keys.map((k) => ({ ...k, time: 2 * k.time })), position: 'linear', orientation: 'none' }); // spans 6 s
    const at = (time: number) => Array.from(batch.sample(time));
    expect(at(1.5 + 6 * 7)).toEqual(at(1.5));
    expect(at(1.5 - 6 * 3)).toEqual(at(1.5));
    expect(at(1.5).slice(12, 15)).toEqual([1, 0, 0]);
    expect(at(-0.5).slice(12, 15)).toEqual([2, 1.5, 0]); // -0.5 + 3 = 2.5
    expect(at(-0.5).slice(28, 31)).toEqual([2, 2.25, 0]); // -0.5 + 6 = 5.5, 1.5 s into the 4 s from (2, 0, 0) to (2, 6, 0)
    batch.setOptions({ loop: false });
    expect(batch.loop).toBe(false);
    expect(at(-0.5).slice(12, 15)).toEqual([0, 0, 0]);
    batch.dispose();
  });

  it('loops tracks of every combination in agreement with the reference at the wrapped time', () => {
    const batch = batchOn(path, { loop: true });
    pool.forEach(({ track }) => batch.add(track, 40 * random() - 20));
    const expected = new Float64Array(16);
    let worst = 0;
    for (let frame = 0; frame < 200; frame++) {
      const time = frame * 0.37;
      const matrices = batch.sample(time);
      pool.forEach(({ track, scale }, slot) => {
        const [start, end] = [track.keys[0].time, track.keys[track.keys.length - 1].time];
        const t = time + batch.offsets[slot];
        const wrapped = end > start ? t - Math.floor((t - start) * (1 / (end - start))) * (end - start) : t; // as batch_sweep.h
        new ReferenceTrack(track).sample(wrapped, expected);
        worst = Math.max(worst, relativeError(matrices, 16 * slot, expected, scale));
      });
    }
    expect(worst).toBeLessThanOrEqual(TOLERANCE);
    batch.dispose();
  });

  it('replaces a track (also across kernels), removes slots densely, and keeps offsets with their tracks', () => {
    const batch = batchOn(path);
    const entries = pool.slice(0, 9).map((e) => ({ ...e }));
    entries.forEach(({ track }, i) => batch.add(track, i / 3));
    const check = () => {
      batch.sample(0.8);
      expect(batch.size).toBe(entries.length);
      expect(worstError(batch, entries, 0.8)).toBeLessThanOrEqual(TOLERANCE);
    };
    check();
    for (const [slot, from] of [[2, 20], [4, 33], [8, 0], [0, 47]]) {
      batch.replace(slot, pool[from].track);
      entries[slot] = pool[from];
      check();
    }
    const offsets = Array.from(batch.offsets);
    expect(batch.remove(3)).toBe(8); // slot 8 moved into 3
    entries[3] = entries.pop()!;
    offsets[3] = offsets.pop()!;
    expect(Array.from(batch.offsets)).toEqual(offsets);
    expect(batch.remove(7)).toBe(-1); // the last: nothing moves
    entries.pop();
    check();
    while (batch.size > 0) {
      batch.remove(0);
      entries[0] = entries[entries.length - 1];
      entries.pop();
      check();
    }
    entries.push(pool[5]);
    batch.add(pool[5].track);
    check();
    batch.dispose();
  });

  it('refuses bad tracks with a TrackError naming the key, and leaves the batch as it was', () => {
    const batch = batchOn(path);
    batch.add(pool[0].track);
    const before = Float32Array.from(batch.sample(0));
    const bad: Track = { keys: [key(0, [0, 0, 0]), key(0, [1, 1, 1])], position: 'linear', orientation: 'slerp' };
    const refusal = (call: () => unknown) => {
      try {
        call();
      } catch (error) {
        return error;
      }
      throw new Error('expected a refusal');
    };
    expect(refusal(() => batch.add(bad))).toMatchObject({ name: 'TrackError', code: TrackErrorCode.TimesNotIncreasing, key: 1 });
    expect(refusal(() => batch.replace(0, { ...bad, position: 'spline' as Track['position'] }))).toMatchObject({ code: TrackErrorCode.UnknownPositionMethod });
    expect(refusal(() => batch.replace(0, { keys: [], position: 'linear', orientation: 'none' }))).toBeInstanceOf(TrackError);
    expect(batch.size).toBe(1);
    expect(batch.sample(0)).toEqual(before);
    batch.dispose();
  });

  it('refuses bad slots, counts and times with typed errors; a non-finite offset spoils only its slot', () => {
    const batch = batchOn(path);
    pool.slice(0, 6).forEach(({ track }) => batch.add(track));
    for (const slot of [-1, 6, 1.5, NaN]) {
      expect(() => batch.remove(slot)).toThrow(BatchError);
      expect(() => batch.replace(slot, pool[0].track)).toThrow(expect.objectContaining({ code: BatchErrorCode.NoSuchSlot }));
      expect(() => batch.sampleCurve(slot, 0, 1, 4, new Float32Array(12))).toThrow(BatchError);
    }
    expect(() => batch.sampleCurve(0, 0, 1, -1, new Float32Array(12))).toThrow(expect.objectContaining({ code: BatchErrorCode.BadCount }));
    expect(() => batch.reserve(-5)).toThrow(expect.objectContaining({ code: BatchErrorCode.BadCount }));
    expect(() => batch.sample(NaN)).toThrow(expect.objectContaining({ code: TrackErrorCode.NonFiniteSampleTime }));
    batch.sample(0.5);
    const good = Float32Array.from(batch.matrices);
    batch.offsets[2] = Infinity;
    expect(() => batch.sample(0.5)).toThrow(expect.objectContaining({ code: TrackErrorCode.NonFiniteSampleTime }));
    const after = batch.matrices;
    for (let k = 0; k < after.length; k++) if (k < 32 || k >= 48) expect(after[k]).toBe(good[k]);
    expect(after.subarray(32, 48).every(Number.isFinite)).toBe(true);
    batch.dispose();
    expect(() => batch.sample(0)).toThrow(expect.objectContaining({ code: BatchErrorCode.NoBatch }));
    batch.dispose(); // twice is harmless
  });
});

it('the scalar build has no SIMD path: asking for it is a BatchError, and its default is scalar', async () => {
  const scalar = paths[0].core;
  expect(createBatch(scalar).simd).toBe(false);
  expect(() => createBatch(scalar, { simd: true })).toThrow(expect.objectContaining({ code: BatchErrorCode.SimdUnavailable }));
  expect(createBatch(paths[1].core).simd).toBe(true);
});
