// Mirrors three.js r187 Euler.setFromRotationMatrix and Quaternion.setFromEuler element for element:
// the same expressions give bit-identical matrix elements, so both sides take the same gimbal branch.
#include "common/euler.h"

#include <cmath>

namespace kf {
namespace {

// Below this |sine| of the middle angle three.js solves the outer angles separately; above it, gimbal lock.
constexpr double kGimbalLimit = 0.9999999;

double clampUnit(double v) { return std::fmax(-1.0, std::fmin(1.0, v)); }

}  // namespace

Vec3 eulerFromMatrix(const double* te, EulerOrder order) {
  const double m11 = te[0], m12 = te[4], m13 = te[8];
  const double m21 = te[1], m22 = te[5], m23 = te[9];
  const double m31 = te[2], m32 = te[6], m33 = te[10];
  Vec3 e{0, 0, 0};
  switch (order) {
    case EulerOrder::XYZ:
      e.y = std::asin(clampUnit(m13));
      if (std::fabs(m13) < kGimbalLimit) { e.x = std::atan2(-m23, m33); e.z = std::atan2(-m12, m11); }
      else { e.x = std::atan2(m32, m22); e.z = 0; }
      break;
    case EulerOrder::YXZ:
      e.x = std::asin(-clampUnit(m23));
      if (std::fabs(m23) < kGimbalLimit) { e.y = std::atan2(m13, m33); e.z = std::atan2(m21, m22); }
      else { e.y = std::atan2(-m31, m11); e.z = 0; }
      break;
    case EulerOrder::ZXY:
      e.x = std::asin(clampUnit(m32));
      if (std::fabs(m32) < kGimbalLimit) { e.y = std::atan2(-m31, m33); e.z = std::atan2(-m12, m22); }
      else { e.y = 0; e.z = std::atan2(m21, m11); }
      break;
    case EulerOrder::ZYX:
      e.y = std::asin(-clampUnit(m31));
      if (std::fabs(m31) < kGimbalLimit) { e.x = std::atan2(m32, m33); e.z = std::atan2(m21, m11); }
      else { e.x = 0; e.z = std::atan2(-m12, m22); }
      break;
    case EulerOrder::YZX:
      e.z = std::asin(clampUnit(m21));
      if (std::fabs(m21) < kGimbalLimit) { e.x = std::atan2(-m23, m22); e.y = std::atan2(-m31, m11); }
      else { e.x = 0; e.y = std::atan2(m13, m33); }
      break;
    case EulerOrder::XZY:
    case EulerOrder::Count:  // unreachable: the compile step refuses unknown orders
      e.z = std::asin(-clampUnit(m12));
      if (std::fabs(m12) < kGimbalLimit) { e.x = std::atan2(m32, m22); e.y = std::atan2(m13, m11); }
      else { e.x = std::atan2(-m23, m33); e.y = 0; }
      break;
  }
  return e;
}

Vec3 eulerFromQuat(Quat q, EulerOrder order) {
  double te[16];
  composePose(q, Vec3{0, 0, 0}, te);
  return eulerFromMatrix(te, order);
}

Quat quatFromEuler(Vec3 angles, EulerOrder order) {
  const double c1 = std::cos(angles.x / 2), c2 = std::cos(angles.y / 2), c3 = std::cos(angles.z / 2);
  const double s1 = std::sin(angles.x / 2), s2 = std::sin(angles.y / 2), s3 = std::sin(angles.z / 2);
  // A + sign B: a product with ±1 is exact and a + (-b) is a - b, so this is three.js's expression to the bit.
  const double* sign = kEulerSigns[int32_t(order)];
  return {s1 * c2 * c3 + sign[0] * (c1 * s2 * s3), c1 * s2 * c3 + sign[1] * (s1 * c2 * s3),
          c1 * c2 * s3 + sign[2] * (s1 * s2 * c3), c1 * c2 * c3 + sign[3] * (s1 * s2 * s3)};
}

}  // namespace kf
