// Euler angles as three.js computes them, so the core and the app agree on every branch.
#pragma once
#include "common/methods.h"
#include "common/quat.h"
#include "common/vec3.h"

namespace kf {

// Angles (x, y, z in radians) of a column-major rotation matrix, as three.js Euler.setFromRotationMatrix.
Vec3 eulerFromMatrix(const double* te, EulerOrder order);

// Angles of a unit quaternion, as three.js Euler.setFromQuaternion (through the rotation matrix).
Vec3 eulerFromQuat(Quat q, EulerOrder order);

// Unit quaternion of angles, as three.js Quaternion.setFromEuler.
Quat quatFromEuler(Vec3 angles, EulerOrder order);

}  // namespace kf
