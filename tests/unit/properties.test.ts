// Properties of the interpolation methods, checked on the TS reference and on both WASM core variants.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { bernsteinBasis, bsplineBasis, hermiteBasis } from '../../web/core/basis';
import { TANGENT_MODES, type Key, type Track } from '../../web/core/types';
import { keysArb, trackArb } from '../support/arbitraries';
import { maxDiff, rotationAngleBetween, rotationHealth, translation } from '../support/poseMath';
import { allSamplers } from '../support/allSamplers';

const samplers = await allSamplers();
const RUNS = 200;
const pose = () => new Float64Array(16);
const track = (keys: Key[], position: Track['position'], orientation: Track['orientation'] = 'slerp', extra: Partial<Track> = {}): Track => ({ keys, position, orientation, ...extra });

describe('basis weights', () => {
  const s01 = fc.double({ min: 0, max: 1, noNaN: true });
  const sum = (w: ArrayLike<number>, n: number) => Array.from({ length: n }, (_, i) => w[i]).reduce((a, b) => a + b, 0);
  it('sum to 1: B-spline, Bernstein of degree 1–3, and Hermite H0 + H1', () => {
    fc.assert(fc.property(s01, (s) => {
      expect(sum(bsplineBasis([0, 0, 0, 0], s), 4)).toBeCloseTo(1, 12);
      for (const m of [1, 2, 3]) expect(sum(bernsteinBasis([0, 0, 0, 0], m, s), m + 1)).toBeCloseTo(1, 12);
      const h = hermiteBasis([0, 0, 0, 0], s);
      expect(h[0] + h[1]).toBeCloseTo(1, 12);
    }));
  });
  it('Bernstein weights are never negative (the slides\' (t-1)^3 would be)', () => {
    fc.assert(fc.property(s01, (s) => {
      for (const w of bernsteinBasis([0, 0, 0, 0], 3, s)) expect(w).toBeGreaterThanOrEqual(0);
    }));
  });
});

