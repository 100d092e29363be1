// The batch's two sampling paths, each compiled in its own file: scalar (every build) and SIMD (KF_SIMD).
#pragma once
#include <cstdint>

#include "batch/batch.h"

namespace kf {

// True where this build has the SIMD path.
#if KF_SIMD
constexpr bool kHasSimdPath = true;
#else
constexpr bool kHasSimdPath = false;
#endif

int32_t sampleBatchScalar(Batch& batch, double time);
void sampleCurveScalar(const BakedTrack& track, double t0, double t1, int32_t count, float* out3);
// Polynomial sin/cos of count floats (for the error-bound tests).
void sinCosScalar(const float* x, int32_t count, float* sine, float* cosine);

#if KF_SIMD
int32_t sampleBatchSimd(Batch& batch, double time);
void sampleCurveSimd(const BakedTrack& track, double t0, double t1, int32_t count, float* out3);
void sinCosSimd(const float* x, int32_t count, float* sine, float* cosine);
#endif

}  // namespace kf
