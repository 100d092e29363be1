/** The angle (radians, in [0, π]) of the rotation between unit quaternions a and b; q and −q are one rotation. */
export function rotationAngleBetween(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const sign = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] < 0 ? -1 : 1;
  let diff = 0;
  let sum = 0;
  for (let k = 0; k < 4; k++) {
    diff += (a[k] - sign * b[k]) ** 2;
    sum += (a[k] + sign * b[k]) ** 2;
  }
  // |a − b| = 2 sin(θ/4), |a + b| = 2 cos(θ/4): accurate for small angles too.
  return 4 * Math.atan2(Math.sqrt(diff), Math.sqrt(sum));
}

/** Negates q in place when it lies in the other hemisphere from `previous`, so that neighbouring keys turn the short way. */
export function alignHemisphere(q: number[], previous: ArrayLike<number> | null): number[] {
  if (previous && q[0] * previous[0] + q[1] * previous[1] + q[2] * previous[2] + q[3] * previous[3] < 0) {
    for (let k = 0; k < 4; k++) q[k] = -q[k];
  }
  return q;
}
