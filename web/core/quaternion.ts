// Unit quaternions for documents: the test for unit length and a normalizer that keeps tiny components exact.
import type { Quat } from './types';

/** How far |q| may be from 1 and still count as unit: above the 5e-6 that rounding to 6 digits can move it. */
export const UNIT_TOLERANCE = 1e-5;

/** True when `q` is unit length within UNIT_TOLERANCE. */
export function isUnitQuat(q: Quat): boolean {
  return Math.abs(Math.hypot(...q) - 1) <= UNIT_TOLERANCE;
}

/**
 * `q` scaled to unit length; a zero `q` is returned as a copy. Dividing by the largest component
 * first keeps full precision for tiny (subnormal) components, and hypot cannot overflow.
 */
export function normalizeQuat(q: Quat): Quat {
  const largest = Math.max(...q.map(Math.abs));
  if (largest === 0) return [...q];
  const scaled = q.map((c) => c / largest);
  const length = Math.hypot(...scaled);
  return [scaled[0] / length, scaled[1] / length, scaled[2] / length, scaled[3] / length];
}
