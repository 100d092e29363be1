// Four tracks per lane group in structure-of-arrays form: the batch's SIMD path (KF_SIMD builds only).
// Each lane's record rows are loaded whole and transposed, so lane k of every F4 is track k.
#pragma once
#if KF_SIMD
#include "batch/baked_track.h"
#include "batch/f4.h"
#include "batch/lane_kernels.h"

namespace kf {

struct SimdLanes {
  using F = F4;
  static constexpr int32_t kWidth = 4;

  static Lane4<F> row(const PoseRecord* const* records, Row row) {
    v128_t a = wasm_v128_load(records[0]->rows[row]), b = wasm_v128_load(records[1]->rows[row]);
    v128_t c = wasm_v128_load(records[2]->rows[row]), d = wasm_v128_load(records[3]->rows[row]);
    transpose(a, b, c, d);
    return {F4(a), F4(b), F4(c), F4(d)};
  }
  static F first(const PoseRecord* const* records, Row row) {
    return F4(wasm_f32x4_make(records[0]->rows[row][0], records[1]->rows[row][0], records[2]->rows[row][0],
                              records[3]->rows[row][0]));
  }
  static F lanes(const float* values) { return F4(wasm_v128_load(values)); }

  // Element-major lanes back to four column-major matrices: one transpose per column.
  static void storePose(const F* m, float* const* out) {
    for (int32_t column = 0; column < 4; ++column) {
      const F* e = m + 4 * column;
      v128_t a = e[0].v, b = e[1].v, c = e[2].v, d = e[3].v;
      transpose(a, b, c, d);
      wasm_v128_store(out[0] + 4 * column, a);
      wasm_v128_store(out[1] + 4 * column, b);
      wasm_v128_store(out[2] + 4 * column, c);
      wasm_v128_store(out[3] + 4 * column, d);
    }
  }
  static void storePosition(F x, F y, F z, float* const* out) {
    storeLane<0>(x, y, z, out[0]);
    storeLane<1>(x, y, z, out[1]);
    storeLane<2>(x, y, z, out[2]);
    storeLane<3>(x, y, z, out[3]);
  }

 private:
  template <int L>
  static void storeLane(F x, F y, F z, float* out) {
    out[0] = wasm_f32x4_extract_lane(x.v, L), out[1] = wasm_f32x4_extract_lane(y.v, L);
    out[2] = wasm_f32x4_extract_lane(z.v, L);
  }
};

}  // namespace kf
#endif
