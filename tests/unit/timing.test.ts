// Timing (README, "Timing"): constant speed along the path and the eases, in the TS reference, both core builds
// and the batch; the properties the semantics promise; the degenerate tracks; the refusal of an unknown code.
import { describe, expect, it } from 'vitest';
import { ReferenceTrack } from '../../web/core/reference';
import { EASES, EASE_SCOPES, TIMING_MODES, TrackError, TrackErrorCode, isKeysTiming, type Key, type Timing, type Track } from '../../web/core/index';
import { easeAt } from '../../web/core/TimeWarp';
import { COMBINATIONS, pick, randomKeys, sampleTimes, trackOf } from '../support/adversarialTracks';
import { batchPaths, relativeError, worstBatchError } from '../support/batchPaths';
import { TOLERANCE, loadBothCores } from '../support/core';
import { mulberry32 } from './random';

const cores = await loadBothCores();
const paths = await batchPaths();

/** Every timing that warps (the keys' own timing with no ease is no warp). */
const TIMINGS: Timing[] = TIMING_MODES.flatMap((mode) => EASES.flatMap((ease) => EASE_SCOPES.map((easeScope) => ({ mode, ease, easeScope }))))
  .filter((timing) => !isKeysTiming(timing));

const q = [0, 0, 0, 1] as [number, number, number, number];
const key = (time: number, x: number, y: number, z = 0): Key => ({ time, position: [x, y, z], rotation: q });
/** A path with sharp bends: the keys' own timing slows down in them. */
const BENDS: Key[] = [key(0, 0, 0), key(1, 4, 0), key(2, 4, 4), key(3, 0, 4), key(4, 0, 8, 1)];

function randomTimedTracks(seed: number, count: number) {
  const random = mulberry32(seed);
  return Array.from({ length: count }, () => {
    const { keys, scale } = randomKeys(random);
    const track = { ...trackOf(keys, pick(random, COMBINATIONS)), timing: pick(random, TIMINGS) };
    return { track, scale, reference: new ReferenceTrack(track), times: sampleTimes(random, keys) };
  });
}

/** |p(t + h) − p(t − h)| / 2h from the reference's poses. */
function speedByDifference(reference: ReferenceTrack, t: number, h: number): number {
  const a = reference.sample(t - h, new Float64Array(16));
  const b = reference.sample(t + h, new Float64Array(16));
  return Math.hypot(b[12] - a[12], b[13] - a[13], b[14] - a[14]) / (2 * h);
}

describe('timing: the core against the TS reference', () => {
  const tracks = randomTimedTracks(0x7141, 150);

  it.each(cores.map((core) => [core.variant, core] as const))('%s build: poses and motion agree on random tracks of every timing', (_, core) => {
    const expected = new Float64Array(16);
    const actual = new Float64Array(16);
    const motion = new Float64Array(9);
    const v = new Float64Array(3);
    let worstPose = 0;
    let worstVelocity = 0;
    for (const { track, scale, reference, times } of tracks) {
      const compiled = core.compile(track);
      for (const t of times) {
        reference.sample(t, expected);
        compiled.sample(t, actual);
        worstPose = Math.max(worstPose, relativeError(actual, 0, expected, scale));
        compiled.sampleMotion(t, 'right', motion);
        reference.positionDerivativeAt(v, t, 1, 'right');
        const size = Math.max(1, Math.hypot(v[0], v[1], v[2]));
        worstVelocity = Math.max(worstVelocity, Math.hypot(motion[0] - v[0], motion[1] - v[1], motion[2] - v[2]) / size);
      }
      compiled.dispose();
    }
    console.log(`${core.variant}: timed poses within ${worstPose.toExponential(2)}, velocities ${worstVelocity.toExponential(2)}`);
    expect(worstPose).toBeLessThanOrEqual(TOLERANCE);
    expect(worstVelocity).toBeLessThanOrEqual(1e-6);
  });

  it.each(paths.map((path) => [path.name, path] as const))('the batch on the %s agrees too', (_, path) => {
    expect(worstBatchError(path, tracks, 12)).toBeLessThanOrEqual(TOLERANCE);
  });
});

