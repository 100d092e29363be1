// Runtime sampling of a compiled track: a segment lookup and a few multiply-adds, no allocation.
#pragma once
#include <cstdint>

#include "common/error.h"
#include "runtime/track.h"

namespace kf {

// Why a sample query was refused beyond a kf::Error (201 is derivatives.h's UnknownSide).
enum class SampleError : int32_t {
  NullOutput = 202,  // kf_track_sample or kf_track_sample_curve given no place to write
};

// The pose at time t as a column-major 4x4 (three.js Matrix4.elements order) into out[0..15].
Error samplePose(const Track& track, double t, double* out);

// `count` positions (x, y, z) at even times from t0 to t1 (both included) into out[0 .. 3 count - 1].
Error sampleCurve(const Track& track, double t0, double t1, int32_t count, double* out);

}  // namespace kf
