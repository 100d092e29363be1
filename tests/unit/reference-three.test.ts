// The reference's conversions follow three.js exactly, so the app's matrices mean what three.js means.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Euler, Matrix4, Quaternion, Vector3 } from 'three';
import { eulerToQuat, quatToEuler } from '../../web/core/eulerAngles';
import { sample } from '../../web/core/reference';
import { EULER_ORDERS } from '../../web/core/types';
import { quatArb, vec3Arb } from '../support/arbitraries';

const unit = (q: number[]): Quaternion => new Quaternion(q[0], q[1], q[2], q[3]).normalize();

describe('reference conversions agree with three.js', () => {
  it.each(EULER_ORDERS)('quatToEuler matches Euler.setFromQuaternion (%s)', (order) => {
    fc.assert(fc.property(quatArb, (q) => {
      const tq = unit(q);
      const expected = new Euler().setFromQuaternion(tq, order);
      const got = quatToEuler([0, 0, 0], [tq.x, tq.y, tq.z, tq.w], order);
      expect(got[0]).toBeCloseTo(expected.x, 9);
      expect(got[1]).toBeCloseTo(expected.y, 9);
      expect(got[2]).toBeCloseTo(expected.z, 9);
    }), { numRuns: 500 });
  });

  it.each(EULER_ORDERS)('eulerToQuat matches Quaternion.setFromEuler (%s)', (order) => {
    const angle = fc.double({ min: -7, max: 7, noNaN: true });
    fc.assert(fc.property(angle, angle, angle, (x, y, z) => {
      const expected = new Quaternion().setFromEuler(new Euler(x, y, z, order));
      const got = eulerToQuat([0, 0, 0, 0], [x, y, z], order);
      expect([got[0], got[1], got[2], got[3]]).toEqual([expected.x, expected.y, expected.z, expected.w].map((v) => expect.closeTo(v, 12)));
    }), { numRuns: 500 });
  });

  it('a one-key pose is Matrix4.compose of the key with scale 1', () => {
    fc.assert(fc.property(vec3Arb, quatArb, (p, q) => {
      const tq = unit(q);
      const expected = new Matrix4().compose(new Vector3(...p), tq, new Vector3(1, 1, 1)).elements;
      const got = sample({ keys: [{ time: 0, position: p, rotation: q }], position: 'linear', orientation: 'slerp' }, 3);
      expected.forEach((v, i) => expect(got[i]).toBeCloseTo(v, 12));
    }), { numRuns: 300 });
  });
});