describe('timing: what the semantics promise', () => {
  it.each(['linear', 'hermite', 'bezier', 'bspline', 'bspline-interpolating'] as const)('constant speed keeps %s at one speed (1e-4), by differences of poses and in the motion', (position) => {
    const track: Track = { keys: BENDS, position, orientation: 'slerp', timing: { mode: 'constant-speed', ease: 'none', easeScope: 'whole' } };
    const reference = new ReferenceTrack(track);
    const compiled = cores[0].compile(track);
    const mean = reference.warp!.total / 4;
    const motion = new Float64Array(9);
    let worst = 0;
    for (let k = 1; k < 400; k++) {
      const t = (4 * k) / 400;
      worst = Math.max(worst, Math.abs(speedByDifference(reference, t, 1e-5) / mean - 1));
      compiled.sampleMotion(t, 'right', motion);
      worst = Math.max(worst, Math.abs(Math.hypot(motion[0], motion[1], motion[2]) / mean - 1));
    }
    compiled.dispose();
    expect(worst).toBeLessThan(1e-4);
  });

  it('the keys\' own timing slows down in the bends (the speed varies by more than half)', () => {
    const reference = new ReferenceTrack({ keys: BENDS, position: 'hermite', orientation: 'slerp' });
    const speeds = Array.from({ length: 399 }, (_, k) => speedByDifference(reference, (4 * (k + 1)) / 400, 1e-5));
    expect(Math.max(...speeds) / Math.min(...speeds)).toBeGreaterThan(1.5);
  });

  it('the time mapping is monotone and keeps the end times, for every timing', () => {
    for (const timing of TIMINGS) {
      for (const position of ['linear', 'hermite', 'bspline'] as const) {
        const reference = new ReferenceTrack({ keys: BENDS, position, orientation: 'slerp', timing });
        expect(reference.curveTime(0)).toBe(0);
        expect(reference.curveTime(4)).toBe(4);
        let previous = -Infinity;
        for (let k = 0; k <= 200; k++) {
          const t = reference.curveTime((4 * k) / 200);
          expect(t).toBeGreaterThanOrEqual(previous - 1e-12);
          previous = t;
        }
      }
    }
  });

  it('every ease runs from 0 to 1, symmetric about the middle: E(1 − x) = 1 − E(x), and its speed E\'(1 − x) = E\'(x)', () => {
    for (const ease of EASES) {
      expect(easeAt(ease, 0)[0]).toBe(0);
      expect(easeAt(ease, 1)[0]).toBeCloseTo(1, 15);
      for (let k = 0; k <= 100; k++) {
        const x = k / 100;
        expect(easeAt(ease, 1 - x)[0]).toBeCloseTo(1 - easeAt(ease, x)[0], 14);
        expect(easeAt(ease, 1 - x)[1]).toBeCloseTo(easeAt(ease, x)[1], 12);
      }
    }
    expect(easeAt('sine', 0)[1]).toBe(0); // eases start and end at rest
    expect(easeAt('constant-acceleration', 1)[1]).toBe(0);
  });

  it('per segment, the ease stops at every key; the keys are passed at their own times with the keys\' timing', () => {
    const track: Track = { keys: BENDS, position: 'hermite', orientation: 'slerp', timing: { mode: 'keys', ease: 'sine', easeScope: 'segment' } };
    const reference = new ReferenceTrack(track);
    const v = new Float64Array(3);
    for (const k of [1, 2, 3]) {
      expect(reference.curveTime(k)).toBeCloseTo(k, 12);
      expect(Math.hypot(...reference.positionDerivativeAt(v, k, 1, 'right'))).toBeLessThan(1e-9);
    }
  });

  it('under constant speed the keys are passed at times proportional to the arc length (the timeline\'s marks)', () => {
    const reference = new ReferenceTrack({ keys: BENDS, position: 'linear', orientation: 'none', timing: { mode: 'constant-speed', ease: 'none', easeScope: 'whole' } });
    const passing = reference.warp!.keyPassingTimes();
    const lengths = [4, 4, 4, Math.hypot(4, 1)];
    const total = lengths.reduce((a, b) => a + b);
    let covered = 0;
    passing.forEach((t, i) => {
      expect(t).toBeCloseTo((4 * covered) / total, 9);
      expect(reference.curveTime(t)).toBeCloseTo(i, 9);
      covered += lengths[i] ?? 0;
    });
  });
});

