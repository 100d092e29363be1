// No accepted document gives a non-finite pose: fast-check over the validator's accepted space — keys at the
// smallest gap, tiny and huge coordinates, times up to the limit, subnormal and huge quaternion components —
// for every method pair and tangent mode, sampled in the reference, both WASM builds (pose, curve, motion) and
// every batch path; plus the worst case of the limits' arithmetic (wasm/README.md, "Limits").
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { mat4, vec3 } from 'gl-matrix';
import { ReferenceTrack } from '../../web/core/ReferenceTrack';
import { LARGEST_COORDINATE, LARGEST_KEY_TIME, SMALLEST_KEY_GAP } from '../../web/core/trackLimits';
import type { Key, Quat, Track, Vec3 } from '../../web/core/types';
import { parseDocument } from '../../web/state/persistence/documentSchema';
import { CURRENT_VERSION } from '../../web/state/persistence/savedDocument';
import { COMBINATIONS, trackOf, type Combination } from '../support/adversarialTracks';
import { batchOn, batchPaths } from '../support/batchPaths';

const paths = await batchPaths();
const cores = [paths[0].core, paths[1].core];
const RUNS_PER_COMBINATION = 40;
const CURVE_POINTS = 33;
const T = LARGEST_KEY_TIME;
const P = LARGEST_COORDINATE;

const magnitude = (max: number) => fc.oneof(
  fc.constantFrom(0, 5e-324, 1e-310, 1e-3, -1e-3, 1, max, -max),
  fc.double({ min: -max, max, noNaN: true }),
);
/** Mostly gaps the validator takes; now and then a closer one, which it must refuse (the bug: 1e-310 s passed). */
const gapArb = fc.oneof(
  { arbitrary: fc.constantFrom(SMALLEST_KEY_GAP, SMALLEST_KEY_GAP * (1 + 1e-9), 2e-6, 1e-3, 1, 2 * T), weight: 3 },
  { arbitrary: fc.double({ min: SMALLEST_KEY_GAP, max: 2 * T, noNaN: true }), weight: 3 },
  { arbitrary: fc.constantFrom(5e-324, 1e-310, 1e-300, 1e-9, 0.999 * SMALLEST_KEY_GAP), weight: 1 },
);
const keyPartArb = fc.record({
  gap: gapArb,
  position: fc.tuple(magnitude(P), magnitude(P), magnitude(P)),
  rotation: fc.tuple(magnitude(P), magnitude(P), magnitude(P), magnitude(P)).filter((q) => q.some((c) => c !== 0)),
});

/** Keys from `start` on, each `gap` after the previous, as long as they stay within the time limit. */
const keysArb: fc.Arbitrary<Key[]> = fc.tuple(magnitude(T), fc.array(keyPartArb, { minLength: 1, maxLength: 7 })).map(([start, parts]) => {
  const keys: Key[] = [];
  let time = start;
  for (const { gap, position, rotation } of parts) {
    if (Math.abs(time) > T) break;
    keys.push({ time, position: position as Vec3, rotation: rotation as Quat });
    time += gap;
  }
  return keys;
});

/** Each key, inside every segment (a hair after and before its keys, halfway), outside the keys and at the time limits. */
function sampleTimes(keys: readonly Key[]): number[] {
  const times = [-T, T, keys[0].time - 1, keys[keys.length - 1].time + 1];
  keys.forEach((k, i) => {
    times.push(k.time);
    const next = keys[i + 1];
    if (!next) return;
    const d = next.time - k.time;
    times.push(k.time + 1e-9 * d, k.time + d / 3, k.time + d / 2, next.time - 1e-9 * d);
  });
  return times;
}

const nonFinite = (values: ArrayLike<number>): number[] => Array.from(values).filter((x) => !Number.isFinite(x));

/** Every number the reference gives for `track` at `times`: poses, velocity and acceleration on both sides, angular velocity. */
function referenceNumbers(track: Track, times: readonly number[]): number[] {
  const reference = new ReferenceTrack(track);
  const pose = mat4.create();
  const v = vec3.create();
  const out: number[] = [];
  for (const t of times) {
    out.push(...reference.sample(t, pose));
    for (const side of ['left', 'right'] as const) {
      out.push(...reference.positionDerivativeAt(v, t, 1, side), ...reference.positionDerivativeAt(v, t, 2, side), ...reference.angularVelocityAt(v, t, side));
    }
  }
  return out;
}

