import type { EulerOrder } from './types';

/** Any indexable array of numbers that can be written (number[], Float64Array, gl-matrix types). */
type Out3 = { [index: number]: number };
type Out4 = Out3;

const clamp1 = (x: number): number => Math.min(1, Math.max(-1, x));
/** Beyond this |sine| the middle angle is treated as ±90° (gimbal lock), as three.js does. */
const GIMBAL = 0.9999999;

/**
 * Euler angles (radians, in the order's own axis letters: out = [x, y, z]) of a unit quaternion,
 * exactly as three.js `Euler.setFromRotationMatrix(new Matrix4().makeRotationFromQuaternion(q), order)`.
 */
export function quatToEuler(out: Out3, q: ArrayLike<number>, order: EulerOrder): Out3 {
  const x = q[0], y = q[1], z = q[2], w = q[3];
  const x2 = x + x, y2 = y + y, z2 = z + z;
  const xx = x * x2, xy = x * y2, xz = x * z2;
  const yy = y * y2, yz = y * z2, zz = z * z2;
  const wx = w * x2, wy = w * y2, wz = w * z2;
  // Row-major names of the rotation matrix, as three.js's Euler code.
  const m11 = 1 - (yy + zz), m12 = xy - wz, m13 = xz + wy;
  const m21 = xy + wz, m22 = 1 - (xx + zz), m23 = yz - wx;
  const m31 = xz - wy, m32 = yz + wx, m33 = 1 - (xx + yy);
  let ex = 0, ey = 0, ez = 0;
  switch (order) {
    case 'XYZ':
      ey = Math.asin(clamp1(m13));
      if (Math.abs(m13) < GIMBAL) { ex = Math.atan2(-m23, m33); ez = Math.atan2(-m12, m11); }
      else { ex = Math.atan2(m32, m22); ez = 0; }
      break;
    case 'YXZ':
      ex = Math.asin(-clamp1(m23));
      if (Math.abs(m23) < GIMBAL) { ey = Math.atan2(m13, m33); ez = Math.atan2(m21, m22); }
      else { ey = Math.atan2(-m31, m11); ez = 0; }
      break;
    case 'ZXY':
      ex = Math.asin(clamp1(m32));
      if (Math.abs(m32) < GIMBAL) { ey = Math.atan2(-m31, m33); ez = Math.atan2(-m12, m22); }
      else { ey = 0; ez = Math.atan2(m21, m11); }
      break;
    case 'ZYX':
      ey = Math.asin(-clamp1(m31));
      if (Math.abs(m31) < GIMBAL) { ex = Math.atan2(m32, m33); ez = Math.atan2(m21, m11); }
      else { ex = 0; ez = Math.atan2(-m12, m22); }
      break;
    case 'YZX':
      ez = Math.asin(clamp1(m21));
      if (Math.abs(m21) < GIMBAL) { ex = Math.atan2(-m23, m22); ey = Math.atan2(-m31, m11); }
      else { ex = 0; ey = Math.atan2(m13, m33); }
      break;
    case 'XZY':
      ez = Math.asin(-clamp1(m12));
      if (Math.abs(m12) < GIMBAL) { ex = Math.atan2(m32, m22); ey = Math.atan2(m13, m11); }
      else { ex = Math.atan2(-m23, m33); ey = 0; }
      break;
  }
  out[0] = ex;
  out[1] = ey;
  out[2] = ez;
  return out;
}

/** The unit quaternion of Euler angles e = [x, y, z] in `order`, exactly as three.js `Quaternion.setFromEuler`. */
export function eulerToQuat(out: Out4, e: ArrayLike<number>, order: EulerOrder): Out4 {
  const c1 = Math.cos(e[0] / 2), c2 = Math.cos(e[1] / 2), c3 = Math.cos(e[2] / 2);
  const s1 = Math.sin(e[0] / 2), s2 = Math.sin(e[1] / 2), s3 = Math.sin(e[2] / 2);
  // The sign pattern of (x, y, z, w)'s second terms per order, from three.js.
  const [sx, sy, sz, sw] = EULER_SIGNS[order];
  out[0] = s1 * c2 * c3 + sx * c1 * s2 * s3;
  out[1] = c1 * s2 * c3 + sy * s1 * c2 * s3;
  out[2] = c1 * c2 * s3 + sz * s1 * s2 * c3;
  out[3] = c1 * c2 * c3 + sw * s1 * s2 * s3;
  return out;
}

const EULER_SIGNS: Record<EulerOrder, readonly [number, number, number, number]> = {
  XYZ: [1, -1, 1, -1],
  YXZ: [1, -1, -1, 1],
  ZXY: [-1, 1, 1, -1],
  ZYX: [-1, 1, -1, 1],
  YZX: [1, 1, -1, -1],
  XZY: [-1, -1, 1, 1],
};
