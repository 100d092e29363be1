// Naive slerp for the q and −q example (web/ui/teaching/NaiveSlerp.ts): the same as the core's slerp where the
// keys' dot products are positive, the long way round (360° − the short angle) into and out of the key stored as −q.
import { describe, expect, it } from 'vitest';
import { loadCore } from '../../web/core/index';
import { NaiveSlerp } from '../../web/ui/teaching/NaiveSlerp';
import { NEGATED_KEY, presetById } from '../../web/state/presets';

const core = await loadCore({ variant: 'scalar' });
const DEG = 180 / Math.PI;

/** The angle between the rotations of two column-major poses (degrees). */
function angleBetween(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let trace = 0;
  for (let i = 0; i < 3; i++) for (let k = 0; k < 3; k++) trace += a[i * 4 + k] * b[i * 4 + k];
  return Math.acos(Math.min(1, Math.max(-1, (trace - 1) / 2))) * DEG;
}

describe('NaiveSlerp on the q and −q example', () => {
  const { track } = presetById('negated-quaternion').document;
  const naive = new NaiveSlerp(track);
  const slerp = core.compile(track);

  it('has negative dot products exactly into and out of the key stored as −q', () => {
    const signs = Array.from({ length: naive.segmentCount }, (_, i) => Math.sign(naive.dot(i)));
    expect(signs).toEqual(signs.map((_, i) => (i === NEGATED_KEY - 1 || i === NEGATED_KEY ? -1 : 1)));
  });

  it('turns 360° minus the short angle where the dot product is negative, the short angle elsewhere', () => {
    for (let i = 0; i < naive.segmentCount; i++) {
      const expected = naive.dot(i) < 0 ? 2 * Math.PI - naive.shortestTurn(i) : naive.shortestTurn(i);
      expect(naive.turn(i)).toBeCloseTo(expected, 12);
      expect(naive.turn(i) > Math.PI).toBe(naive.dot(i) < 0);
    }
  });

  it('agrees with the core at every key and on the segments with a positive dot product; differs between on the others', () => {
    const a = new Float64Array(16);
    const b = new Float64Array(16);
    for (let t = 1; t <= 4; t += 0.05) {
      slerp.sample(t, a);
      naive.sample(t, a, b);
      const i = naive.segmentAt(t);
      const atKey = Math.abs(t - Math.round(t)) < 1e-9;
      if (atKey || naive.dot(i) > 0) for (let k = 0; k < 16; k++) expect(Math.abs(a[k] - b[k]), `t = ${t}`).toBeLessThan(1e-6);
      else if (Math.abs(t - Math.round(t)) > 0.2) expect(angleBetween(a, b), `t = ${t}`).toBeGreaterThan(10);
      for (const k of [12, 13, 14]) expect(b[k]).toBe(a[k]);
    }
  });

  it('spins at turn / duration, zero outside the keys; the core\'s slerp at the short angle', () => {
    const motion = new Float64Array(9);
    expect(naive.angularSpeed(0.5)).toBe(0);
    expect(naive.angularSpeed(4.5)).toBe(0);
    for (let i = 0; i < naive.segmentCount; i++) {
      const t = i + 1.5;
      expect(naive.angularSpeed(t)).toBeCloseTo(naive.turn(i), 12);
      slerp.sampleMotion(t, 'right', motion);
      expect(Math.hypot(motion[6], motion[7], motion[8])).toBeCloseTo(naive.shortestTurn(i), 6);
    }
    // At a key the left side is the segment before, the right side the one after.
    expect(naive.angularSpeed(2, true)).toBeCloseTo(naive.turn(0), 12);
    expect(naive.angularSpeed(2)).toBeCloseTo(naive.turn(1), 12);
  });
});
