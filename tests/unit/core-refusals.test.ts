// Every refusal of the WASM core (codes 1-11, 13-15) is a TrackError with the right code, key and message,
// including for documents that are not Tracks at all (wrong types, wrong lengths, strings); the batch refuses
// the same tracks the same way.
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { TrackError, TrackErrorCode, WASM_FILES, type Track } from '../../web/core/index';
import { instantiateCore, SAMPLE_NULL_OUTPUT } from '../../web/core/wasmLoader';
import { createBatch } from '../../web/core/batches';
import { CORE_VARIANTS, loadBothCores } from '../support/core';

const cores = await loadBothCores();

const key = (time: unknown, extra: object = {}) => ({ time, position: [0, 0, 0], rotation: [0, 0, 0, 1], ...extra });
const doc = (keys: unknown, extra: object = {}) => ({ keys, position: 'hermite', orientation: 'euler', ...extra }) as unknown as Track;
const twoKeys = [key(0), key(1, { position: [1, 1, 1] })];

const QUOTED_FIELD: Partial<Record<TrackErrorCode, string>> = {
  [TrackErrorCode.UnknownPositionMethod]: 'position',
  [TrackErrorCode.UnknownOrientationMethod]: 'orientation',
  [TrackErrorCode.UnknownTangentMode]: 'tangents',
  [TrackErrorCode.UnknownEulerOrder]: 'eulerOrder',
};

/** [what, document, code, key]. */
const REFUSED: [string, unknown, TrackErrorCode, number][] = [
  ['no keys', doc([]), TrackErrorCode.NoKeys, -1],
  ['keys missing', { position: 'linear', orientation: 'none' }, TrackErrorCode.NoKeys, -1],
  ['keys a string', doc('abc'), TrackErrorCode.NoKeys, -1],
  ['keys an object', doc({ 0: key(0), length: 1 }), TrackErrorCode.NoKeys, -1],
  ['NaN time', doc([key(0), key(NaN)]), TrackErrorCode.NonFiniteTime, 1],
  ['infinite time', doc([key(-Infinity)]), TrackErrorCode.NonFiniteTime, 0],
  ['string time', doc([key(0), key(1), key('2')]), TrackErrorCode.NonFiniteTime, 2],
  ['null key', doc([key(0), null]), TrackErrorCode.NonFiniteTime, 1],
  ['number key', doc([7]), TrackErrorCode.NonFiniteTime, 0],
  ['NaN position', doc([key(0, { position: [0, NaN, 0] })]), TrackErrorCode.NonFinitePosition, 0],
  ['position of length 2', doc([key(0), key(1, { position: [1, 2] })]), TrackErrorCode.NonFinitePosition, 1],
  ['position of length 4', doc([key(0, { position: [1, 2, 3, 4] })]), TrackErrorCode.NonFinitePosition, 0],
  ['string in position', doc([key(0, { position: [1, '2', 3] })]), TrackErrorCode.NonFinitePosition, 0],
  ['position a string', doc([key(0, { position: '1,2,3' })]), TrackErrorCode.NonFinitePosition, 0],
  ['position missing', doc([{ time: 0, rotation: [0, 0, 0, 1] }]), TrackErrorCode.NonFinitePosition, 0],
  ['position a typed array', doc([key(0, { position: new Float64Array(3) })]), TrackErrorCode.NonFinitePosition, 0],
  ['infinite rotation', doc([key(0), key(1, { rotation: [0, Infinity, 0, 1] })]), TrackErrorCode.NonFiniteRotation, 1],
  ['rotation of length 3', doc([key(0, { rotation: [0, 0, 1] })]), TrackErrorCode.NonFiniteRotation, 0],
  ['null in rotation', doc([key(0, { rotation: [0, 0, null, 1] })]), TrackErrorCode.NonFiniteRotation, 0],
  ['zero rotation', doc([key(0), key(1, { rotation: [0, 0, 0, 0] })]), TrackErrorCode.ZeroRotation, 1],
  ['negative zero rotation', doc([key(0, { rotation: [-0, 0, -0, 0] })]), TrackErrorCode.ZeroRotation, 0],
  ['equal times', doc([key(0), key(1), key(1)]), TrackErrorCode.TimesNotIncreasing, 2],
  ['decreasing times', doc([key(0), key(-1)]), TrackErrorCode.TimesNotIncreasing, 1],
  ['keys 1e-310 s apart', doc([key(0), key(1e-310), key(1)]), TrackErrorCode.KeysTooClose, 1],
  ['keys 1e-300 s apart with forward-axis tangents', doc([key(0), key(1e-300), key(1)], { tangents: 'forward-axis' }), TrackErrorCode.KeysTooClose, 1],
  ['keys just under the smallest gap apart', doc([key(0), key(1), key(1 + 0.999e-6)]), TrackErrorCode.KeysTooClose, 2],
  ['keys far apart at huge times, close at small ones', doc([key(-1e6), key(0), key(1e-7)]), TrackErrorCode.KeysTooClose, 2],
  ['a time beyond the limit', doc([key(0), key(1e6 + 1)]), TrackErrorCode.TimeOutOfRange, 1],
  ['a huge negative time', doc([key(-1e300)]), TrackErrorCode.TimeOutOfRange, 0],
  ['a coordinate beyond the limit', doc([key(0, { position: [0, -1.000001e6, 0] })]), TrackErrorCode.PositionOutOfRange, 0],
  ['a huge coordinate', doc([key(0), key(1, { position: [1e300, 0, 0] })]), TrackErrorCode.PositionOutOfRange, 1],
  ['unknown position method', doc(twoKeys, { position: 'cubic' }), TrackErrorCode.UnknownPositionMethod, -1],
  ['position method missing', { keys: twoKeys, orientation: 'none' }, TrackErrorCode.UnknownPositionMethod, -1],
  ['position method a number', doc(twoKeys, { position: 0 }), TrackErrorCode.UnknownPositionMethod, -1],
  ['unknown orientation method', doc(twoKeys, { orientation: 'nlerp' }), TrackErrorCode.UnknownOrientationMethod, -1],
  ['unknown tangent mode', doc(twoKeys, { tangents: 'auto' }), TrackErrorCode.UnknownTangentMode, -1],
  ['null tangent mode', doc(twoKeys, { tangents: null }), TrackErrorCode.UnknownTangentMode, -1],
  ['unknown Euler order', doc(twoKeys, { eulerOrder: 'xyz' }), TrackErrorCode.UnknownEulerOrder, -1],
  ['not an object', 'linear', TrackErrorCode.UnknownPositionMethod, -1],
  ['null', null, TrackErrorCode.UnknownPositionMethod, -1],
  // The order: methods before keys; per key time, position, rotation, then increasing-ness.
  ['methods before keys', doc([], { orientation: 'nlerp' }), TrackErrorCode.UnknownOrientationMethod, -1],
  ['position method before orientation', doc([], { position: 'x', orientation: 'y', tangents: 'z', eulerOrder: 'w' }), TrackErrorCode.UnknownPositionMethod, -1],
  ['tangents before the Euler order', doc([], { tangents: 'z', eulerOrder: 'w' }), TrackErrorCode.UnknownTangentMode, -1],
  ['time before position', doc([key(NaN, { position: [NaN] })]), TrackErrorCode.NonFiniteTime, 0],
  ['position before rotation', doc([key(0, { position: [NaN], rotation: [0, 0, 0, 0] })]), TrackErrorCode.NonFinitePosition, 0],
  ['rotation before order', doc([key(1), key(0, { rotation: [0, 0, 0, 0] })]), TrackErrorCode.ZeroRotation, 1],
  ['an earlier key first', doc([key(0, { rotation: [0, 0, 0, 0] }), key(NaN)]), TrackErrorCode.ZeroRotation, 0],
  ['the time limit before the position', doc([key(2e6, { position: [NaN] })]), TrackErrorCode.TimeOutOfRange, 0],
  ['the coordinate limit before the rotation', doc([key(0, { position: [2e6, 0, 0], rotation: [0, 0, 0, 0] })]), TrackErrorCode.PositionOutOfRange, 0],
  ['the rotation before the gap', doc([key(0), key(1e-9, { rotation: [0, 0, 0, 0] })]), TrackErrorCode.ZeroRotation, 1],
  ['increasing before the gap', doc([key(0), key(0)]), TrackErrorCode.TimesNotIncreasing, 1],
];

