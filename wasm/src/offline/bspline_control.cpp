// B-spline control points: the keys themselves (approximating) or the points whose uniform cubic
// B-spline passes through the keys (interpolating), plus the phantom ends that make both end keys reached.
#include "offline/compile_steps.h"

namespace kf {
namespace {

// Solves C_{i-1} + 4 C_i + C_{i+1} = 6 P_i for 1 <= i <= n-2 with C_0 = P_0, C_{n-1} = P_{n-1}
// (the Thomas algorithm, O(n); the system is diagonally dominant, so no pivoting). C holds P on entry.
void solveInterpolating(Vec3* C, int32_t n, double* upper) {
  upper[0] = 0;  // row 0 is the identity row C_0 = P_0
  for (int32_t i = 1; i < n - 1; ++i) {
    upper[i] = 1 / (4 - upper[i - 1]);
    C[i] = upper[i] * (6 * C[i] - C[i - 1]);
  }
  for (int32_t i = n - 2; i >= 1; --i) C[i] = C[i] - upper[i] * C[i + 1];
}

}  // namespace

void bsplineControlPoints(const RawKey* keys, int32_t keyCount, bool interpolating, Vec3* out, double* scratch) {
  const int32_t n = keyCount;
  Vec3* C = out + 1;
  for (int32_t i = 0; i < n; ++i) C[i] = keys[i].position;
  if (n < 2) return;
  if (interpolating && n > 2) solveInterpolating(C, n, scratch);
  C[-1] = 2 * C[0] - C[1];
  C[n] = 2 * C[n - 1] - C[n - 2];
}

}  // namespace kf
