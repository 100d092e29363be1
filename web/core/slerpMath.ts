// Slerp and the rotation vector in double: the reference's (ReferenceTrack.ts re-exports them) and squad's.
import { quat, vec3, vec4 } from 'gl-matrix';
import { v4 } from './float64';

/**
 * The rotation vector (axis × angle) of unit quaternion q, accurate for small angles too. `shortest`
 * takes q or -q, whichever turns less (angle in [0, π]); otherwise q's own way (the slerp path's,
 * where a 180° turn has w = 0 up to rounding).
 */
export function rotationVector(out: vec3, q: ArrayLike<number>, shortest = true): vec3 {
  const sign = shortest && q[3] < 0 ? -1 : 1;
  const sine = Math.hypot(q[0], q[1], q[2]);
  const angle = 2 * Math.atan2(sine, sign * q[3]);
  // angle / sine → 2 / w as the angle → 0.
  const k = sine > 1e-12 ? (sign * angle) / sine : 2 / (sign * q[3]);
  return vec3.set(out, k * q[0], k * q[1], k * q[2]);
}

/** sin(x)/x, accurate near 0. */
export function sinc(x: number): number {
  if (Math.abs(x) < 1e-3) {
    const x2 = x * x;
    return 1 - x2 / 6 + (x2 * x2) / 120;
  }
  return Math.sin(x) / x;
}

/**
 * Spherical linear interpolation along the shorter arc (b is negated when a·b < 0). The angle comes
 * from atan2 of |b-a| and |b+a| and the weights through sinc, so equal and nearly equal
 * quaternions need no special case.
 */
export function slerpShortest(out: quat, a: quat, bIn: quat, s: number): quat {
  return slerpArc(out, a, quat.dot(a, bIn) < 0 ? vec4.negate(v4(), bIn) : bIn, s);
}

/** Spherical linear interpolation from a to b along the great arc between them as given (the long way when a·b < 0). */
export function slerpArc(out: quat, a: quat, b: quat, s: number): quat {
  const diff = vec4.distance(b, a);
  const sum = vec4.length(vec4.add(v4(), b, a));
  const theta = 2 * Math.atan2(diff, sum);
  const denom = sinc(theta);
  const wa = ((1 - s) * sinc((1 - s) * theta)) / denom;
  const wb = (s * sinc(s * theta)) / denom;
  quat.scale(out, a, wa);
  vec4.scaleAndAdd(out, out, b, wb);
  return quat.normalize(out, out);
}
