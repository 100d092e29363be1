// One track per lane, plain float: the batch's scalar path (every build has it).
#pragma once
#include "batch/baked_track.h"
#include "batch/lane_kernels.h"

namespace kf {

struct ScalarLanes {
  using F = float;
  static constexpr int32_t kWidth = 1;

  static Lane4<F> row(const PoseRecord* const* records, Row row) {
    const float* r = records[0]->rows[row];
    return {r[0], r[1], r[2], r[3]};
  }
  static F first(const PoseRecord* const* records, Row row) { return records[0]->rows[row][0]; }
  static F lanes(const float* values) { return values[0]; }
  static void storePose(const F* m, float* const* out) {
    for (int32_t k = 0; k < 16; ++k) out[0][k] = m[k];
  }
  static void storePosition(F x, F y, F z, float* const* out) {
    out[0][0] = x, out[0][1] = y, out[0][2] = z;
  }
};

}  // namespace kf
