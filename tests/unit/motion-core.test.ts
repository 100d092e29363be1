// The core's analytic motion (CompiledTrack.sampleMotion, both .wasm variants) against the TS reference's analytic
// derivatives and against finite differences of the reference's own poses: every position × orientation pair,
// both tangent modes, all Euler orders, left and right at the keys, zero where the pose is held.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { quat } from 'gl-matrix';
import { ReferenceTrack } from '../../web/core/reference';
import { rotationVector } from '../../web/core/ReferenceTrack';
import type { MotionSide } from '../../web/core/Core';
import { TrackError, TrackErrorCode, type Track } from '../../web/core/index';
import { CORE_VARIANTS, loadBothCores } from '../support/core';
import { EULER_ORDERS, ORIENTATION_METHODS, POSITION_METHODS, TANGENT_MODES } from '../../web/core/types';
import { keysArb } from '../support/arbitraries';

const cores = await loadBothCores();
/** "1e-6 relative": of the reference value's size, with 1 as the floor so near-zero values compare absolutely. */
const RELATIVE = 1e-6;
const RUNS = 60;

const v3 = () => new Float64Array(3);
const q4 = () => new Float64Array(4); // not quat.create(): gl-matrix makes Float32 by default
const norm = (a: ArrayLike<number>, at = 0) => Math.hypot(a[at], a[at + 1], a[at + 2]);
const gap = (a: ArrayLike<number>, at: number, b: ArrayLike<number>) => Math.hypot(a[at] - b[0], a[at + 1] - b[1], a[at + 2] - b[2]);

/** The reference's motion at `time` in the core's layout: velocity, acceleration, angular velocity. */
function referenceMotion(reference: ReferenceTrack, time: number, side: MotionSide): Float64Array[] {
  return [
    reference.positionDerivativeAt(v3(), time, 1, side) as Float64Array,
    reference.positionDerivativeAt(v3(), time, 2, side) as Float64Array,
    reference.angularVelocityAt(v3(), time, side) as Float64Array,
  ];
}

/** Key times, a hair either side of them, and times inside each segment. */
function timesOf(track: Track): number[] {
  const keys = track.keys;
  const times: number[] = [];
  keys.forEach((k, i) => {
    times.push(k.time);
    const next = keys[i + 1];
    if (!next) return;
    const d = next.time - k.time;
    times.push(k.time + 1e-9 * d, next.time - 1e-9 * d, k.time + 0.3 * d, k.time + 0.5 * d, k.time + 0.77 * d);
  });
  return times;
}

const combinations = POSITION_METHODS.flatMap((position) => ORIENTATION_METHODS.map((orientation) => ({ position, orientation })));

