// sin and cos as polynomials for the batch sampler, one template for float and F4 lanes. libm's sinf/cosf
// cost about half the scalar batch time, and the batch only needs |x| <= pi/2: slerp's s*theta lies in
// [0, pi/2] (theta <= pi/2 once b is on a's hemisphere), Euler's half angles in [-pi/2, pi/2] (three.js
// angles lie in [-pi, pi]). No range reduction, so no branches.
//
// Coefficients: Remez (minimax) fits of sin(x)/x and cos(x) in x^2 on |x| <= pi/2 + 0.002 (a margin for
// angles rounded to float), then rounded to float; sin keeps x^1 = 1 and cos keeps x^0 = 1, so both are
// exact at 0. Error bound on that range: |poly - sin|, |poly - cos| <= 3.2e-8 in exact arithmetic and
// <= 2.0e-7 evaluated in float (a few float ulps of 1). tests/unit/batch-trig.test.ts checks both against Math.*.
#pragma once
#include <cmath>

namespace kf {

// sin(x) / x and cos(x) as polynomials in x^2, constant term first.
constexpr float kSinOverX[5] = {1.0f, -0.166666478f, 0.00833289698f, -0.000198006950f, 2.59007925e-6f};
constexpr float kCos[6] = {1.0f, -0.5f, 0.0416666344f, -0.00138883572f, 2.47599528e-5f, -2.60477577e-7f};

// c[0] + x2 (c[1] + x2 (c[2] + ...)), unrolled by the compiler.
template <class F, int N>
inline F horner(F x2, const float (&c)[N]) {
  F sum = c[N - 1];
  for (int k = N - 2; k >= 0; --k) sum = sum * x2 + c[k];
  return sum;
}

template <class F>
inline void sinCos(F x, F& sine, F& cosine) {
  const F x2 = x * x;
  sine = x * horner(x2, kSinOverX);
  cosine = horner(x2, kCos);
}

// sin and cos for |x| <= pi (squad's inner arc, whose ends are not put on one hemisphere): of x/2, then doubled.
template <class F>
inline void sinCosWide(F x, F& sine, F& cosine) {
  F s, c;
  sinCos(0.5f * x, s, c);
  sine = 2.0f * (s * c);
  cosine = c * c - s * s;
}

// sin(x) / x, |x| <= pi/2.
template <class F>
inline F sinOverX(F x) {
  return horner(x * x, kSinOverX);
}

// The float lanes' counterparts of std::sqrt and of a comparison (F4's are in f4.h): the same IEEE operations.
inline float laneSqrt(float x) { return std::sqrt(x); }
inline float above(float x, float edge) { return x > edge ? 1.0f : 0.0f; }
inline float laneMax(float x, float floor) { return x > floor ? x : floor; }

// atan(z) for 0 <= z <= tan(3 pi/8) (squad's half outer angle, see squadQuat; larger z stay finite): Cephes' atanf, branch-free. Past
// tan(pi/8) the identity atan z = pi/4 + atan((z - 1)/(z + 1)) brings the argument to |x| <= tan(pi/8), where
// x + x^3 P(x^2) is within 1.9e-7 relative (Cephes' figure); the reduction adds a few float ulps of pi/4.
constexpr float kAtan[4] = {-0.333329491539f, 0.199777106478f, -0.138776856032f, 0.0805374449538f};

template <class F>
inline F atanReduced(F z) {
  const F k = above(z, 0.414213562f);
  const F x = (z - k) / (1.0f + k * z);
  const F x2 = x * x;
  return k * 0.785398163f + (x + x * x2 * horner(x2, kAtan));
}

}  // namespace kf
