// The exported C ABI (see wasm/README.md): single tracks, then the batch. Thin: argument plumbing and the
// last-refusal state.
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "batch/batch.h"
#include "batch/batch_paths.h"
#include "offline/track_builder.h"
#include "runtime/derivatives.h"
#include "runtime/sample.h"
#include "runtime/track.h"

#define KF_EXPORT(name) extern "C" __attribute__((export_name(#name)))

namespace {

// Why the last kf_track_create, kf_batch_add or kf_batch_replace refused (kAccepted after a success). The core
// is single-threaded.
kf::Refusal lastRefusal = kf::kAccepted;

// Bumped when a signature or a layout changes; the loader refuses a mismatching .wasm.
constexpr int32_t kAbiVersion = 3;

}  // namespace

KF_EXPORT(kf_abi_version) int32_t kf_abi_version() { return kAbiVersion; }

KF_EXPORT(kf_alloc) void* kf_alloc(int32_t bytes) { return bytes > 0 ? std::malloc(size_t(bytes)) : nullptr; }

KF_EXPORT(kf_free) void kf_free(void* pointer) { std::free(pointer); }

// keys: keyCount * 11 doubles [time, px, py, pz, qx, qy, qz, qw, tension, continuity, bias]; codes: indexes in
// types.ts's method and timing lists.
KF_EXPORT(kf_track_create)
kf::Track* kf_track_create(const kf::RawKey* keys, int32_t keyCount, int32_t position, int32_t orientation,
                           int32_t tangents, int32_t eulerOrder, int32_t timing, int32_t ease, int32_t easeScope) {
  return kf::compileTrack(keys, keyCount, {position, orientation, tangents, eulerOrder, timing, ease, easeScope},
                          &lastRefusal);
}

KF_EXPORT(kf_last_error) int32_t kf_last_error() { return int32_t(lastRefusal.error); }

KF_EXPORT(kf_last_error_key) int32_t kf_last_error_key() { return lastRefusal.key; }

KF_EXPORT(kf_track_destroy) void kf_track_destroy(kf::Track* track) { kf::destroyTrack(track); }

// A null track has no keys to sample; a null output pointer (address 0) is refused rather than written through.
KF_EXPORT(kf_track_sample) int32_t kf_track_sample(const kf::Track* track, double time, double* out16) {
  if (track == nullptr) return int32_t(kf::Error::NoKeys);
  if (out16 == nullptr) return int32_t(kf::SampleError::NullOutput);
  return int32_t(kf::samplePose(*track, time, out16));
}

KF_EXPORT(kf_track_sample_curve)
int32_t kf_track_sample_curve(const kf::Track* track, double t0, double t1, int32_t count, double* out3n) {
  if (track == nullptr) return int32_t(kf::Error::NoKeys);
  if (out3n == nullptr) return int32_t(kf::SampleError::NullOutput);
  return int32_t(kf::sampleCurve(*track, t0, t1, count, out3n));
}

// Velocity, acceleration, angular velocity at time (9 doubles); side 0 = the segment after a key, 1 = before.
KF_EXPORT(kf_track_sample_motion)
int32_t kf_track_sample_motion(const kf::Track* track, double time, int32_t side, double* out9) {
  if (track == nullptr) return int32_t(kf::Error::NoKeys);
  if (side < 0 || side >= int32_t(kf::Side::Count)) return int32_t(kf::MotionError::UnknownSide);
  return int32_t(kf::sampleMotion(*track, time, kf::Side(side), out9));
}

KF_EXPORT(kf_track_start_time) double kf_track_start_time(const kf::Track* track) {
  return track ? track->times[0] : NAN;
}

KF_EXPORT(kf_track_end_time) double kf_track_end_time(const kf::Track* track) {
  return track ? track->times[track->keyCount - 1] : NAN;
}

// ---- The batch sampler (wasm/README.md, "The batch ABI"): int32 statuses are 0, a kf::Error or a kf::BatchError.

namespace {

constexpr int32_t kBatchSimd = 1;  // kf_batch_set_options flags
constexpr int32_t kBatchLoop = 2;

kf::BakedTrack* compileForBatch(const kf::RawKey* keys, int32_t keyCount, kf::MethodCodes codes) {
  return kf::compileBakedTrack(keys, keyCount, codes, &lastRefusal);
}

bool hasSlot(const kf::Batch* batch, int32_t slot) { return batch && slot >= 0 && slot < batch->size; }

const kf::BakedTrack* trackAt(const kf::Batch& batch, int32_t slot) {
  const kf::SlotRef ref = batch.slots[slot];
  return batch.buckets[ref.bucket].entries[ref.index].track;
}

}  // namespace

KF_EXPORT(kf_simd_available) int32_t kf_simd_available() { return kf::kHasSimdPath ? 1 : 0; }

// An empty batch on the scalar path, holding at the ends; 0 when out of memory.
KF_EXPORT(kf_batch_create) kf::Batch* kf_batch_create() { return kf::createBatch(); }

KF_EXPORT(kf_batch_destroy) void kf_batch_destroy(kf::Batch* batch) { kf::destroyBatch(batch); }

KF_EXPORT(kf_batch_set_options) int32_t kf_batch_set_options(kf::Batch* batch, int32_t flags) {
  if (batch == nullptr) return kf::status(kf::BatchError::NoBatch);
  if ((flags & kBatchSimd) && !kf::kHasSimdPath) return kf::status(kf::BatchError::SimdUnavailable);
  batch->simd = (flags & kBatchSimd) != 0;
  batch->loop = (flags & kBatchLoop) != 0;
  return 0;
}

