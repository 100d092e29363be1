// Distances between a program's pose and a candidate's, in the tolerances' units.

const DEGREES = 180 / Math.PI;

/** The angle in degrees of the rotation from a to b (3x3, column-major): that of aᵀb, accurate near 0 and 180°. */
export function rotationAngleDeg(a: ArrayLike<number>, b: ArrayLike<number>): number {
  // (aᵀb)_ij = column i of a · column j of b.
  const m = (i: number, j: number): number => a[i * 3] * b[j * 3] + a[i * 3 + 1] * b[j * 3 + 1] + a[i * 3 + 2] * b[j * 3 + 2];
  const trace = m(0, 0) + m(1, 1) + m(2, 2);
  const sine2 = Math.hypot(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1));
  return Math.atan2(sine2, trace - 1) * DEGREES;
}

/**
 * How far a 3x3 (column-major) is from a rotation, as an angle in degrees: the largest entry of mᵀm − I and
 * |det m − 1|, read as radians. A scaled or mirrored matrix is no rotation however its axes point.
 */
export function rigidityErrorDeg(m: ArrayLike<number>): number {
  let worst = 0;
  for (let i = 0; i < 3; i++) {
    for (let j = i; j < 3; j++) {
      const dot = m[i * 3] * m[j * 3] + m[i * 3 + 1] * m[j * 3 + 1] + m[i * 3 + 2] * m[j * 3 + 2];
      worst = Math.max(worst, Math.abs(dot - (i === j ? 1 : 0)));
    }
  }
  const det = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[3] * (m[1] * m[8] - m[2] * m[7]) + m[6] * (m[1] * m[5] - m[2] * m[4]);
  return Math.max(worst, Math.abs(det - 1)) * DEGREES;
}

/** |a − b| for 3-vectors. */
export function distance3(a: ArrayLike<number>, b: ArrayLike<number>): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}
