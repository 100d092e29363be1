// The runtime track: the layout the sampler reads (built by offline/track_builder.h), nothing else.
#pragma once
#include <cstdint>

#include "common/basis.h"
#include "common/methods.h"
#include "common/quat.h"
#include "common/slerp.h"
#include "common/squad.h"
#include "common/vec3.h"
#include "runtime/time_warp.h"

namespace kf {

// Euler angles of a segment's two keys (interpolated linearly, not unwrapped, as the lecture shows).
struct EulerSpan {
  Vec3 a, b;
};

// What a segment's orientation method needs; which member is live is the track's orientation method.
union RotationSpan {
  Quat step;  // 'none': the first key's rotation holds over the whole segment
  EulerSpan euler;
  SlerpSpan slerp;
  SquadSpan squad;
};

// One key interval [t_i, t_{i+1}).
struct Segment {
  Cubic position;  // in the local s = (t - t_i) / duration
  RotationSpan rotation;
  double duration;  // t_{i+1} - t_i, > 0
};

// One allocation: this header, then keyCount times, then keyCount - 1 segments; the time warp is a block of its own.
struct Track {
  int32_t keyCount;
  Methods methods;
  double firstPose[16];  // the pose before (and, with one key, at any time after) the first key
  double lastPose[16];   // the pose at and after the last key
  const double* times;
  const Segment* segments;
  const TimeWarp* warp;  // nullptr when the timing is the keys' own
};

}  // namespace kf
