// Trajectories through the batch path: count points of one track at even times, lanes = points.
import { describe, expect, it } from 'vitest';
import { vec3 } from 'gl-matrix';
import { ReferenceTrack } from '../../web/core/reference';
import { COMBINATIONS, randomKeys, trackOf } from '../support/adversarialTracks';
import { batchOn, batchPaths } from '../support/batchPaths';
import { TOLERANCE } from '../support/core';
import { mulberry32 } from './random';

const paths = await batchPaths();
const random = mulberry32(0xc0e);
const pool = COMBINATIONS.filter((c) => c.orientation === 'slerp').map((c) => {
  const { keys, scale } = randomKeys(random);
  return { track: trackOf(keys, c), scale };
});

/** The curve's times, as the core's sampleCurve computes them. */
const curveTime = (t0: number, t1: number, count: number, k: number) => (k === 0 ? t0 : k === count - 1 ? t1 : t0 + (t1 - t0) * (k / (count - 1)));

describe.each(paths)('batch trajectories on the $name', (path) => {
  it('are the translations of the batch\'s own poses, and agree with the TS reference', () => {
    const batch = batchOn(path);
    pool.forEach(({ track }) => batch.add(track));
    const probe = batchOn(path);
    const p = new Float64Array(3);
    for (const [slot, { track, scale }] of pool.entries()) {
      const reference = new ReferenceTrack(track);
      const first = batch.startTime(slot), last = batch.endTime(slot);
      expect([first, last]).toEqual([track.keys[0].time, track.keys[track.keys.length - 1].time]);
      for (const [t0, t1, count] of [[first - 1, last + 1, 101], [last, first, 7], [first, first, 3], [first + 0.1, last, 1]]) {
        const curve = batch.sampleCurve(slot, t0, t1, count, new Float32Array(3 * count));
        probe.add(track);
        while (probe.size < count) probe.add(track);
        for (let k = 0; k < count; k++) probe.offsets[k] = curveTime(t0, t1, count, k);
        const poses = probe.sample(0);
        for (let k = 0; k < count; k++) {
          expect(Array.from(curve.subarray(3 * k, 3 * k + 3))).toEqual(Array.from(poses.subarray(16 * k + 12, 16 * k + 15)));
          reference.positionAt(p, curveTime(t0, t1, count, k));
          const size = Math.max(scale, ...Array.from(p, (c) => Math.abs(c) + 1));
          expect(vec3.distance(p, curve.subarray(3 * k, 3 * k + 3) as unknown as vec3) / size).toBeLessThanOrEqual(2 * TOLERANCE);
        }
        while (probe.size > 0) probe.remove(0);
      }
    }
    expect(batch.sampleCurve(0, 0, 1, 0, new Float32Array(0))).toHaveLength(0);
    const doubles = batch.sampleCurve(1, 0, 1, 5, new Float64Array(15));
    expect(Array.from(doubles)).toEqual(Array.from(batch.sampleCurve(1, 0, 1, 5, new Float32Array(15))));
    expect(() => batch.sampleCurve(0, 0, 1, 5, new Float32Array(14))).toThrow(RangeError);
    batch.dispose();
    probe.dispose();
  });
});