describe.each(cores)('the $variant core\'s motion', (core) => {
  it.each(combinations)('$position × $orientation agrees with the reference\'s analytic derivatives, both sides of every key', ({ position, orientation }) => {
    const out = new Float64Array(9);
    fc.assert(fc.property(keysArb(1, 8), fc.constantFrom(...TANGENT_MODES), fc.constantFrom(...EULER_ORDERS), (keys, tangents, eulerOrder) => {
      const track: Track = { keys, position, orientation, tangents, eulerOrder };
      const reference = new ReferenceTrack(track);
      const compiled = core.compile(track);
      try {
        for (const time of timesOf(track)) {
          for (const side of ['left', 'right'] as const) {
            compiled.sampleMotion(time, side, out);
            referenceMotion(reference, time, side).forEach((expected, part) => {
              expect(gap(out, 3 * part, expected), `${['velocity', 'acceleration', 'ω'][part]} at t=${time} (${side})`)
                .toBeLessThanOrEqual(RELATIVE * Math.max(1, norm(expected)));
            });
          }
        }
      } finally {
        compiled.dispose();
      }
    }), { numRuns: RUNS });
  });

  it.each(POSITION_METHODS)('%s: velocity and acceleration are the central differences of the reference\'s positions', (position) => {
    const out = new Float64Array(9);
    fc.assert(fc.property(keysArb(2, 8), fc.nat(), fc.double({ min: 0.05, max: 0.95, noNaN: true }), (keys, pick, s) => {
      const track: Track = { keys, position, orientation: 'slerp' };
      const reference = new ReferenceTrack(track);
      const i = pick % (keys.length - 1);
      const d = keys[i + 1].time - keys[i].time;
      const time = keys[i].time + s * d;
      const h = 1e-4 * d;
      const [pm, p0, pp] = [time - h, time, time + h].map((t) => reference.positionAt(v3(), t));
      const velocity = [0, 1, 2].map((k) => (pp[k] - pm[k]) / (2 * h));
      const acceleration = [0, 1, 2].map((k) => (pp[k] - 2 * p0[k] + pm[k]) / (h * h));
      const compiled = core.compile(track);
      compiled.sampleMotion(time, 'right', out);
      compiled.dispose();
      expect(gap(out, 0, velocity)).toBeLessThan((1e-5 * (1 + norm(out, 0))) / Math.min(1, d));
      expect(gap(out, 3, acceleration)).toBeLessThan((1e-3 * (1 + norm(out, 3))) / Math.min(1, d * d));
    }), { numRuns: 200 });
  });

  it.each(['slerp', ...EULER_ORDERS.map((o) => `euler/${o}`)])('%s: angular velocity is the reference\'s rotation over a small step', (method) => {
    const [orientation, eulerOrder] = method.split('/') as [Track['orientation'], Track['eulerOrder']];
    const out = new Float64Array(9);
    fc.assert(fc.property(keysArb(2, 6), fc.nat(), fc.double({ min: 0.05, max: 0.95, noNaN: true }), (keys, pick, s) => {
      const track: Track = { keys, position: 'linear', orientation, eulerOrder };
      const reference = new ReferenceTrack(track);
      const i = pick % (keys.length - 1);
      const d = keys[i + 1].time - keys[i].time;
      const time = keys[i].time + s * d;
      const h = 1e-5 * d;
      // ω ≈ axis·angle of q(t+h) q(t-h)⁻¹ over 2h (world frame).
      const a = reference.rotationAt(q4(), time - h);
      const b = reference.rotationAt(q4(), time + h);
      const relative = quat.multiply(q4(), b, quat.invert(q4(), a));
      const fd = Array.from(rotationVector(v3(), relative), (c) => c / (2 * h));
      const compiled = core.compile(track);
      compiled.sampleMotion(time, 'right', out);
      compiled.dispose();
      expect(gap(out, 6, fd)).toBeLessThan(1e-4 * (1 + norm(out, 6)));
    }), { numRuns: 200 });
  });

  it('takes the side it is asked for at a key and is zero where the pose is held', () => {
    const R = [0, 0, 0, 1] as [number, number, number, number];
    const turn = [0, Math.sin(0.5), 0, Math.cos(0.5)] as [number, number, number, number]; // 1 rad about +Y
    const compiled = core.compile({
      keys: [{ time: 1, position: [0, 0, 0], rotation: R }, { time: 2, position: [1, 0, 0], rotation: turn }, { time: 4, position: [1, 2, 0], rotation: turn }],
      position: 'linear', orientation: 'slerp',
    });
    const at = (time: number, side: 'left' | 'right') => Array.from(compiled.sampleMotion(time, side, new Float64Array(9)));
    // Linear moves 1 unit per second along +X before key 2; slerp turns 1 rad per second about +Y.
    expect(at(2, 'left')).toEqual([1, 0, 0, 0, 0, 0, 0, 1, 0].map((x) => expect.closeTo(x, 14)));
    expect(at(2, 'right').slice(0, 3)).toEqual([0, 1, 0]);
    expect(at(2, 'right').slice(6)).toEqual([0, 0, 0].map((x) => expect.closeTo(x, 14))); // equal keys: no turn
    for (const [time, side] of [[0.5, 'right'], [1, 'left'], [4, 'right'], [9, 'left']] as const) expect(at(time, side)).toEqual(new Array(9).fill(0));
    expect(at(4, 'left').slice(0, 3)).toEqual([0, 1, 0]);
    compiled.dispose();

    const still = core.compile({ keys: [{ time: 3, position: [1, 2, 3], rotation: turn }], position: 'hermite', orientation: 'euler' });
    expect(Array.from(still.sampleMotion(3, 'right', new Float64Array(9)))).toEqual(new Array(9).fill(0));
    still.dispose();
    const stepping = core.compile({ keys: [{ time: 0, position: [0, 0, 0], rotation: R }, { time: 1, position: [0, 0, 0], rotation: turn }], position: 'linear', orientation: 'none' });
    expect(Array.from(stepping.sampleMotion(0.5, 'right', new Float64Array(9))).slice(6)).toEqual([0, 0, 0]);
    stepping.dispose();
  });

  it('writes at an offset into any numeric array, and refuses what it cannot answer', () => {
    const compiled = core.compile({ keys: [{ time: 0, position: [0, 0, 0], rotation: [0, 0, 0, 1] }, { time: 2, position: [2, 0, 0], rotation: [0, 0, 0, 1] }], position: 'linear', orientation: 'slerp' });
    const out = new Array<number>(12).fill(7);
    compiled.sampleMotion(1, 'right', out, 3);
    expect(out).toEqual([7, 7, 7, 1, 0, 0, 0, 0, 0, 0, 0, 0]);
    expect(() => compiled.sampleMotion(1, 'right', new Float32Array(8))).toThrow(RangeError);
    expect(() => compiled.sampleMotion(1, 'right', new Float64Array(9), -1)).toThrow(RangeError);
    expect(() => compiled.sampleMotion(1, 'up' as never, new Float64Array(9))).toThrow(RangeError);
    for (const time of [NaN, Infinity, '1' as unknown as number]) {
      try {
        compiled.sampleMotion(time, 'right', new Float64Array(9));
        expect.unreachable();
      } catch (error) {
        expect(error).toBeInstanceOf(TrackError);
        expect((error as TrackError).code).toBe(TrackErrorCode.NonFiniteSampleTime);
      }
    }
    compiled.dispose();
    expect(() => compiled.sampleMotion(1, 'right', new Float64Array(9))).toThrow(/dispose/);
  });

  it('allocates nothing per sample (the WASM memory stays put)', () => {
    const compiled = core.compile({ keys: [{ time: 0, position: [0, 0, 0], rotation: [0, 0, 0, 1] }, { time: 2, position: [2, 1, 0], rotation: [0, 1, 0, 0] }], position: 'hermite', orientation: 'euler' });
    const out = new Float64Array(9);
    const before = core.memoryBytes;
    for (let i = 0; i < 20000; i++) compiled.sampleMotion(i / 10000, i % 2 ? 'left' : 'right', out);
    expect(core.memoryBytes).toBe(before);
    compiled.dispose();
  });
});
