#include "offline/time_warp.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

namespace kf {
namespace {

bool isIdentity(const Track& track) {
  const Timing timing = track.methods.timing;
  return track.keyCount < 2 || (timing.mode == TimingMode::Keys && timing.ease == Ease::None);
}

// dp/ds of c0 + c1 s + c2 s² + c3 s³ as a quadratic, and its arc length at each table step.
void buildArc(const Cubic& cubic, ArcSegment* arc) {
  arc->speed[0] = cubic.c[1];
  arc->speed[1] = 2 * cubic.c[2];
  arc->speed[2] = 3 * cubic.c[3];
  arc->lengths[0] = 0;
  for (int32_t k = 0; k < kArcSteps; ++k) {
    const double from = double(k) / kArcSteps, to = double(k + 1) / kArcSteps;
    arc->lengths[k + 1] = arc->lengths[k] + arcLengthBetween(*arc, from, to);
  }
}

double largestCoordinate(Vec3 p) { return std::fmax(std::fabs(p.x), std::fmax(std::fabs(p.y), std::fabs(p.z))); }

// 1 + the largest |coordinate| of the curve at the keys' times: what a negligible path length is relative to.
double pathScale(const Track& track) {
  double scale = 1;
  for (int32_t i = 0; i < track.keyCount - 1; ++i) scale = std::fmax(scale, 1 + largestCoordinate(track.segments[i].position.c[0]));
  return std::fmax(scale, 1 + largestCoordinate({track.lastPose[12], track.lastPose[13], track.lastPose[14]}));
}

// A path shorter than this (relative to pathScale) is still: rounding, not motion, whichever way it was computed.
constexpr double kNegligibleLength = 1e-12;

}  // namespace

TimeWarp* buildTimeWarp(const Track& track, bool* outOfMemory) {
  *outOfMemory = false;
  if (isIdentity(track)) return nullptr;
  const int32_t n = track.keyCount;
  const size_t bytes = sizeof(TimeWarp) + 2 * sizeof(double) * size_t(n) + sizeof(ArcSegment) * size_t(n - 1);
  auto* block = static_cast<unsigned char*>(std::malloc(bytes));
  if (block == nullptr) {
    *outOfMemory = true;
    return nullptr;
  }
  auto* warp = reinterpret_cast<TimeWarp*>(block);
  auto* times = reinterpret_cast<double*>(block + sizeof(TimeWarp));
  double* breaks = times + n;
  auto* arcs = reinterpret_cast<ArcSegment*>(breaks + n);
  const Timing timing = track.methods.timing;
  double total = 0;
  for (int32_t i = 0; i < n; ++i) times[i] = track.times[i];
  for (int32_t i = 0; i < n - 1; ++i) {
    buildArc(track.segments[i].position, &arcs[i]);
    total += arcs[i].lengths[kArcSteps];
  }
  const double span = times[n - 1] - times[0];
  // A path of zero length has no arc length to follow: it keeps the keys' times (and still eases).
  const bool arcLength =
      timing.mode == TimingMode::ConstantSpeed && total > kNegligibleLength * pathScale(track) && std::isfinite(total);
  double covered = 0;
  for (int32_t i = 0; i < n - 1; ++i) {
    breaks[i] = arcLength ? std::fmin(1.0, covered / total) : (times[i] - times[0]) / span;
    covered += arcs[i].lengths[kArcSteps];
  }
  breaks[n - 1] = 1;
  *warp = {timing.ease, timing.scope, arcLength, n, times[0], span, total, times, breaks, arcs};
  return warp;
}

void destroyTimeWarp(const TimeWarp* warp) { std::free(const_cast<TimeWarp*>(warp)); }

}  // namespace kf
