// Baking: each compiled segment's cubic and rotation span rounded to the float records the lanes read.
#include "batch/baked_track.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "common/euler.h"
#include "offline/time_warp.h"

namespace kf {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

void setRow(PoseRecord& record, Row row, double x, double y, double z, double w) {
  float* r = record.rows[row];
  r[0] = float(x), r[1] = float(y), r[2] = float(z), r[3] = float(w);
}

// The segment's cubic as Bezier control points in s (a change of basis, in double). In float, the power form
// cancels badly where the coefficients dwarf the curve (forward-axis tangents between a long and a short
// segment: ~1e4 x the keys' scale); Bernstein weights of an accurate s and 1 - s keep the error relative to
// the control points near s.
void setPosition(PoseRecord& record, const Cubic& cubic) {
  const Vec3* c = cubic.c;
  const Vec3 b[4] = {c[0], c[0] + (1.0 / 3) * c[1], c[0] + (2.0 / 3) * c[1] + (1.0 / 3) * c[2],
                     c[0] + c[1] + c[2] + c[3]};
  setRow(record, kPositionX, b[0].x, b[1].x, b[2].x, b[3].x);
  setRow(record, kPositionY, b[0].y, b[1].y, b[2].y, b[3].y);
  setRow(record, kPositionZ, b[0].z, b[1].z, b[2].z, b[3].z);
}

void setQuat(PoseRecord& record, Row row, Quat q) { setRow(record, row, q.x, q.y, q.z, q.w); }

// A slerp span as cos/sin weights of a and its unit perpendicular c: no division at sampling time, and a
// theta of 0 (equal ends) needs no special case, as sin(0) weighs c out.
void setSlerp(PoseRecord& record, const SlerpSpan& span) {
  const Quat d = span.b - dot(span.a, span.b) * span.a;
  const double size = length(d);
  setQuat(record, kRotation0, span.a);
  setQuat(record, kRotation1, size > 0 ? (1 / size) * d : Quat{0, 0, 0, 0});
  setRow(record, kRotation2, span.theta, 0, 0, 0);
}

// Squad's two arcs, already in the lanes' form.
void setSquad(PoseRecord& record, const SquadSpan& span) {
  setQuat(record, kRotation0, span.keys.a);
  setQuat(record, kRotation1, span.keys.c);
  setRow(record, kRotation2, span.keys.theta, span.inner.theta, 0, 0);
  setQuat(record, kRotation3, span.inner.a);
  setQuat(record, kRotation4, span.inner.c);
}

void setEuler(PoseRecord& record, Vec3 a, Vec3 b, EulerOrder order) {
  setRow(record, kRotation0, a.x, a.y, a.z, 0);
  setRow(record, kRotation1, b.x - a.x, b.y - a.y, b.z - a.z, 0);
  const double* sign = kEulerSigns[int32_t(order)];
  setRow(record, kRotation2, sign[0], sign[1], sign[2], sign[3]);
}

void setRotation(PoseRecord& record, const RotationSpan& span, Kernel kernel, EulerOrder order) {
  switch (kernel) {
    case Kernel::Euler: setEuler(record, span.euler.a, span.euler.b, order); break;
    case Kernel::Slerp: setSlerp(record, span.slerp); break;
    case Kernel::Squad: setSquad(record, span.squad); break;
    case Kernel::Step:
    case Kernel::Count: setQuat(record, kRotation0, span.step); break;
  }
}

// A hold (`first`: before the first key, else after the last): the end pose's position, and the end rotation
// in the kernel's form with nothing to interpolate — taken from the edge segment's span, as the compile step's
// end poses are, except for Step after the last key, whose rotation no segment holds.
void setHold(PoseRecord& record, const double* endPose, const Track& track, Kernel kernel, bool first,
             Quat lastKeyRotation) {
  Cubic still{};
  still.c[0] = {endPose[12], endPose[13], endPose[14]};
  setPosition(record, still);
  if (track.keyCount == 1 || kernel == Kernel::Step) {
    setQuat(record, kRotation0, first && track.keyCount > 1 ? track.segments[0].rotation.step : lastKeyRotation);
    return;
  }
  const RotationSpan& edge = track.segments[first ? 0 : track.keyCount - 2].rotation;
  if (kernel == Kernel::Euler) {
    const Vec3 angles = first ? edge.euler.a : edge.euler.b;
    setEuler(record, angles, angles, track.methods.eulerOrder);
  } else if (kernel == Kernel::Squad) {
    const Quat end = first ? edge.squad.keys.a : arcAt(edge.squad.keys, 1);
    setSquad(record, makeSquadSpan(end, end, end, end));
  } else {
    const Quat end = first ? edge.slerp.a : edge.slerp.b;
    setSlerp(record, makeSlerpSpan(end, end));
  }
}

Kernel kernelOf(const Track& track) {
  if (track.keyCount == 1) return Kernel::Step;
  switch (track.methods.orientation) {
    case OrientationMethod::Euler: return Kernel::Euler;
    case OrientationMethod::Slerp: return Kernel::Slerp;
    case OrientationMethod::Squad: return Kernel::Squad;
    case OrientationMethod::None:
    case OrientationMethod::Count: break;
  }
  return Kernel::Step;
}

}  // namespace