/** Keys exactly at the limits: the smallest gap as written in decimal, at the largest times and coordinates. */
const AT_THE_LIMITS: [string, Track][] = [
  ['1 and 1.000001', doc([key(1), key(1.000001), key(1.000002)])],
  ['0, 1e-6, 2e-6', doc([key(0), key(1e-6), key(2e-6)])],
  ['the smallest gap at 1e6 s', doc([key(-1e6), key(999999.999999), key(1e6)], { tangents: 'forward-axis' })],
  ['the largest coordinates', doc([key(0, { position: [1e6, -1e6, 1e6] }), key(1e-6, { position: [-1e6, 1e6, -1e6] })])],
];

describe.each(cores)('the $variant core refuses', (core) => {
  it.each(REFUSED)('%s', (_what, bad, code, keyIndex) => {
    let error: unknown;
    try {
      core.compile(bad as Track);
    } catch (e) {
      error = e;
    }
    expect(error).toBeInstanceOf(TrackError);
    expect(error).toMatchObject({ code, key: keyIndex });
    // Unknown-method messages quote the offending value, as the reference's do.
    const field = QUOTED_FIELD[code];
    const value = field && typeof bad === 'object' && bad !== null ? (bad as Record<string, unknown>)[field] : undefined;
    expect((error as TrackError).message).toBe(new TrackError(code, keyIndex, field && String(value)).message);
    expect(() => core.sample(bad as Track, 0)).toThrow(TrackError);
  });

  it.each([NaN, Infinity, -Infinity, '1' as unknown as number, undefined as unknown as number])('sampling at time %s (NonFiniteSampleTime)', (time) => {
    const compiled = core.compile(doc(twoKeys));
    const expected = { code: TrackErrorCode.NonFiniteSampleTime, key: -1, message: new TrackError(TrackErrorCode.NonFiniteSampleTime).message };
    expect(() => compiled.sample(time, new Float64Array(16))).toThrow(expect.objectContaining(expected));
    expect(() => compiled.sampleCurve(time, 1, 8, new Float64Array(24))).toThrow(expect.objectContaining(expected));
    expect(() => compiled.sampleCurve(0, time, 8, new Float64Array(24))).toThrow(expect.objectContaining(expected));
    expect(() => core.sample(doc(twoKeys), time)).toThrow(expect.objectContaining(expected));
    compiled.dispose();
  });

  it('refuses out-of-range outputs and use after dispose, without touching WASM memory', () => {
    const compiled = core.compile(doc(twoKeys));
    expect(() => compiled.sample(0, new Float64Array(15))).toThrow(RangeError);
    expect(() => compiled.sample(0, new Float64Array(16), 1)).toThrow(RangeError);
    expect(() => compiled.sampleCurve(0, 1, 3, new Float32Array(8))).toThrow(RangeError);
    expect(() => compiled.sampleCurve(0, 1, -1, new Float32Array(8))).toThrow(RangeError);
    expect(() => compiled.sampleCurve(0, 1, 1.5, new Float32Array(8))).toThrow(RangeError);
    compiled.dispose();
    compiled.dispose(); // twice is harmless
    expect(() => compiled.sample(0, new Float64Array(16))).toThrow(/after dispose/);
    expect(() => compiled.sampleCurve(0, 1, 2, new Float64Array(6))).toThrow(/after dispose/);
  });

  it.each(AT_THE_LIMITS)('accepts keys at the limits: %s', (_what, atLimits) => {
    const compiled = core.compile(atLimits);
    expect(compiled.startTime).toBe(atLimits.keys[0].time);
    compiled.dispose();
  });

  it('refuses the same tracks in a batch (add and replace), naming the same key', () => {
    const batch = createBatch(core);
    const slot = batch.add(doc(twoKeys));
    for (const [, bad, code, keyIndex] of REFUSED.filter(([, bad]) => typeof bad === 'object' && bad !== null && Array.isArray((bad as Track).keys))) {
      expect(() => batch.add(bad as Track)).toThrow(expect.objectContaining({ name: 'TrackError', code, key: keyIndex }));
      expect(() => batch.replace(slot, bad as Track)).toThrow(expect.objectContaining({ name: 'TrackError', code, key: keyIndex }));
    }
    expect(batch.size).toBe(1);
    for (const [, atLimits] of AT_THE_LIMITS) batch.add(atLimits);
    batch.dispose();
  });

  it('keeps working after refusals', () => {
    for (const [, bad] of REFUSED) expect(() => core.compile(bad as Track)).toThrow(TrackError);
    const pose = core.sample(doc([key(0), key(2, { position: [2, 4, 6] })], { position: 'linear' }), 1);
    expect(Array.from(pose.subarray(12, 15))).toEqual([1, 2, 3]);
  });
});