describe.each(samplers)('$name', (sampler) => {
  const at = (t: Track, time: number) => sampler.prepare(t)(time, pose());

  it.each(['linear', 'hermite', 'bspline-interpolating'] as const)('%s passes through every key', (method) => {
    fc.assert(fc.property(keysArb(1, 12), fc.constantFrom(...TANGENT_MODES), (keys, tangents) => {
      const f = sampler.prepare(track(keys, method, 'slerp', { tangents }));
      for (const k of keys) expect(maxDiff(translation(f(k.time, pose())), k.position)).toBeLessThan(1e-9 * 20);
    }), { numRuns: RUNS });
  });

  it('bezier passes through the end keys of every group (0, 3, 6, … and the last)', () => {
    fc.assert(fc.property(keysArb(1, 14), (keys) => {
      const f = sampler.prepare(track(keys, 'bezier'));
      keys.forEach((k, i) => {
        if (i % 3 === 0 || i === keys.length - 1) expect(maxDiff(translation(f(k.time, pose())), k.position)).toBeLessThan(1e-9 * 20);
      });
    }), { numRuns: RUNS });
  });

  it('bspline starts at the first key, ends at the last, and joins segments with C2 continuity in s', () => {
    fc.assert(fc.property(keysArb(3, 10), (keys) => {
      const f = sampler.prepare(track(keys, 'bspline'));
      const p = (t: number) => translation(f(t, pose()));
      const n = keys.length;
      expect(maxDiff(p(keys[0].time), keys[0].position)).toBeLessThan(1e-9);
      expect(maxDiff(p(keys[n - 1].time), keys[n - 1].position)).toBeLessThan(1e-9 * 20);
      for (let i = 1; i < n - 1; i++) {
        const left = oneSidedDerivatives(p, keys[i].time, -(keys[i].time - keys[i - 1].time));
        const right = oneSidedDerivatives(p, keys[i].time, keys[i + 1].time - keys[i].time);
        expect(maxDiff(left.d1, right.d1)).toBeLessThan(1e-3 * (1 + Math.max(...right.d1.map(Math.abs))));
        expect(maxDiff(left.d2, right.d2)).toBeLessThan(2e-2 * (1 + Math.max(...right.d2.map(Math.abs))));
      }
    }), { numRuns: RUNS / 2 });
  });

  it('holds the first key before the start and the last after the end; one key is constant', () => {
    fc.assert(fc.property(trackArb(1, 8), fc.double({ min: 0.001, max: 100, noNaN: true }), (t, dt) => {
      const f = sampler.prepare(t);
      const first = t.keys[0];
      const last = t.keys[t.keys.length - 1];
      expect(maxDiff(f(first.time - dt, pose()), f(first.time, pose()))).toBeLessThan(1e-12);
      expect(maxDiff(f(last.time + dt, pose()), f(last.time, pose()))).toBeLessThan(1e-12);
    }), { numRuns: RUNS });
  });

  it('every orientation method reproduces each key\'s rotation at its time', () => {
    fc.assert(fc.property(trackArb(1, 8), (t) => {
      const f = sampler.prepare(t);
      const onlyKey = (k: Key) => sampler.prepare({ ...t, keys: [k] })(0, pose());
      // Euler reaches a key through three.js's matrix-to-Euler step, whose gimbal branch (|m| > 0.9999999)
      // is off by up to ~5e-4 rad just short of a 90° middle angle; the other methods are exact.
      const tolerance = t.orientation === 'euler' ? 1e-3 : 2e-6;
      for (const k of t.keys) expect(rotationAngleBetween(f(k.time, pose()), onlyKey(k))).toBeLessThan(tolerance);
    }), { numRuns: RUNS });
  });

  it('output rotations are orthonormal with determinant +1', () => {
    fc.assert(fc.property(trackArb(1, 10), fc.double({ min: 0, max: 1, noNaN: true }), (t, u) => {
      const first = t.keys[0].time;
      const span = t.keys[t.keys.length - 1].time - first;
      const { orthoError, det } = rotationHealth(at(t, first - 1 + u * (span + 2)));
      expect(orthoError).toBeLessThan(1e-9);
      expect(det).toBeCloseTo(1, 9);
    }), { numRuns: RUNS * 2 });
  });

  it('slerp takes the shorter arc at constant angular speed', () => {
    fc.assert(fc.property(keysArb(2, 2), fc.double({ min: 0, max: 1, noNaN: true }), (keys, s) => {
      const f = sampler.prepare(track(keys, 'linear', 'slerp'));
      const [a, b] = keys;
      const start = f(a.time, pose());
      const end = f(b.time, pose());
      const total = rotationAngleBetween(start, end); // the shorter angle, in [0, π]
      const mid = f(a.time + s * (b.time - a.time), pose());
      expect(rotationAngleBetween(start, mid)).toBeCloseTo(s * total, 5);
      expect(rotationAngleBetween(mid, end)).toBeCloseTo((1 - s) * total, 5);
    }), { numRuns: RUNS * 2 });
  });

  it('slerp does not change when a key\'s quaternion is negated', () => {
    // An exact 180° turn (a·b = 0) has two shortest arcs, and negating a key picks the other: left out.
    const unambiguous = (keys: Key[]) => keys.every((k, i) => i === 0 || Math.abs(unitDot(keys[i - 1].rotation, k.rotation)) > 1e-6);
    fc.assert(fc.property(keysArb(2, 8).filter(unambiguous), fc.nat(), fc.double({ min: 0, max: 1, noNaN: true }), (keys, pick, u) => {
      const flipped = keys.map((k, i) => (i === pick % keys.length ? { ...k, rotation: k.rotation.map((c) => -c) as Key['rotation'] } : k));
      const time = keys[0].time + u * (keys[keys.length - 1].time - keys[0].time);
      expect(maxDiff(at(track(keys, 'hermite'), time), at(track(flipped, 'hermite'), time))).toBeLessThan(1e-9);
    }), { numRuns: RUNS });
  });

  it('"none" holds each key\'s rotation until the next key (a step)', () => {
    fc.assert(fc.property(keysArb(2, 6), fc.double({ min: 0, max: 0.999, noNaN: true }), (keys, s) => {
      const f = sampler.prepare(track(keys, 'linear', 'none'));
      for (let i = 0; i + 1 < keys.length; i++) {
        const held = f(keys[i].time, pose());
        const inside = f(keys[i].time + s * (keys[i + 1].time - keys[i].time), pose());
        expect(maxDiff(held, inside, 11)).toBeLessThan(1e-12);
      }
    }), { numRuns: RUNS });
  });
});

/** The dot product of two quaternions after normalizing them. */
function unitDot(a: readonly number[], b: readonly number[]): number {
  return (a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]) / (Math.hypot(...a) * Math.hypot(...b));
}

/** First and second derivatives of p (vector) with respect to the local s of the segment of length `d` beside `t` (negative d: the left one), by one-sided second-order differences. */
function oneSidedDerivatives(p: (t: number) => number[], t: number, d: number): { d1: number[]; d2: number[] } {
  const h = 1e-3 * d;
  const f0 = p(t), f1 = p(t + h), f2 = p(t + 2 * h), f3 = p(t + 3 * h);
  const hs = 1e-3 * Math.sign(d); // the same step in s
  const d1 = f0.map((_, k) => (-3 * f0[k] + 4 * f1[k] - f2[k]) / (2 * hs));
  const d2 = f0.map((_, k) => (2 * f0[k] - 5 * f1[k] + 4 * f2[k] - f3[k]) / (hs * hs));
  return { d1, d2 };
}
