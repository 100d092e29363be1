// Hermite tangents: Catmull-Rom (the neighbours' chord), Catmull-Rom limited so no segment overshoots,
// Kochanek–Bartels (tension, continuity, bias per key: different tangents arriving and leaving), along
// each key's forward axis, the chord to the next key (the lecture's first way) or the sample code's negated
// third rotation column (its second way).
#include "offline/compile_steps.h"

#include <cmath>

namespace kf {
namespace {

// Chord velocity from key a to key b.
Vec3 chord(const RawKey& a, const RawKey& b) { return (1.0 / (b.time - a.time)) * (b.position - a.position); }

void catmullRom(const RawKey* keys, int32_t n, Vec3* tangents) {
  tangents[0] = chord(keys[0], keys[1]);
  for (int32_t i = 1; i < n - 1; ++i) tangents[i] = chord(keys[i - 1], keys[i + 1]);
  tangents[n - 1] = chord(keys[n - 2], keys[n - 1]);
}

// One coordinate of an interior key's clamped tangent: 0 at an extremum (the neighbouring slopes a, b differ
// in sign or one is 0), else m limited to 3·min(|a|, |b|), which keeps both segments' Hermite cubics
// monotone (Fritsch–Carlson: each end's tangent at most 3 times its segment's slope).
double clampedCoordinate(double m, double a, double b) {
  if (!(a * b > 0)) return 0;
  const double limit = 3 * std::fmin(std::fabs(a), std::fabs(b));
  return std::fabs(m) > limit ? std::copysign(limit, m) : m;
}

// Catmull-Rom's tangents clamped per axis; the end keys keep their segment's chord (already within the limit).
void clamped(const RawKey* keys, int32_t n, Vec3* tangents) {
  catmullRom(keys, n, tangents);
  for (int32_t i = 1; i < n - 1; ++i) {
    const Vec3 a = chord(keys[i - 1], keys[i]);
    const Vec3 b = chord(keys[i], keys[i + 1]);
    const Vec3 m = tangents[i];
    tangents[i] = {clampedCoordinate(m.x, a.x, b.x), clampedCoordinate(m.y, a.y, b.y), clampedCoordinate(m.z, a.z, b.z)};
  }
}

// Kochanek–Bartels with the paper's scaling for uneven key times, per unit time: both tangents are
// 2/(h₋ + h₊) times a blend of the chords d₋ = pᵢ − pᵢ₋₁ and d₊ = pᵢ₊₁ − pᵢ (all zero: Catmull-Rom). The end keys
// take (1 − tension) times their segment's chord.
void tcb(const RawKey* keys, int32_t n, Vec3* outgoing, Vec3* incoming) {
  outgoing[0] = incoming[0] = (1 - keys[0].tcb.x) * chord(keys[0], keys[1]);
  outgoing[n - 1] = incoming[n - 1] = (1 - keys[n - 1].tcb.x) * chord(keys[n - 2], keys[n - 1]);
  for (int32_t i = 1; i < n - 1; ++i) {
    const double t = keys[i].tcb.x, c = keys[i].tcb.y, b = keys[i].tcb.z;
    const Vec3 before = keys[i].position - keys[i - 1].position;
    const Vec3 after = keys[i + 1].position - keys[i].position;
    const double k = (1 - t) / (keys[i + 1].time - keys[i - 1].time);
    outgoing[i] = (k * (1 + c) * (1 + b)) * before + (k * (1 - c) * (1 - b)) * after;
    incoming[i] = (k * (1 - c) * (1 + b)) * before + (k * (1 + c) * (1 - b)) * after;
  }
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

void hermiteTangents(const RawKey* keys, const Quat* rotations, int32_t keyCount, TangentMode mode, Vec3* outgoing,
                     Vec3* incoming) {
  if (keyCount < 2) return;
  if (mode == TangentMode::Tcb) return tcb(keys, keyCount, outgoing, incoming);
  Vec3* tangents = outgoing;
  switch (mode) {
    case TangentMode::ForwardAxis: forwardAxis(keys, rotations, keyCount, tangents); break;
    case TangentMode::NextDifference: nextDifference(keys, keyCount, tangents); break;
    case TangentMode::SampleCodeAxis: sampleCodeAxis(rotations, keyCount, tangents); break;
    case TangentMode::Clamped: clamped(keys, keyCount, tangents); break;
    case TangentMode::CatmullRom:
    case TangentMode::Tcb:
    case TangentMode::Count: catmullRom(keys, keyCount, tangents); break;
  }
  for (int32_t i = 0; i < keyCount; ++i) incoming[i] = outgoing[i];
}

}  // namespace kf
