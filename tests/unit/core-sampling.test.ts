// Sampling through the bridge: hand-computed values, output handling, curves, and no leaks.
import { describe, expect, it } from 'vitest';
import type { Key, Track, Vec3 } from '../../web/core/index';
import { CORE_VARIANTS, loadBothCores } from '../support/core';
import { mulberry32 } from './random';

const cores = await loadBothCores();

const IDENTITY: Key['rotation'] = [0, 0, 0, 1];
const key = (time: number, position: Vec3, rotation: Key['rotation'] = IDENTITY): Key => ({ time, position, rotation });
const track = (keys: Key[], position: Track['position'], orientation: Track['orientation'] = 'slerp', extra: Partial<Track> = {}): Track => ({ keys, position, orientation, ...extra });
const translation = (pose: ArrayLike<number>) => [pose[12], pose[13], pose[14]];
const closeTo = (values: number[], digits = 12) => values.map((v) => expect.closeTo(v, digits));
const aboutZ = (angle: number): Key['rotation'] => [0, 0, Math.sin(angle / 2), Math.cos(angle / 2)];

describe.each(cores)('the $variant core samples', (core) => {
  it('each position method on hand-computed cases', () => {
    const line = [key(0, [0, 0, 0]), key(2, [2, 4, -6])];
    expect(translation(core.sample(track(line, 'linear'), 0.5))).toEqual(closeTo([0.5, 1, -1.5]));
    // Two keys: Catmull-Rom tangents are the chord, so Hermite is the straight line at constant speed.
    expect(translation(core.sample(track(line, 'hermite'), 0.5))).toEqual(closeTo([0.5, 1, -1.5]));
    // The B-spline of two keys with phantom ends is that line too.
    expect(translation(core.sample(track(line, 'bspline'), 1.5))).toEqual(closeTo([1.5, 3, -4.5]));
    const four = [key(0, [0, 0, 0]), key(1, [1, 2, 0]), key(5, [3, 2, 0]), key(6, [4, 0, 8])];
    // Bezier over the whole group of four keys at u = 1/2: (P0 + 3 P1 + 3 P2 + P3) / 8.
    expect(translation(core.sample(track(four, 'bezier'), 3))).toEqual(closeTo([2, 1.5, 1]));
    expect(translation(core.sample(track(four, 'bspline-interpolating'), 5))).toEqual(closeTo([3, 2, 0]));
    // Approximating B-spline at an inner key: (P0 + 4 P1 + P2) / 6.
    expect(translation(core.sample(track(four, 'bspline'), 1))).toEqual(closeTo([4 / 6 + 3 / 6, 10 / 6, 0]));
  });

  it('forward-axis tangents follow the key\'s +Z axis', () => {
    // Facing +X (90° about Y), moving 1 unit per second: the curve leaves key 0 along +X, not along the chord.
    const facingX: Key['rotation'] = [0, Math.SQRT1_2, 0, Math.SQRT1_2];
    const keys = [key(0, [0, 0, 0], facingX), key(1, [0, 0, 1], facingX)];
    const p = translation(core.sample(track(keys, 'hermite', 'none', { tangents: 'forward-axis' }), 1e-4));
    expect(p[0]).toBeCloseTo(1e-4, 7);
  });

  it('each orientation method on hand-computed cases', () => {
    const keys = [key(0, [0, 0, 0], aboutZ(0)), key(1, [0, 0, 0], aboutZ(Math.PI / 2))];
    const expected = (angle: number) => closeTo([Math.cos(angle), Math.sin(angle)]);
    const xAxis = (pose: Float64Array) => [pose[0], pose[1]];
    expect(xAxis(core.sample(track(keys, 'linear', 'slerp'), 0.25))).toEqual(expected(Math.PI / 8));
    expect(xAxis(core.sample(track(keys, 'linear', 'euler'), 0.25))).toEqual(expected(Math.PI / 8));
    expect(xAxis(core.sample(track(keys, 'linear', 'none'), 0.999))).toEqual(expected(0));
    expect(xAxis(core.sample(track(keys, 'linear', 'none'), 1))).toEqual(expected(Math.PI / 2));
    // A negated end key is the same rotation: slerp still takes the short way.
    const negated = [keys[0], { ...keys[1], rotation: keys[1].rotation.map((c) => -c) as Key['rotation'] }];
    expect(xAxis(core.sample(track(negated, 'linear', 'slerp'), 0.5))).toEqual(expected(Math.PI / 4));
  });

  it('holds the first pose before the keys and the last at and after them; one key is constant', () => {
    const keys = [key(1, [1, 2, 3], aboutZ(0.3)), key(2, [4, 5, 6], aboutZ(-1))];
    const compiled = core.compile(track(keys, 'bspline'));
    expect(compiled.startTime).toBe(1);
    expect(compiled.endTime).toBe(2);
    expect(Array.from(compiled.sample(-100, new Float64Array(16)))).toEqual(closeTo(Array.from(compiled.sample(1, new Float64Array(16)))));
    expect(compiled.sample(2, new Float64Array(16))).toEqual(compiled.sample(1e300, new Float64Array(16)));
    compiled.dispose();
    const one = core.compile(track([keys[0]], 'hermite', 'euler'));
    expect(one.sample(-5, new Float64Array(16))).toEqual(one.sample(7, new Float64Array(16)));
    expect(translation(one.sample(0, new Float64Array(16)))).toEqual([1, 2, 3]);
    one.dispose();
  });

  it('writes at an offset into any Pose array, and the one-off sample agrees with a compiled track', () => {
    const t = track([key(0, [0, 0, 0], aboutZ(0)), key(1, [1, 2, 3], aboutZ(2)), key(3, [0, 5, 1], aboutZ(-2))], 'hermite', 'slerp');
    const compiled = core.compile(t);
    const direct = core.sample(t, 1.7);
    const big = new Float32Array(40).fill(-7);
    compiled.sample(1.7, big, 20);
    expect(Array.from(big.subarray(0, 20))).toEqual(new Array(20).fill(-7));
    expect(Array.from(big.subarray(20, 36))).toEqual(Array.from(new Float32Array(direct)));
    expect(Array.from(big.subarray(36))).toEqual([-7, -7, -7, -7]);
    const plain = new Array<number>(16).fill(0);
    expect(compiled.sample(1.7, plain)).toBe(plain);
    expect(plain).toEqual(Array.from(direct));
    compiled.dispose();
  });

  it('sampleCurve: count points at even times whose ends are the poses at t0 and t1', () => {
    const random = mulberry32(7);
    for (const method of ['linear', 'hermite', 'bezier', 'bspline', 'bspline-interpolating'] as const) {
      const keys = Array.from({ length: 9 }, (_, i) => key(i + random(), [random() * 10, random() * 10, random() * 10]));
      const compiled = core.compile(track(keys, method));
      for (const [t0, t1] of [[0.3, 8.9], [-1, 12], [4.2, 4.2], [9, 1]]) {
        const curve = compiled.sampleCurve(t0, t1, 33, new Float64Array(99));
        expect(Array.from(curve.subarray(0, 3))).toEqual(translation(compiled.sample(t0, new Float64Array(16))));
        expect(Array.from(curve.subarray(96))).toEqual(translation(compiled.sample(t1, new Float64Array(16))));
        const mid = t0 + (t1 - t0) * (10 / 32);
        expect(Array.from(curve.subarray(30, 33))).toEqual(closeTo(translation(compiled.sample(mid, new Float64Array(16)))));
        const single = compiled.sampleCurve(t0, t1, 1, new Float32Array(3));
        expect(Array.from(single)).toEqual(Array.from(new Float32Array(curve.subarray(0, 3))));
      }
      expect(compiled.sampleCurve(0, 1, 0, new Float32Array(0))).toHaveLength(0);
      compiled.dispose();
    }
  });

  it('tracks stay valid when the WASM memory grows under them', () => {
    const small = core.compile(track([key(0, [0, 0, 0]), key(1, [1, 1, 1])], 'linear'));
    const before = core.memoryBytes;
    const many = Array.from({ length: 200_000 }, (_, i) => key(i, [i, -i, 0.5 * i]));
    const large = core.compile(track(many, 'bspline-interpolating'));
    expect(core.memoryBytes).toBeGreaterThan(before);
    expect(translation(small.sample(0.5, new Float64Array(16)))).toEqual([0.5, 0.5, 0.5]);
    expect(translation(large.sample(123_456, new Float64Array(16)))).toEqual(closeTo([123_456, -123_456, 61_728], 6));
    const curve = large.sampleCurve(0, 199_999, 100_000, new Float32Array(300_000));
    expect(curve[299_997]).toBe(199_999);
    small.dispose();
    large.dispose();
  });

  it('compile, sample and dispose 100,000 times without growing the WASM memory', () => {
    const random = mulberry32(42);
    const keys = Array.from({ length: 20 }, (_, i) => key(i + random(), [random(), random(), random()], [random(), random(), random(), 1]));
    const methods = ['linear', 'hermite', 'bezier', 'bspline', 'bspline-interpolating'] as const;
    const orientations = ['none', 'euler', 'slerp'] as const;
    const pose = new Float64Array(16);
    const curve = new Float32Array(3 * 64);
    const refused = track([...keys, key(0, [0, 0, 0])], 'linear');
    const round = (i: number) => {
      const compiled = core.compile(track(keys.slice(0, 1 + (i % 20)), methods[i % 5], orientations[i % 3], { tangents: i % 2 ? 'forward-axis' : 'catmull-rom' }));
      compiled.sample(i % 23, pose);
      compiled.sampleCurve(0, 20, 64, curve);
      compiled.dispose();
      if (i % 10 === 0) expect(() => core.compile(refused)).toThrow();
    };
    for (let i = 0; i < 1000; i++) round(i); // let the allocator reach its steady state
    const before = core.memoryBytes;
    for (let i = 0; i < 100_000; i++) round(i);
    expect(core.memoryBytes).toBe(before);
  });
});
