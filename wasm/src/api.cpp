// The exported C ABI (see wasm/README.md). Thin: argument plumbing and the last-refusal state.
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "sample.h"
#include "track.h"

#define KF_EXPORT(name) extern "C" __attribute__((export_name(#name)))

namespace {

// Why the last kf_track_create refused (kAccepted after a success). The core is single-threaded.
kf::Refusal lastRefusal = kf::kAccepted;

// Bumped when a signature or a layout changes; the loader refuses a mismatching .wasm.
constexpr int32_t kAbiVersion = 1;

}  // namespace

KF_EXPORT(kf_abi_version) int32_t kf_abi_version() { return kAbiVersion; }

KF_EXPORT(kf_alloc) void* kf_alloc(int32_t bytes) { return bytes > 0 ? std::malloc(size_t(bytes)) : nullptr; }

KF_EXPORT(kf_free) void kf_free(void* pointer) { std::free(pointer); }

// keys: keyCount * 8 doubles [time, px, py, pz, qx, qy, qz, qw]; codes: indexes in types.ts's method lists.
KF_EXPORT(kf_track_create)
kf::Track* kf_track_create(const kf::RawKey* keys, int32_t keyCount, int32_t position, int32_t orientation,
                           int32_t tangents, int32_t eulerOrder) {
  return kf::compileTrack(keys, keyCount, {position, orientation, tangents, eulerOrder}, &lastRefusal);
}

KF_EXPORT(kf_last_error) int32_t kf_last_error() { return int32_t(lastRefusal.error); }

KF_EXPORT(kf_last_error_key) int32_t kf_last_error_key() { return lastRefusal.key; }

KF_EXPORT(kf_track_destroy) void kf_track_destroy(kf::Track* track) { kf::destroyTrack(track); }

// A null track has no keys to sample.
KF_EXPORT(kf_track_sample) int32_t kf_track_sample(const kf::Track* track, double time, double* out16) {
  if (track == nullptr) return int32_t(kf::Error::NoKeys);
  return int32_t(kf::samplePose(*track, time, out16));
}

KF_EXPORT(kf_track_sample_curve)
int32_t kf_track_sample_curve(const kf::Track* track, double t0, double t1, int32_t count, double* out3n) {
  if (track == nullptr) return int32_t(kf::Error::NoKeys);
  return int32_t(kf::sampleCurve(*track, t0, t1, count, out3n));
}

KF_EXPORT(kf_track_start_time) double kf_track_start_time(const kf::Track* track) {
  return track ? track->times[0] : NAN;
}

KF_EXPORT(kf_track_end_time) double kf_track_end_time(const kf::Track* track) {
  return track ? track->times[track->keyCount - 1] : NAN;
}
