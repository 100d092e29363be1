/**
 * Basis functions of the position methods and their derivatives, each writing its weights into
 * `out` (no allocation). `derivative` 0 gives the weights, 1 and 2 their first and second
 * derivatives with respect to the local parameter. The weights of every basis sum to 1 (Hermite's
 * tangent weights excepted: they multiply velocities); the derivatives' weights sum to 0.
 */

/** Any indexable array of numbers that can be written. */
export type Weights = { [index: number]: number };
export type Derivative = 0 | 1 | 2;

/** Cubic Hermite weights at s: out = [H0, H1, h0, h1] for p_i, p_{i+1}, d·v_i, d·v_{i+1}. */
export function hermiteBasis<T extends Weights>(out: T, s: number, derivative: Derivative = 0): T {
  const s2 = s * s;
  const s3 = s2 * s;
  if (derivative === 0) {
    out[0] = 2 * s3 - 3 * s2 + 1;
    out[1] = -2 * s3 + 3 * s2;
    out[2] = s3 - 2 * s2 + s;
    out[3] = s3 - s2;
  } else if (derivative === 1) {
    out[0] = 6 * s2 - 6 * s;
    out[1] = -6 * s2 + 6 * s;
    out[2] = 3 * s2 - 4 * s + 1;
    out[3] = 3 * s2 - 2 * s;
  } else {
    out[0] = 12 * s - 6;
    out[1] = -12 * s + 6;
    out[2] = 6 * s - 4;
    out[3] = 6 * s - 2;
  }
  return out;
}

/** Bernstein weights of degree 1, 2 or 3 at u: out[k] = C(m,k)(1-u)^(m-k) u^k. (The slides' (t-1)^3 is a sign error.) */
export function bernsteinBasis<T extends Weights>(out: T, degree: number, u: number, derivative: Derivative = 0): T {
  const v = 1 - u;
  if (degree === 1) {
    out[0] = derivative === 0 ? v : derivative === 1 ? -1 : 0;
    out[1] = derivative === 0 ? u : derivative === 1 ? 1 : 0;
  } else if (degree === 2) {
    if (derivative === 0) { out[0] = v * v; out[1] = 2 * v * u; out[2] = u * u; }
    else if (derivative === 1) { out[0] = -2 * v; out[1] = 2 * (v - u); out[2] = 2 * u; }
    else { out[0] = 2; out[1] = -4; out[2] = 2; }
  } else if (derivative === 0) {
    out[0] = v * v * v;
    out[1] = 3 * v * v * u;
    out[2] = 3 * v * u * u;
    out[3] = u * u * u;
  } else if (derivative === 1) {
    out[0] = -3 * v * v;
    out[1] = 3 * v * v - 6 * u * v;
    out[2] = 6 * u * v - 3 * u * u;
    out[3] = 3 * u * u;
  } else {
    out[0] = 6 * v;
    out[1] = 6 * u - 12 * v;
    out[2] = 6 * v - 12 * u;
    out[3] = 6 * u;
  }
  return out;
}

/** Uniform cubic B-spline weights at s for P_{i-1}, P_i, P_{i+1}, P_{i+2}. */
export function bsplineBasis<T extends Weights>(out: T, s: number, derivative: Derivative = 0): T {
  const s2 = s * s;
  const v = 1 - s;
  if (derivative === 0) {
    const s3 = s2 * s;
    out[0] = (v * v * v) / 6;
    out[1] = (3 * s3 - 6 * s2 + 4) / 6;
    out[2] = (-3 * s3 + 3 * s2 + 3 * s + 1) / 6;
    out[3] = s3 / 6;
  } else if (derivative === 1) {
    out[0] = -(v * v) / 2;
    out[1] = 1.5 * s2 - 2 * s;
    out[2] = -1.5 * s2 + s + 0.5;
    out[3] = s2 / 2;
  } else {
    out[0] = v;
    out[1] = 3 * s - 2;
    out[2] = -3 * s + 1;
    out[3] = s;
  }
  return out;
}
