// Spherical linear interpolation with weights that stay exact as the angle goes to zero.
#pragma once
#include <cmath>

#include "common/quat.h"

namespace kf {

// sin(x)/x; the Taylor series near 0, where the quotient loses precision (and is 0/0 at 0).
inline double sinc(double x) {
  if (std::fabs(x) < 1e-3) {
    const double x2 = x * x;
    return 1 - x2 / 6 + x2 * x2 / 120;
  }
  return std::sin(x) / x;
}

// A segment's slerp data, precomputed at compile time: b is already on a's hemisphere.
struct SlerpSpan {
  Quat a, b;
  double theta;         // the 4D angle between a and b
  double invSincTheta;  // 1 / sinc(theta)
};

inline SlerpSpan makeSlerpSpan(Quat a, Quat b) {
  if (dot(a, b) < 0) b = -1.0 * b;  // the shorter way round
  // 2 atan2(|b-a|, |b+a|) is accurate for nearly equal quaternions, where acos(dot) is not.
  const double theta = 2 * std::atan2(length(b - a), length(b + a));
  return {a, b, theta, 1 / sinc(theta)};
}

// wa = sin((1-s) theta) / sin(theta), wb = sin(s theta) / sin(theta), written with sinc so theta = 0 gives (1-s, s).
inline Quat slerp(const SlerpSpan& span, double s) {
  const double wa = (1 - s) * sinc((1 - s) * span.theta) * span.invSincTheta;
  const double wb = s * sinc(s * span.theta) * span.invSincTheta;
  return normalized(wa * span.a + wb * span.b);
}

}  // namespace kf
