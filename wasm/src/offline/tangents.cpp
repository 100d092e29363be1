// Hermite tangents: Catmull-Rom (the neighbours' chord), along each key's forward axis, the chord to the next
// key (the lecture's first way) or the sample code's negated third rotation column (its second way).
#include "offline/compile_steps.h"

namespace kf {
namespace {

// Chord velocity from key a to key b.
Vec3 chord(const RawKey& a, const RawKey& b) { return (1.0 / (b.time - a.time)) * (b.position - a.position); }

void catmullRom(const RawKey* keys, int32_t n, Vec3* tangents) {
  tangents[0] = chord(keys[0], keys[1]);
  for (int32_t i = 1; i < n - 1; ++i) tangents[i] = chord(keys[i - 1], keys[i + 1]);
  tangents[n - 1] = chord(keys[n - 2], keys[n - 1]);
}

// The lecture's first way: the difference to the next key (the last key: the last segment's).
void nextDifference(const RawKey* keys, int32_t n, Vec3* tangents) {
  for (int32_t i = 0; i < n - 1; ++i) tangents[i] = chord(keys[i], keys[i + 1]);
  tangents[n - 1] = chord(keys[n - 2], keys[n - 1]);
}

// The lecture's sample code: getColumn(2) of the key's rotation, negated, unit length, per unit s.
void sampleCodeAxis(const Quat* rotations, int32_t n, Vec3* tangents) {
  for (int32_t i = 0; i < n; ++i) tangents[i] = -1.0 * forwardAxis(rotations[i]);
}

// The model flies where it faces, at the speed of the segment leaving the key (the last key: arriving).
void forwardAxis(const RawKey* keys, const Quat* rotations, int32_t n, Vec3* tangents) {
  nextDifference(keys, n, tangents);
  for (int32_t i = 0; i < n; ++i) tangents[i] = length(tangents[i]) * forwardAxis(rotations[i]);
}

}  // namespace

void hermiteTangents(const RawKey* keys, const Quat* rotations, int32_t keyCount, TangentMode mode, Vec3* tangents) {
  if (keyCount < 2) return;
  switch (mode) {
    case TangentMode::ForwardAxis: forwardAxis(keys, rotations, keyCount, tangents); break;
    case TangentMode::NextDifference: nextDifference(keys, keyCount, tangents); break;
    case TangentMode::SampleCodeAxis: sampleCodeAxis(rotations, keyCount, tangents); break;
    case TangentMode::CatmullRom:
    case TangentMode::Count: catmullRom(keys, keyCount, tangents); break;
  }
}

}  // namespace kf
