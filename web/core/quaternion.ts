// Unit quaternions: the test for unit length, the documents' normalizer and the core's (which the reference shares).
import type { Quat } from './types';

/** How far |q| may be from 1 and still count as unit: above the 5e-6 that rounding to 6 digits can move it. */
export const UNIT_TOLERANCE = 1e-5;

/** True when `q` is unit length within UNIT_TOLERANCE. */
export function isUnitQuat(q: Quat): boolean {
  return Math.abs(Math.hypot(...q) - 1) <= UNIT_TOLERANCE;
}

/**
 * `q` scaled to unit length, for a document; a zero `q` is returned as a copy. Dividing by the largest
 * component first keeps full precision for tiny (subnormal) components, and hypot cannot overflow; the
 * division by the length (not a product with its inverse) keeps short decimals exact ([0, 0, 3, 4] gives
 * [0, 0, 0.6, 0.8]), which is what a person reads back from a saved file.
 */
export function normalizeQuat(q: Quat): Quat {
  const largest = Math.max(...q.map(Math.abs));
  if (largest === 0) return [...q];
  const scaled = q.map((c) => c / largest);
  const length = Math.hypot(...scaled);
  return [scaled[0] / length, scaled[1] / length, scaled[2] / length, scaled[3] / length];
}

/** The squared lengths the plain formula takes without under- or overflow. */
const PLAIN_MIN = 1e-280;
const PLAIN_MAX = 1e280;

/**
 * Writes a key's rotation `q` (finite, nonzero) scaled to unit length into `out`, as the core prepares
 * keys (normalizedKeyRotation in wasm/src/common/quat.h). In the normal range it is the plain formula,
 * bit for bit the core's (and gl-matrix's quat.normalize), so the core and the reference take the same
 * branches (Euler's gimbal test, the hemisphere of a 180° turn). A squared length that would under- or
 * overflow is first divided by the largest component, so any finite nonzero q keeps its direction.
 */
export function normalizeKeyRotation<T extends { [index: number]: number }>(out: T, q: ArrayLike<number>): T {
  const squared = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  if (squared >= PLAIN_MIN && squared <= PLAIN_MAX) return scaleInto(out, q[0], q[1], q[2], q[3], 1 / Math.sqrt(squared));
  const m = Math.max(Math.abs(q[0]), Math.abs(q[1]), Math.abs(q[2]), Math.abs(q[3]));
  // Divided, not scaled by 1 / m, which is infinite for a subnormal m.
  const x = q[0] / m, y = q[1] / m, z = q[2] / m, w = q[3] / m;
  return scaleInto(out, x, y, z, w, 1 / Math.sqrt(x * x + y * y + z * z + w * w));
}

function scaleInto<T extends { [index: number]: number }>(out: T, x: number, y: number, z: number, w: number, k: number): T {
  out[0] = x * k;
  out[1] = y * k;
  out[2] = z * k;
  out[3] = w * k;
  return out;
}
