#include "runtime/time_warp.h"

#include <cmath>

#include "runtime/segment_search.h"

namespace kf {
namespace {

// Gauss–Legendre, 5 points on [-1, 1]: exact for polynomials up to degree 9.
constexpr double kNodes[5] = {-0.9061798459386640, -0.5384693101056831, 0, 0.5384693101056831, 0.9061798459386640};
constexpr double kWeights[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                                0.2369268850561891};

// constant-acceleration: speeds up over this fraction of the time, cruises, slows down over the same fraction.
constexpr double kAccelFraction = 0.25;
constexpr double kPi = 3.14159265358979323846;
// The largest double below 1: a fraction of 1 itself still lies in the last segment.
constexpr double kBelowOne = 1 - 0x1p-53;
// Below this speed (relative to the path's mean) the arc-length rate is taken as 0: a cusp has no direction.
constexpr double kTinySpeed = 1e-9;

// An ease and its first two derivatives at x in [0, 1].
struct EaseValue {
  double value, first, second;
};

EaseValue easeAt(Ease ease, double x) {
  switch (ease) {
    case Ease::Sine: {
      const double c = std::cos(kPi * x), s = std::sin(kPi * x);
      return {(1 - c) / 2, kPi / 2 * s, kPi * kPi / 2 * c};
    }
    case Ease::ConstantAcceleration: {
      constexpr double a = kAccelFraction, top = 1 / (1 - a);  // the cruise speed
      if (x < a) return {top * x * x / (2 * a), top * x / a, top / a};
      if (x > 1 - a) return {1 - top * (1 - x) * (1 - x) / (2 * a), top * (1 - x) / a, -top / a};
      return {top * (x - a / 2), top, 0};
    }
    case Ease::None:
    case Ease::Count: break;
  }
  return {x, 1, 0};
}

Vec3 speedVector(const ArcSegment& arc, double s) {
  return arc.speed[0] + s * (arc.speed[1] + s * arc.speed[2]);
}

double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// The first breakpoint index i with breaks[i] <= v < breaks[i + 1] (v in [0, 1)); empty segments are skipped.
int32_t breakIndex(const TimeWarp& warp, double v) {
  const double* breaks = warp.breaks;
  return lastAtOrBefore(0, warp.keyCount - 1, v, [breaks](int32_t i) { return breaks[i]; });
}

// The s in [0, 1] where segment `arc` has covered `target` of its length: Newton on the quadrature, kept inside the
// table step that holds the target and falling back to bisection when a step would leave it.
double arcInverse(const ArcSegment& arc, double target) {
  const double* lengths = arc.lengths;
  const int32_t k = lastAtOrBefore(0, kArcSteps, target, [lengths](int32_t i) { return lengths[i]; });
  const double from = double(k) / kArcSteps;
  double lo = from, hi = double(k + 1) / kArcSteps;
  const double stepLength = lengths[k + 1] - lengths[k];
  if (!(stepLength > 0)) return from;
  const double need = target - lengths[k];
  double s = from + (hi - lo) * std::fmin(1.0, std::fmax(0.0, need / stepLength));
  for (int32_t iteration = 0; iteration < 60; ++iteration) {
    const double f = arcLengthBetween(arc, from, s) - need;
    if (f == 0) return s;
    if (f > 0) hi = s;
    else lo = s;
    const double speed = length(speedVector(arc, s));
    const double newton = speed > 0 ? s - f / speed : lo - 1;
    const double next = newton > lo && newton < hi ? newton : (lo + hi) / 2;
    if (std::fabs(next - s) <= 1e-15) return next;
    s = next;
  }
  return s;
}

}  // namespace

double arcLengthBetween(const ArcSegment& arc, double s0, double s1) {
  const double half = (s1 - s0) / 2, middle = (s0 + s1) / 2;
  double sum = 0;
  for (int32_t k = 0; k < 5; ++k) sum += kWeights[k] * length(speedVector(arc, middle + half * kNodes[k]));
  return half * sum;
}

WarpedTime warpTime(const TimeWarp& warp, double t) {
  const int32_t last = warp.keyCount - 1;
  if (!(t >= warp.start && t <= warp.times[last])) return {t, 0, 0};
  const double u = std::fmin(1.0, (t - warp.start) / warp.span);
  double v = 0, dv = 0, ddv = 0;  // the eased fraction and its derivatives in u
  if (warp.scope == EaseScope::Whole) {
    const EaseValue e = easeAt(warp.ease, u);
    v = e.value, dv = e.first, ddv = e.second;
  } else {
    const int32_t i = breakIndex(warp, std::fmin(u, kBelowOne));
    const double from = warp.breaks[i], width = warp.breaks[i + 1] - from;
    const EaseValue e = easeAt(warp.ease, std::fmin(1.0, (u - from) / width));
    v = from + width * e.value, dv = e.first, ddv = e.second / width;
  }
  const WarpedTime rates{0, dv / warp.span, ddv / (warp.span * warp.span)};
  if (!warp.arcLength) return {warp.start + warp.span * v, rates.rate, rates.rate2};
  if (!(v < 1)) return {warp.times[last], rates.rate, rates.rate2};
  const int32_t j = breakIndex(warp, std::fmax(0.0, v));
  const double s = arcInverse(warp.arcs[j], (v - warp.breaks[j]) * warp.total);
  return {warp.times[j] + s * (warp.times[j + 1] - warp.times[j]), rates.rate, rates.rate2};
}

void warpRates(const TimeWarp& warp, const WarpedTime& warped, Vec3 velocity, Vec3 acceleration, double* first,
               double* second) {
  double g1 = warp.span, g2 = 0;  // dt'/dv, d²t'/dv² with t' = start + span v
  if (warp.arcLength) {
    const double speed = length(velocity);
    if (speed > kTinySpeed * warp.total / warp.span) {
      g1 = warp.total / speed;  // dσ/dv = total, dt'/dσ = 1 / |dp/dt'|
      g2 = -g1 * g1 * dot(velocity, acceleration) / (speed * speed);
    } else {
      g1 = 0;
    }
  }
  *first = g1 * warped.rate;
  *second = g2 * warped.rate * warped.rate + g1 * warped.rate2;
}

}  // namespace kf