/** Every number both WASM builds give for `track`: poses, the curve, the motion on both sides. */
function coreNumbers(track: Track, times: readonly number[]): number[] {
  const out: number[] = [];
  const pose = new Float64Array(16);
  const motion = new Float64Array(9);
  for (const core of cores) {
    const compiled = core.compile(track);
    for (const t of times) {
      out.push(...compiled.sample(t, pose));
      for (const side of ['left', 'right'] as const) out.push(...compiled.sampleMotion(t, side, motion));
    }
    out.push(...compiled.sampleCurve(compiled.startTime, compiled.endTime, CURVE_POINTS, new Float64Array(3 * CURVE_POINTS)));
    compiled.dispose();
  }
  return out;
}

/** Every float every batch path gives for `track`: matrices held and looping, and the curve. */
function batchNumbers(track: Track, times: readonly number[]): number[] {
  const out: number[] = [];
  for (const path of paths) {
    const batch = batchOn(path);
    batch.add(track);
    for (const loop of [false, true]) {
      batch.setOptions({ loop });
      for (const t of times) out.push(...batch.sample(t));
    }
    out.push(...batch.sampleCurve(0, batch.startTime(0), batch.endTime(0), CURVE_POINTS, new Float32Array(3 * CURVE_POINTS)));
    batch.dispose();
  }
  return out;
}

/** Asserts that every sampler gives only finite numbers for `track`. */
function expectFinite(track: Track): void {
  const times = sampleTimes(track.keys);
  expect(nonFinite(referenceNumbers(track, times)), 'reference').toEqual([]);
  expect(nonFinite(coreNumbers(track, times)), 'WASM cores').toEqual([]);
  expect(nonFinite(batchNumbers(track, times)), 'batch paths').toEqual([]);
}

const name = (c: Combination) => `${c.position}${c.tangents ? ` (${c.tangents})` : ''} + ${c.orientation}${c.orientation === 'euler' ? ` ${c.eulerOrder}` : ''}`;

describe.each(COMBINATIONS.map((c) => [name(c), c] as const))('%s', (_name, combination) => {
  it('gives finite poses and motion for every document the validator accepts', () => {
    fc.assert(fc.property(keysArb, (keys) => {
      const result = parseDocument(JSON.parse(JSON.stringify({ v: CURRENT_VERSION, track: trackOf(keys, combination) })));
      const closest = Math.min(...keys.slice(1).map((k, i) => k.time - keys[i].time));
      if (!result.ok) {
        expect(['keysTooClose', 'timesNotIncreasing']).toContain(result.error.reason); // a gap below rounding merges the two times
        expect(closest).toBeLessThan(SMALLEST_KEY_GAP);
        return;
      }
      expectFinite(result.document.track); // what the app samples: rotations normalized
      expectFinite(trackOf(keys, combination)); // what the core takes as it is
    }), { numRuns: RUNS_PER_COMBINATION });
  });

  it('gives finite poses and motion at the worst of the limits', () => {
    // A segment as long as the time line, then one of the smallest gap, then another, between opposite corners:
    // forward-axis tangents carry the short segment's speed (|Δp| / gap ≈ 3.5e12) over the long one (× 2e6).
    const corner = (sign: number): Vec3 => [sign * P, sign * P, -sign * P];
    const facing: Quat[] = [[0, 0, 0, 1], [0, 1, 0, 0], [0.3, -0.5, 0.1, 0.8]];
    for (const rotation of facing) {
      const keys: Key[] = [
        { time: -T, position: corner(1), rotation },
        { time: T - 2 * SMALLEST_KEY_GAP, position: corner(-1), rotation },
        { time: T - SMALLEST_KEY_GAP, position: corner(1), rotation },
        { time: T, position: corner(-1), rotation },
      ];
      const tiny = keys.map((k, i) => ({ ...k, time: i * SMALLEST_KEY_GAP, position: k.position.map((x) => x * 1e-9) as Vec3 }));
      for (const track of [trackOf(keys, combination), trackOf(tiny, combination)]) {
        expect(parseDocument({ v: CURRENT_VERSION, track }).ok).toBe(true);
        expectFinite(track);
      }
    }
  });
});
