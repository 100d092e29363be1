// Every refusal of a track or a query is a TrackError that names the reason and the key.
import { describe, expect, it } from 'vitest';
import { TrackError, TrackErrorCode } from '../../web/core/TrackError';
import type { Track } from '../../web/core/types';
import { allSamplers } from '../support/allSamplers';

const samplers = await allSamplers();
const key = (time: number, extra: object = {}) => ({ time, position: [0, 0, 0], rotation: [0, 0, 0, 1], ...extra });
const track = (keys: unknown[], extra: object = {}) => ({ keys, position: 'hermite', orientation: 'slerp', ...extra }) as unknown as Track;

const CASES: [string, Track, TrackErrorCode, number, RegExp][] = [
  ['no keys', track([]), TrackErrorCode.NoKeys, -1, /no keys/],
  ['keys not an array', track('abc' as unknown as unknown[]), TrackErrorCode.NoKeys, -1, /no keys/],
  ['NaN time', track([key(0), key(NaN)]), TrackErrorCode.NonFiniteTime, 1, /key 1: time is not a finite number/],
  ['infinite time', track([key(Infinity)]), TrackErrorCode.NonFiniteTime, 0, /key 0: time/],
  ['string time', track([key(0), key(1), key('2' as unknown as number)]), TrackErrorCode.NonFiniteTime, 2, /key 2: time/],
  ['NaN position', track([key(0, { position: [0, NaN, 0] })]), TrackErrorCode.NonFinitePosition, 0, /key 0: position/],
  ['short position', track([key(0), key(1, { position: [1, 2] })]), TrackErrorCode.NonFinitePosition, 1, /key 1: position is not three finite numbers/],
  ['missing position', track([{ time: 0, rotation: [0, 0, 0, 1] }]), TrackErrorCode.NonFinitePosition, 0, /position/],
  ['NaN rotation', track([key(0, { rotation: [0, 0, NaN, 1] })]), TrackErrorCode.NonFiniteRotation, 0, /key 0: rotation is not four finite numbers/],
  ['three-number rotation', track([key(0, { rotation: [0, 0, 1] })]), TrackErrorCode.NonFiniteRotation, 0, /rotation/],
  ['zero rotation', track([key(0), key(1, { rotation: [0, 0, 0, 0] })]), TrackErrorCode.ZeroRotation, 1, /key 1: rotation quaternion has zero length/],
  ['duplicate times', track([key(0), key(1), key(1)]), TrackErrorCode.TimesNotIncreasing, 2, /key 2: time must be greater than key 1's/],
  ['decreasing times', track([key(0), key(-1)]), TrackErrorCode.TimesNotIncreasing, 1, /key 1: time must be greater/],
  ['keys 1e-310 s apart', track([key(0), key(1e-310), key(1)]), TrackErrorCode.KeysTooClose, 1, /key 1: time must be at least 0.000001 s after key 0's/],
  ['keys 1e-300 s apart, forward-axis', track([key(0), key(1e-300), key(1)], { tangents: 'forward-axis' }), TrackErrorCode.KeysTooClose, 1, /key 1: time must be at least/],
  ['keys 0.9e-6 s apart', track([key(0), key(1), key(1.0000009)]), TrackErrorCode.KeysTooClose, 2, /key 2: time must be at least 0.000001 s after key 1's/],
  ['a time beyond 1e6 s', track([key(0), key(1e6 + 1e-3)]), TrackErrorCode.TimeOutOfRange, 1, /key 1: time is outside -1000000 … 1000000 s/],
  ['a coordinate beyond 1e6', track([key(0, { position: [0, 0, 1e7] })]), TrackErrorCode.PositionOutOfRange, 0, /key 0: position has a coordinate outside -1000000 … 1000000/],
  ['unknown position method', track([key(0)], { position: 'cubic' }), TrackErrorCode.UnknownPositionMethod, -1, /unknown position method/],
  ['unknown orientation method', track([key(0)], { orientation: 'nlerp' }), TrackErrorCode.UnknownOrientationMethod, -1, /unknown orientation method/],
  ['unknown tangent mode', track([key(0)], { tangents: 'auto' }), TrackErrorCode.UnknownTangentMode, -1, /unknown Hermite tangent mode/],
  ['unknown Euler order', track([key(0)], { eulerOrder: 'XXY' }), TrackErrorCode.UnknownEulerOrder, -1, /unknown Euler order/],
];

describe.each(samplers)('$name refuses bad input', (sampler) => {
  it.each(CASES)('%s', (_name, bad, code, keyIndex, message) => {
    let error: unknown;
    try {
      sampler.prepare(bad);
    } catch (e) {
      error = e;
    }
    expect(error).toBeInstanceOf(TrackError);
    expect((error as TrackError).code).toBe(code);
    expect((error as TrackError).key).toBe(keyIndex);
    expect((error as TrackError).message).toMatch(message);
  });

  it.each([NaN, Infinity, -Infinity])('refuses to sample at time %s', (time) => {
    const f = sampler.prepare(track([key(0), key(1)]));
    expect(() => f(time, new Float64Array(16))).toThrow(expect.objectContaining({ code: TrackErrorCode.NonFiniteSampleTime }));
  });

  it('turns a quaternion of subnormal components like its unit one (no overflow in normalizing it)', () => {
    for (const [tiny, unit] of [[[5e-324, 0, 0, 0], [1, 0, 0, 0]], [[0, -1e-310, 0, 1e-310], [0, -Math.SQRT1_2, 0, Math.SQRT1_2]]]) {
      const pose = sampler.prepare(track([key(0, { rotation: tiny }), key(1)]))(0, new Float64Array(16));
      const expected = sampler.prepare(track([key(0, { rotation: unit }), key(1)]))(0, new Float64Array(16));
      expect(Array.from(pose)).toEqual(Array.from(expected).map((v) => expect.closeTo(v, 12)));
    }
  });

  it('keeps working after a refusal', () => {
    expect(() => sampler.prepare(track([key(1), key(0)]))).toThrow(TrackError);
    const pose = sampler.prepare(track([key(0), key(2, { position: [2, 4, 6] })]))(1, new Float64Array(16));
    expect([pose[12], pose[13], pose[14]]).toEqual([1, 2, 3].map((v) => expect.closeTo(v, 12)));
  });
});
