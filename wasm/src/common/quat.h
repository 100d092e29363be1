// Quaternions (x, y, z, w as three.js) and the pose matrix built from one.
#pragma once
#include <cmath>

#include "common/vec3.h"

namespace kf {

struct Quat {
  double x, y, z, w;
};

inline Quat operator+(Quat a, Quat b) { return {a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w}; }
inline Quat operator-(Quat a, Quat b) { return {a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w}; }
inline Quat operator*(double k, Quat a) { return {k * a.x, k * a.y, k * a.z, k * a.w}; }
inline double dot(Quat a, Quat b) { return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w; }
inline double length(Quat a) { return std::sqrt(dot(a, a)); }
inline Quat normalized(Quat a) { return (1.0 / length(a)) * a; }
inline Quat conjugate(Quat a) { return {-a.x, -a.y, -a.z, a.w}; }

// Hamilton product a b (x, y, z, w as three.js): b's turn first, then a's.
inline Quat multiply(Quat a, Quat b) {
  return {a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y, a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w, a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
}

// Normalizes a key's rotation. In the normal range this is bit for bit the TS reference's (gl-matrix)
// formula, so both derive identical matrix elements and take the same Euler branches. A squared length
// that under- or overflows is first divided by the largest component, so any finite nonzero q works (a
// division, not a product with 1 / big, which is infinite for a subnormal big).
inline Quat normalizedKeyRotation(Quat a) {
  const double squared = dot(a, a);
  if (squared >= 1e-280 && squared <= 1e280) return normalized(a);
  const double big = std::fmax(std::fmax(std::fabs(a.x), std::fabs(a.y)), std::fmax(std::fabs(a.z), std::fabs(a.w)));
  return normalized(Quat{a.x / big, a.y / big, a.z / big, a.w / big});
}

// Column-major 4x4 of rotation q then translation p, exactly as three.js Matrix4.compose with scale 1.
inline void composePose(Quat q, Vec3 p, double* te) {
  const double x2 = q.x + q.x, y2 = q.y + q.y, z2 = q.z + q.z;
  const double xx = q.x * x2, xy = q.x * y2, xz = q.x * z2;
  const double yy = q.y * y2, yz = q.y * z2, zz = q.z * z2;
  const double wx = q.w * x2, wy = q.w * y2, wz = q.w * z2;
  te[0] = 1 - (yy + zz), te[1] = xy + wz, te[2] = xz - wy, te[3] = 0;
  te[4] = xy - wz, te[5] = 1 - (xx + zz), te[6] = yz + wx, te[7] = 0;
  te[8] = xz + wy, te[9] = yz - wx, te[10] = 1 - (xx + yy), te[11] = 0;
  te[12] = p.x, te[13] = p.y, te[14] = p.z, te[15] = 1;
}

// The model's front (+Z, as three.js lookAt) turned by q: the third column of its rotation matrix.
inline Vec3 forwardAxis(Quat q) {
  double te[16];
  composePose(q, Vec3{0, 0, 0}, te);
  return {te[8], te[9], te[10]};
}

}  // namespace kf
