// The times a curve is sampled at: kf_track_sample_curve and kf_batch_sample_curve give the same points.
#pragma once
#include <cstdint>

namespace kf {

// Time k of `count` even steps from t0 to t1. The ends are t0 and t1 exactly, so the curve's ends are the
// poses' positions there.
inline double curveSampleTime(double t0, double t1, int32_t k, int32_t count) {
  return k == 0 ? t0 : k == count - 1 ? t1 : t0 + (t1 - t0) * (double(k) / double(count - 1));
}

}  // namespace kf
