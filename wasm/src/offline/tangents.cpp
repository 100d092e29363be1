// Hermite tangents: Catmull-Rom (the neighbours' chord) or along each key's forward axis.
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

// The model flies where it faces, at the speed of the segment leaving the key (the last key: arriving).
void forwardAxis(const RawKey* keys, const Quat* rotations, int32_t n, Vec3* tangents) {
  for (int32_t i = 0; i < n; ++i) {
    const int32_t from = i < n - 1 ? i : n - 2;
    const double speed = length(chord(keys[from], keys[from + 1]));
    tangents[i] = speed * forwardAxis(rotations[i]);
  }
}

}  // namespace

void hermiteTangents(const RawKey* keys, const Quat* rotations, int32_t keyCount, TangentMode mode, Vec3* tangents) {
  if (keyCount < 2) return;
  if (mode == TangentMode::ForwardAxis) forwardAxis(keys, rotations, keyCount, tangents);
  else catmullRom(keys, keyCount, tangents);
}

}  // namespace kf
