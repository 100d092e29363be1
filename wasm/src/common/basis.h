// Cubic segments in power form and the basis matrices that produce them (the lecture's p(s) = S M G).
// The compile step multiplies each method's geometry G by its basis matrix M once, so the sampler
// only evaluates c0 + s (c1 + s (c2 + s c3)): three multiply-adds per coordinate, whatever the method.
#pragma once
#include "common/vec3.h"

namespace kf {

// p(s) = c[0] + c[1] s + c[2] s^2 + c[3] s^3.
struct Cubic {
  Vec3 c[4];
};

// Row k holds the weights of the four geometry points in the coefficient of s^k.
struct BasisMatrix {
  double m[4][4];
};

// Hermite: geometry (p0, p1, d v0, d v1); rows from H0 = 2s^3-3s^2+1, H1 = -2s^3+3s^2, h0 = s^3-2s^2+s, h1 = s^3-s^2.
constexpr BasisMatrix kHermite{{{1, 0, 0, 0}, {0, 0, 1, 0}, {-3, 3, -2, -1}, {2, -2, 1, 1}}};

// Bernstein of degree 0..3 (index = degree): geometry = the control points (unused ones weigh 0).
constexpr BasisMatrix kBernstein[4] = {
    {{{1, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}}},
    {{{1, 0, 0, 0}, {-1, 1, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}}},
    {{{1, 0, 0, 0}, {-2, 2, 0, 0}, {1, -2, 1, 0}, {0, 0, 0, 0}}},
    {{{1, 0, 0, 0}, {-3, 3, 0, 0}, {3, -6, 3, 0}, {-1, 3, -3, 1}}},
};

// Uniform cubic B-spline: geometry (P_{i-1}, P_i, P_{i+1}, P_{i+2});
// rows from B0 = (1-s)^3/6, B1 = (3s^3-6s^2+4)/6, B2 = (-3s^3+3s^2+3s+1)/6, B3 = s^3/6.
constexpr BasisMatrix kBSpline{{{1.0 / 6, 4.0 / 6, 1.0 / 6, 0},
                                {-3.0 / 6, 0, 3.0 / 6, 0},
                                {3.0 / 6, -6.0 / 6, 3.0 / 6, 0},
                                {-1.0 / 6, 3.0 / 6, -3.0 / 6, 1.0 / 6}}};

inline Cubic applyBasis(const BasisMatrix& basis, const Vec3 geometry[4]) {
  Cubic out{};
  for (int k = 0; k < 4; ++k) {
    out.c[k] = basis.m[k][0] * geometry[0] + basis.m[k][1] * geometry[1] + basis.m[k][2] * geometry[2] +
               basis.m[k][3] * geometry[3];
  }
  return out;
}

// The same curve in a new parameter: q(s) = p(u0 + du s) (a Taylor shift). A Bezier group spans
// several key segments; this turns its cubic in the group's u into each segment's cubic in s.
inline Cubic reparametrize(const Cubic& p, double u0, double du) {
  const Vec3* a = p.c;
  Cubic q{};
  q.c[0] = a[0] + u0 * (a[1] + u0 * (a[2] + u0 * a[3]));
  q.c[1] = du * (a[1] + u0 * (2 * a[2] + u0 * (3 * a[3])));
  q.c[2] = (du * du) * (a[2] + u0 * (3 * a[3]));
  q.c[3] = (du * du * du) * a[3];
  return q;
}

inline Vec3 evaluate(const Cubic& p, double s) {
  return p.c[0] + s * (p.c[1] + s * (p.c[2] + s * p.c[3]));
}

}  // namespace kf
