/**
 * Basis functions of the position methods, each writing its weights into `out` (no allocation).
 * The weights of every basis sum to 1 (Hermite's tangent weights excepted: they multiply velocities).
 */

/** Any indexable array of numbers that can be written. */
export type Weights = { [index: number]: number };

/** Cubic Hermite weights at s: out = [H0, H1, h0, h1] for p_i, p_{i+1}, d·v_i, d·v_{i+1}. */
export function hermiteBasis<T extends Weights>(out: T, s: number): T {
  const s2 = s * s;
  const s3 = s2 * s;
  out[0] = 2 * s3 - 3 * s2 + 1;
  out[1] = -2 * s3 + 3 * s2;
  out[2] = s3 - 2 * s2 + s;
  out[3] = s3 - s2;
  return out;
}

/** Bernstein weights of degree 1, 2 or 3 at u: out[k] = C(m,k)(1-u)^(m-k) u^k. (The slides' (t-1)^3 is a sign error.) */
export function bernsteinBasis<T extends Weights>(out: T, degree: number, u: number): T {
  const v = 1 - u;
  if (degree === 1) {
    out[0] = v;
    out[1] = u;
  } else if (degree === 2) {
    out[0] = v * v;
    out[1] = 2 * v * u;
    out[2] = u * u;
  } else {
    out[0] = v * v * v;
    out[1] = 3 * v * v * u;
    out[2] = 3 * v * u * u;
    out[3] = u * u * u;
  }
  return out;
}

/** Uniform cubic B-spline weights at s for P_{i-1}, P_i, P_{i+1}, P_{i+2}. */
export function bsplineBasis<T extends Weights>(out: T, s: number): T {
  const s2 = s * s;
  const s3 = s2 * s;
  const v = 1 - s;
  out[0] = (v * v * v) / 6;
  out[1] = (3 * s3 - 6 * s2 + 4) / 6;
  out[2] = (-3 * s3 + 3 * s2 + 3 * s + 1) / 6;
  out[3] = s3 / 6;
  return out;
}
