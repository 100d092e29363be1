// The reference's analytic derivatives (velocity, acceleration, angular velocity) against finite differences of its own poses.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { quat } from 'gl-matrix';
import { ReferenceTrack } from '../../web/core/reference';
import { rotationVector } from '../../web/core/ReferenceTrack';
import { EULER_ORDERS, POSITION_METHODS, TANGENT_MODES, type Track } from '../../web/core/types';
import { keysArb } from '../support/arbitraries';

const v = () => new Float64Array(3);
const q = () => new Float64Array(4);
const norm = (a: ArrayLike<number>) => Math.hypot(a[0], a[1], a[2]);
const diff = (a: ArrayLike<number>, b: ArrayLike<number>) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

/** A time strictly inside segment i at local s, and the segment's duration. */
function inside(track: ReferenceTrack, i: number, s: number): { time: number; d: number } {
  const d = track.times[i + 1] - track.times[i];
  return { time: track.times[i] + s * d, d };
}

describe('reference derivatives', () => {
  const s = fc.double({ min: 0.05, max: 0.95, noNaN: true });

  it.each(POSITION_METHODS)('%s: velocity and acceleration match central differences of the position', (position) => {
    fc.assert(fc.property(keysArb(2, 8), fc.nat(), s, fc.constantFrom(...TANGENT_MODES), (keys, pick, u, tangents) => {
      const track = new ReferenceTrack({ keys, position, orientation: 'slerp', tangents });
      const { time, d } = inside(track, pick % (keys.length - 1), u);
      const h = 1e-4 * d;
      const [pm, p0, pp] = [time - h, time, time + h].map((t) => track.positionAt(v(), t));
      const fdVelocity = [0, 1, 2].map((k) => (pp[k] - pm[k]) / (2 * h));
      const fdAcceleration = [0, 1, 2].map((k) => (pp[k] - 2 * p0[k] + pm[k]) / (h * h));
      const velocity = track.positionDerivativeAt(v(), time, 1);
      const acceleration = track.positionDerivativeAt(v(), time, 2);
      expect(diff(velocity, fdVelocity)).toBeLessThan(1e-5 * (1 + norm(velocity)) / Math.min(1, d));
      expect(diff(acceleration, fdAcceleration)).toBeLessThan(1e-3 * (1 + norm(acceleration)) / Math.min(1, d * d));
    }), { numRuns: 200 });
  });

  it.each(['slerp', 'squad', ...EULER_ORDERS.map((o) => `euler/${o}`)])('%s: angular velocity matches the rotation over a small step', (method) => {
    const [orientation, order] = method.split('/') as [Track['orientation'], Track['eulerOrder']];
    fc.assert(fc.property(keysArb(2, 6), fc.nat(), s, (keys, pick, u) => {
      const track = new ReferenceTrack({ keys, position: 'linear', orientation, eulerOrder: order });
      const { time, d } = inside(track, pick % (keys.length - 1), u);
      const h = 1e-5 * d;
      // ω ≈ axis·angle of q(t+h) q(t-h)⁻¹ over 2h (world frame).
      const a = track.rotationAt(q(), time - h);
      const b = track.rotationAt(q(), time + h);
      const relative = quat.multiply(q(), b, quat.invert(q(), a));
      const fd = Array.from(rotationVector(v(), relative), (c) => c / (2 * h));
      const omega = track.angularVelocityAt(v(), time);
      expect(diff(omega, fd)).toBeLessThan(1e-4 * (1 + norm(omega)));
    }), { numRuns: 200 });
  });

  it('takes the side it is asked for at a key, and is zero where the pose is held', () => {
    const track = new ReferenceTrack({
      keys: [
        { time: 1, position: [0, 0, 0], rotation: [0, 0, 0, 1] },
        { time: 2, position: [1, 0, 0], rotation: [0, 0, 0, 1] },
        { time: 4, position: [1, 2, 0], rotation: [0, 0, 0, 1] },
      ],
      position: 'linear', orientation: 'none',
    });
    expect(Array.from(track.positionDerivativeAt(v(), 2, 1, 'left'))).toEqual([1, 0, 0]);
    expect(Array.from(track.positionDerivativeAt(v(), 2, 1, 'right'))).toEqual([0, 1, 0]);
    expect(Array.from(track.positionDerivativeAt(v(), 0.5, 1))).toEqual([0, 0, 0]);
    expect(Array.from(track.positionDerivativeAt(v(), 4, 1, 'right'))).toEqual([0, 0, 0]);
    expect(Array.from(track.positionDerivativeAt(v(), 4, 1, 'left'))).toEqual([0, 1, 0]);
    expect(Array.from(track.positionDerivativeAt(v(), 1.5, 2))).toEqual([0, 0, 0]);
  });
});
