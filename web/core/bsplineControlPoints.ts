import { vec3 } from 'gl-matrix';
import { v3 } from './float64';

/**
 * Control points C_0..C_{n-1} of the uniform cubic B-spline that passes through `points`, with the
 * phantom rule C_{-1} = 2C_0 - C_1 and C_n = 2C_{n-1} - C_{n-2} (natural ends): C_0 = P_0,
 * C_{n-1} = P_{n-1} and C_{i-1} + 4C_i + C_{i+1} = 6P_i inside, solved by the Thomas algorithm.
 */
export function solveInterpolatingBSpline(points: readonly vec3[]): vec3[] {
  const n = points.length;
  const c = points.map((p) => vec3.copy(v3(), p));
  if (n <= 2) return c;
  // Unknowns C_1..C_{n-2}: rows (1, 4, 1), right side 6P_i with the known ends moved over.
  const m = n - 2;
  const cp = new Float64Array(m); // modified super-diagonal
  const rhs = Array.from({ length: m }, (_, k) => vec3.scale(v3(), points[k + 1], 6));
  vec3.sub(rhs[0], rhs[0], points[0]);
  vec3.sub(rhs[m - 1], rhs[m - 1], points[n - 1]);
  cp[0] = 1 / 4;
  vec3.scale(rhs[0], rhs[0], 1 / 4);
  for (let k = 1; k < m; k++) {
    const denom = 4 - cp[k - 1];
    cp[k] = 1 / denom;
    vec3.scaleAndAdd(rhs[k], rhs[k], rhs[k - 1], -1);
    vec3.scale(rhs[k], rhs[k], 1 / denom);
  }
  for (let k = m - 2; k >= 0; k--) vec3.scaleAndAdd(rhs[k], rhs[k], rhs[k + 1], -cp[k]);
  for (let k = 0; k < m; k++) c[k + 1] = rhs[k];
  return c;
}

/** [P_{-1}, P_0, …, P_{n-1}, P_n] with P_{-1} = 2P_0 - P_1 and P_n = 2P_{n-1} - P_{n-2}; one point alone is repeated. */
export function bsplineWithPhantoms(points: readonly vec3[]): vec3[] {
  const n = points.length;
  if (n === 1) return [points[0], points[0], points[0]];
  const phantom = (a: vec3, b: vec3): vec3 => vec3.sub(v3(), vec3.scale(v3(), a, 2), b);
  return [phantom(points[0], points[1]), ...points, phantom(points[n - 1], points[n - 2])];
}
