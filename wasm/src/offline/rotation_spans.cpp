// Each orientation method's per-segment data, so sampling needs no per-key lookups or fix-ups.
#include "offline/compile_steps.h"

#include "common/euler.h"

namespace kf {
namespace {

void steps(const Quat* rotations, int32_t n, Segment* segments) {
  for (int32_t i = 0; i < n - 1; ++i) segments[i].rotation.step = rotations[i];
}

// Each key's angles are computed once and shared by the two segments it bounds.
void eulerSpans(const Quat* rotations, int32_t n, EulerOrder order, Segment* segments) {
  Vec3 angles = eulerFromQuat(rotations[0], order);
  for (int32_t i = 0; i < n - 1; ++i) {
    const Vec3 next = eulerFromQuat(rotations[i + 1], order);
    segments[i].rotation.euler = {angles, next};
    angles = next;
  }
}

void slerpSpans(const Quat* rotations, int32_t n, Segment* segments) {
  for (int32_t i = 0; i < n - 1; ++i) segments[i].rotation.slerp = makeSlerpSpan(rotations[i], rotations[i + 1]);
}

}  // namespace

void buildRotationSpans(const Quat* rotations, int32_t keyCount, Methods methods, Segment* segments) {
  if (keyCount < 2) return;
  switch (methods.orientation) {
    case OrientationMethod::Euler: eulerSpans(rotations, keyCount, methods.eulerOrder, segments); break;
    case OrientationMethod::Slerp: slerpSpans(rotations, keyCount, segments); break;
    case OrientationMethod::Squad: buildSquadSpans(rotations, keyCount, segments); break;
    case OrientationMethod::None:
    case OrientationMethod::Count: steps(rotations, keyCount, segments); break;
  }
}

}  // namespace kf