describe.each(CORE_VARIANTS)('the raw %s exports', (variant) => {
  it('refuse a null output pointer for a pose or a curve (and write nothing at address 0)', async () => {
    const { exports, doubles } = await instantiateCore(readFileSync(new URL(`../../public/wasm/${WASM_FILES[variant]}`, import.meta.url)));
    const keys = exports.kf_alloc(2 * 11 * 8);
    doubles.at(keys, 22).set([0, 1, 2, 3, 0, 0, 0, 1, 0, 0, 0, 1, 4, 5, 6, 0, 0, 0, 1, 0, 0, 0]);
    const track = exports.kf_track_create(keys, 2, 0, 2, 0, 0, 0, 0, 0);
    expect(track).not.toBe(0);
    const low = Array.from(new Uint8Array(exports.memory.buffer, 0, 128));
    expect(exports.kf_track_sample(track, 0.5, 0)).toBe(SAMPLE_NULL_OUTPUT);
    expect(exports.kf_track_sample_curve(track, 0, 1, 4, 0)).toBe(SAMPLE_NULL_OUTPUT);
    expect(Array.from(new Uint8Array(exports.memory.buffer, 0, 128))).toEqual(low);
    const out = exports.kf_alloc(16 * 8);
    expect(exports.kf_track_sample(track, 0.5, out)).toBe(0);
    expect(exports.kf_track_sample_curve(track, 0, 1, 2, out)).toBe(0);
    expect(Array.from(doubles.at(out, 6))).toEqual([1, 2, 3, 4, 5, 6]);
    exports.kf_track_destroy(track);
  });
});
