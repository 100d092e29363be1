// The batch's SIMD path: the sweep templates on four float lanes (F4). Empty without KF_SIMD.
#include "batch/batch_paths.h"

#if KF_SIMD
#include "batch/batch_sweep.h"
#include "batch/lanes_simd.h"

namespace kf {

int32_t sampleBatchSimd(Batch& batch, double time) { return sweepBatch<SimdLanes>(batch, time); }

void sampleCurveSimd(const BakedTrack& track, double t0, double t1, int32_t count, float* out3) {
  sweepCurve<SimdLanes>(track, t0, t1, count, out3);
}

void sinCosSimd(const float* x, int32_t count, float* sine, float* cosine) {
  int32_t i = 0;
  for (; i + 4 <= count; i += 4) {
    F4 s, c;
    sinCos(F4(wasm_v128_load(x + i)), s, c);
    wasm_v128_store(sine + i, s.v);
    wasm_v128_store(cosine + i, c.v);
  }
  sinCosScalar(x + i, count - i, sine + i, cosine + i);  // the tail: the same polynomial, bit for bit
}

}  // namespace kf
#endif
