// The batch's scalar path: the sweep templates on one float lane.
#include "batch/batch_paths.h"
#include "batch/batch_sweep.h"
#include "batch/lanes_scalar.h"

namespace kf {

int32_t sampleBatchScalar(Batch& batch, double time) { return sweepBatch<ScalarLanes>(batch, time); }

void sampleCurveScalar(const BakedTrack& track, double t0, double t1, int32_t count, float* out3) {
  sweepCurve<ScalarLanes>(track, t0, t1, count, out3);
}

void sinCosScalar(const float* x, int32_t count, float* sine, float* cosine) {
  for (int32_t i = 0; i < count; ++i) sinCos(x[i], sine[i], cosine[i]);
}

}  // namespace kf
