#include "runtime/sample.h"

#include <cmath>

#include "common/euler.h"
#include "runtime/curve_times.h"
#include "runtime/segment_search.h"

namespace kf {
namespace {

// Where t falls: inside `segment` at local s, or outside the keys, where the pose is the constant `endPose`.
struct Locus {
  const Segment* segment;
  double s;
  const double* endPose;
};

Locus locate(const Track& track, double t) {
  const int32_t last = track.keyCount - 1;
  if (t < track.times[0]) return {nullptr, 0, track.firstPose};
  if (t >= track.times[last]) return {nullptr, 0, track.lastPose};
  const int32_t i = segmentIndex(track, t);
  const Segment& segment = track.segments[i];
  return {&segment, (t - track.times[i]) / segment.duration, nullptr};
}

Quat rotationAt(const Segment& segment, Methods methods, double s) {
  const RotationSpan& span = segment.rotation;
  switch (methods.orientation) {
    case OrientationMethod::Euler: return quatFromEuler((1 - s) * span.euler.a + s * span.euler.b, methods.eulerOrder);
    case OrientationMethod::Slerp: return slerp(span.slerp, s);
    case OrientationMethod::Squad: return squad(span.squad, s);
    case OrientationMethod::None:
    case OrientationMethod::Count: break;
  }
  return span.step;
}

// The curve time the keys' segments are searched at: t itself, or through the track's time warp.
double curveTime(const Track& track, double t) { return track.warp ? warpTime(*track.warp, t).curveTime : t; }

Vec3 positionAt(const Locus& locus) {
  if (locus.endPose != nullptr) return {locus.endPose[12], locus.endPose[13], locus.endPose[14]};
  return evaluate(locus.segment->position, locus.s);
}

}  // namespace

Error samplePose(const Track& track, double t, double* out) {
  if (!std::isfinite(t)) return Error::NonFiniteSampleTime;
  const Locus locus = locate(track, curveTime(track, t));
  if (locus.endPose != nullptr) {
    for (int k = 0; k < 16; ++k) out[k] = locus.endPose[k];
    return Error::None;
  }
  composePose(rotationAt(*locus.segment, track.methods, locus.s), positionAt(locus), out);
  return Error::None;
}

Error sampleCurve(const Track& track, double t0, double t1, int32_t count, double* out) {
  if (!std::isfinite(t0) || !std::isfinite(t1)) return Error::NonFiniteSampleTime;
  for (int32_t k = 0; k < count; ++k) {
    const Vec3 p = positionAt(locate(track, curveTime(track, curveSampleTime(t0, t1, k, count))));
    out[3 * k] = p.x;
    out[3 * k + 1] = p.y;
    out[3 * k + 2] = p.z;
  }
  return Error::None;
}

}  // namespace kf
