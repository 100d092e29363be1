// The compile step: validate, then precompute everything sampling needs into one allocation.
#include "offline/track_builder.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "common/euler.h"
#include "offline/compile_steps.h"
#include "offline/time_warp.h"

namespace kf {
namespace {

// Bytes of a track with n keys, or 0 if that does not fit in the address space.
size_t trackBytes(int32_t n) {
  const size_t perKey = sizeof(double) + sizeof(Segment);
  if (size_t(n) > (SIZE_MAX - sizeof(Track)) / perKey) return 0;
  return sizeof(Track) + sizeof(double) * size_t(n) + sizeof(Segment) * size_t(n - 1);
}

// A fresh track block and writable views of its arrays (the Track itself exposes them read-only).
struct TrackStorage {
  Track* track;
  double* times;
  Segment* segments;
};

TrackStorage allocateTrack(int32_t n) {
  const size_t bytes = trackBytes(n);
  auto* block = static_cast<unsigned char*>(bytes ? std::malloc(bytes) : nullptr);
  if (block == nullptr) return {nullptr, nullptr, nullptr};
  auto* track = reinterpret_cast<Track*>(block);
  auto* times = reinterpret_cast<double*>(block + sizeof(Track));
  auto* segments = reinterpret_cast<Segment*>(times + n);
  track->keyCount = n;
  track->times = times;
  track->segments = segments;
  track->warp = nullptr;
  return {track, times, segments};
}

// Compile-time-only memory: normalized rotations, tangents or control points, solver scratch.
struct Workspace {
  Quat* rotations = nullptr;
  PositionScratch position{nullptr, nullptr, nullptr};

  bool allocate(int32_t n) {
    const size_t count = size_t(n) + 2;
    if (count > SIZE_MAX / (sizeof(Quat) + 2 * sizeof(Vec3) + sizeof(double))) return false;
    rotations = static_cast<Quat*>(std::malloc(count * (sizeof(Quat) + 2 * sizeof(Vec3) + sizeof(double))));
    if (rotations == nullptr) return false;
    position.points = reinterpret_cast<Vec3*>(rotations + count);
    position.incoming = position.points + count;
    position.values = reinterpret_cast<double*>(position.incoming + count);
    return true;
  }
  ~Workspace() { std::free(rotations); }
};

// The rotation held outside the keys: the end key's own, except that Euler interpolation reaches an end key
// through its angles, and three.js's near-gimbal branch does not round-trip exactly. (A lone key is just itself.)
Quat endRotation(Quat keyRotation, Methods methods, int32_t keyCount) {
  if (methods.orientation != OrientationMethod::Euler || keyCount < 2) return keyRotation;
  return quatFromEuler(eulerFromQuat(keyRotation, methods.eulerOrder), methods.eulerOrder);
}

void composeEndPose(const RawKey& key, Quat rotation, Methods methods, int32_t keyCount, double* pose) {
  composePose(endRotation(rotation, methods, keyCount), key.position, pose);
}

}  // namespace

Track* compileTrack(const RawKey* keys, int32_t keyCount, MethodCodes codes, Refusal* why) {
  Methods methods{};
  *why = decodeMethods(codes, &methods);
  if (why->error == Error::None) *why = validateKeys(keys, keyCount);
  if (why->error != Error::None) return nullptr;

  const int32_t n = keyCount;
  Workspace workspace;
  const TrackStorage storage = workspace.allocate(n) ? allocateTrack(n) : TrackStorage{nullptr, nullptr, nullptr};
  if (storage.track == nullptr) {
    *why = {Error::OutOfMemory, -1};
    return nullptr;
  }
  Track* track = storage.track;
  double* times = storage.times;
  Segment* segments = storage.segments;
  track->methods = methods;
  for (int32_t i = 0; i < n; ++i) {
    times[i] = keys[i].time;
    workspace.rotations[i] = normalizedKeyRotation(keys[i].rotation);
  }
  for (int32_t i = 0; i < n - 1; ++i) segments[i].duration = times[i + 1] - times[i];
  buildPositionCubics(keys, workspace.rotations, n, methods, workspace.position, segments);
  buildRotationSpans(workspace.rotations, n, methods, segments);
  composeEndPose(keys[0], workspace.rotations[0], methods, n, track->firstPose);
  composeEndPose(keys[n - 1], workspace.rotations[n - 1], methods, n, track->lastPose);
  bool outOfMemory = false;
  track->warp = buildTimeWarp(*track, &outOfMemory);
  if (outOfMemory) {
    destroyTrack(track);
    *why = {Error::OutOfMemory, -1};
    return nullptr;
  }
  return track;
}

void destroyTrack(Track* track) {
  if (track != nullptr) destroyTimeWarp(track->warp);
  std::free(track);
}

}  // namespace kf
