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

}  // namespace kf
