// An authored key as it arrives over the C ABI: 8 doubles [time, px, py, pz, qx, qy, qz, qw].
#pragma once
#include "common/quat.h"
#include "common/vec3.h"

namespace kf {

struct RawKey {
  double time;
  Vec3 position;
  Quat rotation;  // any nonzero length; normalized by the compile step
};
static_assert(sizeof(RawKey) == 8 * sizeof(double), "RawKey must match the wire layout");

}  // namespace kf
