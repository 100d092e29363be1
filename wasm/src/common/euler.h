// Euler angles as three.js computes them, so the core and the app agree on every branch.
#pragma once
#include <cstdint>

#include "common/methods.h"
#include "common/quat.h"
#include "common/vec3.h"

namespace kf {

// Angles (x, y, z in radians) of a column-major rotation matrix, as three.js Euler.setFromRotationMatrix.
Vec3 eulerFromMatrix(const double* te, EulerOrder order);

// Angles of a unit quaternion, as three.js Euler.setFromQuaternion (through the rotation matrix).
Vec3 eulerFromQuat(Quat q, EulerOrder order);

// three.js Quaternion.setFromEuler forms (x, y, z, w) from eight products of the half angles' sines and cosines
// as A + sign B; only the signs depend on the order (in EulerOrder's order). The batch's records carry them.
constexpr double kEulerSigns[int32_t(EulerOrder::Count)][4] = {
    {1, -1, 1, -1}, {1, -1, -1, 1}, {-1, 1, 1, -1}, {-1, 1, -1, 1}, {1, 1, -1, -1}, {-1, -1, 1, 1},
};

// Unit quaternion of angles, as three.js Quaternion.setFromEuler. `order` is a valid order (not Count).
Quat quatFromEuler(Vec3 angles, EulerOrder order);

}  // namespace kf
