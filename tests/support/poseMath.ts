/** Small readers of a column-major 4x4 pose, for assertions. */

/** The translation of pose `m`. */
export const translation = (m: ArrayLike<number>): [number, number, number] => [m[12], m[13], m[14]];

/** Largest |a_i - b_i| over the first `n` entries. */
export function maxDiff(a: ArrayLike<number>, b: ArrayLike<number>, n = Math.min(a.length, b.length)): number {
  let worst = 0;
  for (let i = 0; i < n; i++) worst = Math.max(worst, Math.abs(a[i] - b[i]));
  return worst;
}

/** Distance of the 3x3 rotation part of `m` from orthonormal (|RᵀR - I|, max entry) and its determinant. */
export function rotationHealth(m: ArrayLike<number>): { orthoError: number; det: number } {
  const c = [0, 4, 8].map((o) => [m[o], m[o + 1], m[o + 2]]);
  let orthoError = 0;
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      const dot = c[i][0] * c[j][0] + c[i][1] * c[j][1] + c[i][2] * c[j][2];
      orthoError = Math.max(orthoError, Math.abs(dot - (i === j ? 1 : 0)));
    }
  }
  const [a, b, d] = c;
  const det = a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0]) + a[2] * (b[0] * d[1] - b[1] * d[0]);
  return { orthoError, det };
}

/** The rotation angle (radians, in [0, π]) between the rotation parts of two poses. */
export function rotationAngleBetween(m: ArrayLike<number>, n: ArrayLike<number>): number {
  // trace(Mᵀ N) = 1 + 2 cos θ
  let trace = 0;
  for (const o of [0, 4, 8]) trace += m[o] * n[o] + m[o + 1] * n[o + 1] + m[o + 2] * n[o + 2];
  return Math.acos(Math.min(1, Math.max(-1, (trace - 1) / 2)));
}