describe('timing: when each key is passed (the timeline\'s marks)', () => {
  it('the core\'s object is at each key at the reference\'s passing time, under every timing', () => {
    for (const timing of TIMINGS) {
      const track: Track = { keys: BENDS, position: 'hermite', orientation: 'slerp', timing };
      const passing = new ReferenceTrack(track).warp!.keyPassingTimes();
      for (const core of cores) {
        const compiled = core.compile(track);
        const pose = new Float64Array(16);
        passing.forEach((t, i) => {
          compiled.sample(t, pose);
          expect(Math.hypot(pose[12] - BENDS[i].position[0], pose[13] - BENDS[i].position[1], pose[14] - BENDS[i].position[2])).toBeLessThan(1e-6);
        });
        compiled.dispose();
      }
    }
  });
});

describe('timing: degenerate tracks stay finite', () => {
  const still = [key(0, 1, 1), key(1, 1, 1), key(2, 1, 1)];
  const pause = [key(0, 0, 0), key(1, 2, 0), key(2, 2, 0), key(3, 2, 2)];
  const cases: [string, Key[]][] = [['a zero-length path', still], ['a zero-length segment', pause], ['one key', [key(5, 1, 2)]]];

  it.each(cases)('%s: finite poses and motion under every timing, in both builds', (_, keys) => {
    for (const timing of TIMINGS) {
      for (const position of ['linear', 'hermite', 'bezier', 'bspline'] as const) {
        const track: Track = { keys, position, orientation: 'slerp', timing };
        const reference = new ReferenceTrack(track);
        for (const core of cores) {
          const compiled = core.compile(track);
          const pose = new Float64Array(16);
          const motion = new Float64Array(9);
          const expected = new Float64Array(16);
          for (let k = -2; k <= 34; k++) {
            const t = keys[0].time + k / 10;
            compiled.sample(t, pose);
            compiled.sampleMotion(t, 'left', motion);
            expect([...pose, ...motion].every(Number.isFinite)).toBe(true);
            expect(relativeError(pose, 0, reference.sample(t, expected), 3)).toBeLessThanOrEqual(TOLERANCE);
          }
          compiled.dispose();
        }
      }
    }
  });

  it('a zero-length segment is passed in no time under constant speed (the pause is skipped)', () => {
    const reference = new ReferenceTrack({ keys: pause, position: 'linear', orientation: 'none', timing: { mode: 'constant-speed', ease: 'none', easeScope: 'whole' } });
    const passing = reference.warp!.keyPassingTimes();
    expect(passing[1]).toBeCloseTo(passing[2], 12);
    expect(passing[1]).toBeCloseTo(1.5, 12);
  });
});

describe('timing: an unknown code is refused', () => {
  const bad: [keyof Timing, TrackErrorCode][] = [['mode', TrackErrorCode.UnknownTiming], ['ease', TrackErrorCode.UnknownEase], ['easeScope', TrackErrorCode.UnknownEaseScope]];
  it.each(bad)('an unknown %s: the reference and both builds give the same typed refusal', (field, code) => {
    const timing = { mode: 'keys', ease: 'none', easeScope: 'whole', [field]: 'warp-speed' } as unknown as Timing;
    const track: Track = { keys: BENDS, position: 'hermite', orientation: 'slerp', timing };
    const refusals = [() => new ReferenceTrack(track), ...cores.map((core) => () => core.compile(track))].map((make) => {
      try {
        make();
        return null;
      } catch (error) {
        return error as TrackError;
      }
    });
    for (const refusal of refusals) {
      expect(refusal).toBeInstanceOf(TrackError);
      expect(refusal!.code).toBe(code);
      expect(refusal!.message).toBe(refusals[0]!.message);
    }
  });
});