KF_EXPORT(kf_batch_reserve) int32_t kf_batch_reserve(kf::Batch* batch, int32_t capacity) {
  return batch ? kf::reserveSlots(*batch, capacity) : kf::status(kf::BatchError::NoBatch);
}

// Compiles keys (as kf_track_create) into a new last slot: returns the slot, or minus the status (a refused
// track also sets kf_last_error / kf_last_error_key).
KF_EXPORT(kf_batch_add)
int32_t kf_batch_add(kf::Batch* batch, const kf::RawKey* keys, int32_t keyCount, int32_t position,
                     int32_t orientation, int32_t tangents, int32_t eulerOrder, int32_t timing, int32_t ease,
                     int32_t easeScope) {
  if (batch == nullptr) return -kf::status(kf::BatchError::NoBatch);
  kf::BakedTrack* track =
      compileForBatch(keys, keyCount, {position, orientation, tangents, eulerOrder, timing, ease, easeScope});
  if (track == nullptr) return -int32_t(lastRefusal.error);
  int32_t slot = -1;
  const int32_t result = kf::addTrack(*batch, track, &slot);
  return result == 0 ? slot : -result;
}

// Recompiles slot's track from keys (an edit); a refusal leaves the old track in place.
KF_EXPORT(kf_batch_replace)
int32_t kf_batch_replace(kf::Batch* batch, int32_t slot, const kf::RawKey* keys, int32_t keyCount, int32_t position,
                         int32_t orientation, int32_t tangents, int32_t eulerOrder, int32_t timing, int32_t ease,
                         int32_t easeScope) {
  if (batch == nullptr) return kf::status(kf::BatchError::NoBatch);
  if (!hasSlot(batch, slot)) return kf::status(kf::BatchError::NoSuchSlot);
  kf::BakedTrack* track =
      compileForBatch(keys, keyCount, {position, orientation, tangents, eulerOrder, timing, ease, easeScope});
  if (track == nullptr) return int32_t(lastRefusal.error);
  return kf::replaceTrack(*batch, slot, track);
}

// Frees slot's track; the last slot moves into it.
KF_EXPORT(kf_batch_remove) int32_t kf_batch_remove(kf::Batch* batch, int32_t slot) {
  return batch ? kf::removeTrack(*batch, slot) : kf::status(kf::BatchError::NoBatch);
}

KF_EXPORT(kf_batch_size) int32_t kf_batch_size(const kf::Batch* batch) { return batch ? batch->size : 0; }

// 16 floats per slot; moves when the batch grows.
KF_EXPORT(kf_batch_matrices) float* kf_batch_matrices(const kf::Batch* batch) {
  return batch ? batch->matrices : nullptr;
}

// 1 double per slot; moves when the batch grows.
KF_EXPORT(kf_batch_offsets) double* kf_batch_offsets(const kf::Batch* batch) {
  return batch ? batch->offsets : nullptr;
}

// Every slot's pose at time + its offset into the matrices; NonFiniteSampleTime if one of those times is not
// finite (that slot then shows its first key's pose; all others are written).
KF_EXPORT(kf_batch_sample) int32_t kf_batch_sample(kf::Batch* batch, double time) {
  if (batch == nullptr) return kf::status(kf::BatchError::NoBatch);
  if (!std::isfinite(time)) return kf::status(kf::Error::NonFiniteSampleTime);
#if KF_SIMD
  if (batch->simd) return kf::sampleBatchSimd(*batch, time);
#endif
  return kf::sampleBatchScalar(*batch, time);
}

// `count` positions of slot's track (3 floats each) at even times over [t0, t1], on the batch's path.
KF_EXPORT(kf_batch_sample_curve)
int32_t kf_batch_sample_curve(const kf::Batch* batch, int32_t slot, double t0, double t1, int32_t count, float* out3) {
  if (batch == nullptr) return kf::status(kf::BatchError::NoBatch);
  if (!hasSlot(batch, slot)) return kf::status(kf::BatchError::NoSuchSlot);
  if (count < 0 || (count > 0 && out3 == nullptr)) return kf::status(kf::BatchError::BadCount);
  if (!std::isfinite(t0) || !std::isfinite(t1)) return kf::status(kf::Error::NonFiniteSampleTime);
#if KF_SIMD
  if (batch->simd) {
    kf::sampleCurveSimd(*trackAt(*batch, slot), t0, t1, count, out3);
    return 0;
  }
#endif
  kf::sampleCurveScalar(*trackAt(*batch, slot), t0, t1, count, out3);
  return 0;
}

KF_EXPORT(kf_batch_start_time) double kf_batch_start_time(const kf::Batch* batch, int32_t slot) {
  return hasSlot(batch, slot) ? trackAt(*batch, slot)->startTime : NAN;
}

KF_EXPORT(kf_batch_end_time) double kf_batch_end_time(const kf::Batch* batch, int32_t slot) {
  if (!hasSlot(batch, slot)) return NAN;
  const kf::BakedTrack* track = trackAt(*batch, slot);
  return track->startTime + track->duration;
}

// The batch's polynomial sin and cos of `count` floats (for tests of their error bound), on either path.
KF_EXPORT(kf_sincos) int32_t kf_sincos(const float* x, int32_t count, float* sine, float* cosine, int32_t simd) {
  if (count < 0 || (count > 0 && (!x || !sine || !cosine))) return kf::status(kf::BatchError::BadCount);
  if (simd && !kf::kHasSimdPath) return kf::status(kf::BatchError::SimdUnavailable);
#if KF_SIMD
  if (simd) {
    kf::sinCosSimd(x, count, sine, cosine);
    return 0;
  }
#endif
  kf::sinCosScalar(x, count, sine, cosine);
  return 0;
}
