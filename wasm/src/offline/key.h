// An authored key as it arrives over the C ABI: 11 doubles [time, px, py, pz, qx, qy, qz, qw, tension, continuity, bias].
#pragma once
#include "common/quat.h"
#include "common/vec3.h"

namespace kf {

struct RawKey {
  double time;
  Vec3 position;
  Quat rotation;  // any nonzero length; normalized by the compile step
  Vec3 tcb;       // Kochanek–Bartels tension, continuity, bias, each in [-1, 1]; read by the 'tcb' tangents only
};
static_assert(sizeof(RawKey) == 11 * sizeof(double), "RawKey must match the wire layout");

}  // namespace kf
