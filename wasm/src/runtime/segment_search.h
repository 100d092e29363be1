// Which span of a time line holds t: one bisection for the track's key times and the batch's records.
#pragma once
#include <cstdint>

#include "runtime/track.h"

namespace kf {

// The last i in [lo, hi) with lowerAt(i) <= t, given lowerAt(lo) <= t < lowerAt(hi) and the bounds ascending.
// lowerAt(hi) itself is never read, so hi may stand for an end at +inf. `lowerAt` inlines: no call per step.
template <class LowerAt>
inline int32_t lastAtOrBefore(int32_t lo, int32_t hi, double t, LowerAt lowerAt) {
  while (hi - lo > 1) {
    const int32_t mid = lo + (hi - lo) / 2;
    if (lowerAt(mid) <= t) lo = mid;
    else hi = mid;
  }
  return lo;
}

// The segment of `track` holding t, for times[0] <= t < times[keyCount - 1].
inline int32_t segmentIndex(const Track& track, double t) {
  const double* times = track.times;
  return lastAtOrBefore(0, track.keyCount - 1, t, [times](int32_t i) { return times[i]; });
}

}  // namespace kf
