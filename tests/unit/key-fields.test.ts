// The selected key's number fields: how values are shown and read, and a typed quaternion component.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Quat } from '../../web/core/types';
import { fieldText, typedNumber, withQuaternionComponent } from '../../web/ui/editor/KeyFields';

describe('key number fields', () => {
  it('show at most the row\'s decimals, without trailing zeros or -0', () => {
    expect(fieldText(1.5, 6)).toBe('1.5');
    expect(fieldText(2, 6)).toBe('2');
    expect(fieldText(1.2000000476837158, 6)).toBe('1.2');
    expect(fieldText(-0.00000001, 6)).toBe('0');
    expect(fieldText(29.999999, 4)).toBe('30');
    expect(fieldText(-12.34567, 4)).toBe('-12.3457');
  });

  it('read a typed text as a number, and blank or words as NaN (refused by the store as not a number)', () => {
    expect(typedNumber(' 2.5 ')).toBe(2.5);
    expect(typedNumber('1e-3')).toBe(0.001);
    expect(typedNumber('')).toBeNaN();
    expect(typedNumber('   ')).toBeNaN();
    expect(typedNumber('abc')).toBeNaN();
  });

  it('a typed quaternion component stays as typed and the others scale to unit length', () => {
    expect(withQuaternionComponent([0, 0, 0, 1], 2, 0.6)).toEqual([0, 0, 0.6, 0.8]);
    const h = Math.SQRT1_2;
    const q = withQuaternionComponent([h, 0, 0, h], 3, 1);
    expect(q[3]).toBe(1);
    expect(Math.hypot(...q)).toBeCloseTo(1, 15);
    // Beyond 1, or with nothing else to scale, the whole is normalized.
    expect(withQuaternionComponent([0, 0, 0, 1], 3, 2)).toEqual([0, 0, 0, 1]);
    withQuaternionComponent([0, 0, 0, 1], 0, 3).forEach((c, i) => expect(c).toBeCloseTo([3 / Math.hypot(3, 1), 0, 0, 1 / Math.hypot(3, 1)][i], 15));
    // What the store must refuse is left as it is: zero, NaN.
    expect(withQuaternionComponent([0, 0, 0, 1], 3, 0)).toEqual([0, 0, 0, 0]);
    expect(withQuaternionComponent([0, 0, 0, 1], 1, NaN)).toEqual([0, NaN, 0, 1]);
  });

  it('any typed finite component of a unit quaternion gives a unit quaternion or the zero one', () => {
    const unit = fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }))
      .filter((q) => Math.hypot(...q) > 1e-3)
      .map((q) => q.map((c) => c / Math.hypot(...q)) as Quat);
    fc.assert(fc.property(unit, fc.integer({ min: 0, max: 3 }), fc.double({ min: -1e6, max: 1e6, noNaN: true }), (q, axis, value) => {
      const out = withQuaternionComponent(q, axis, value);
      const length = Math.hypot(...out);
      expect(length === 0 || Math.abs(length - 1) < 1e-12).toBe(true);
      if (Math.abs(value) <= 1 && Math.hypot(...q.filter((_, i) => i !== axis)) > 0) expect(out[axis]).toBe(value);
    }));
  });
});