BakedTrack* bakeTrack(const Track& track, const RawKey* keys) {
  const int32_t n = track.keyCount;
  const int32_t count = n + 1;
  const size_t bytes = sizeof(BakedTrack) + alignof(PoseRecord) + sizeof(PoseRecord) * size_t(count);
  auto* block = static_cast<unsigned char*>(std::malloc(bytes));
  if (block == nullptr) return nullptr;
  auto* baked = reinterpret_cast<BakedTrack*>(block);
  constexpr uintptr_t kAlign = alignof(PoseRecord);
  const uintptr_t after = reinterpret_cast<uintptr_t>(block + sizeof(BakedTrack));
  auto* records = reinterpret_cast<PoseRecord*>((after + kAlign - 1) & ~(kAlign - 1));
  std::memset(static_cast<void*>(records), 0, sizeof(PoseRecord) * size_t(count));

  const Kernel kernel = kernelOf(track);
  const double* t = track.times;
  *baked = {count, kernel, t[0], t[n - 1] - t[0], n > 1 ? 1 / (t[n - 1] - t[0]) : 0, records, nullptr};
  const Quat lastKeyRotation = normalizedKeyRotation(keys[n - 1].rotation);
  for (int32_t k = 0; k < count; ++k) {
    PoseRecord& record = records[k];
    record.lower = k == 0 ? -kInfinity : t[k - 1];
    record.upper = k == n ? kInfinity : t[k];
    if (k == 0 || k == n) {
      setHold(record, k == 0 ? track.firstPose : track.lastPose, track, kernel, k == 0, lastKeyRotation);
      continue;
    }
    const Segment& segment = track.segments[k - 1];
    record.origin = t[k - 1];
    record.inverseDuration = 1 / segment.duration;
    setPosition(record, segment.position);
    setRotation(record, segment.rotation, kernel, track.methods.eulerOrder);
  }
  return baked;
}

void destroyBakedTrack(BakedTrack* baked) {
  if (baked != nullptr) destroyTimeWarp(baked->warp);
  std::free(baked);
}

BakedTrack* compileBakedTrack(const RawKey* keys, int32_t keyCount, MethodCodes codes, Refusal* why) {
  Track* track = compileTrack(keys, keyCount, codes, why);
  if (track == nullptr) return nullptr;
  BakedTrack* baked = bakeTrack(*track, keys);
  if (baked != nullptr) {  // the warp moves to the baked track
    baked->warp = track->warp;
    track->warp = nullptr;
  }
  destroyTrack(track);
  if (baked == nullptr) *why = {Error::OutOfMemory, -1};
  return baked;
}

}  // namespace kf
