// The time warp of a track whose timing is not the keys' own (README, "Timing"): the sample time t goes through the
// ease, then (constant speed) the inverse of the path's arc length, to the curve time the segment search reads.
// Built by offline/time_warp.cpp; read by sampling, the derivatives and the batch. Never allocates.
#pragma once
#include <cstdint>

#include "common/methods.h"
#include "common/vec3.h"

namespace kf {

// Each segment's arc-length table has this many equal steps in s, each integrated by 5-point Gauss–Legendre.
constexpr int32_t kArcSteps = 8;

// One segment of the path for the arc-length inverse: its speed polynomial and cumulative lengths.
struct ArcSegment {
  Vec3 speed[3];                  // dp/ds = speed[0] + s (speed[1] + s speed[2]), s the segment's local time
  double lengths[kArcSteps + 1];  // arc length from the segment's start to s = k / kArcSteps
};

// One allocation: this header, then keyCount times, keyCount breaks and (arcLength) keyCount - 1 arc segments.
struct TimeWarp {
  Ease ease;
  EaseScope scope;
  bool arcLength;               // constant speed over a path of nonzero length
  int32_t keyCount;             // >= 2
  double start, span;           // the first key's time and the last's minus it (> 0)
  double total;                 // the path's arc length (arcLength only)
  const double* times;          // the key times, so the batch needs no Track
  const double* breaks;         // where the motion passes key i, as a fraction of the span: 0 .. 1
  const ArcSegment* arcs;
};

// Where a sample time goes: the curve time, and the eased fraction's first two derivatives in t (chain rule).
struct WarpedTime {
  double curveTime;
  double rate, rate2;  // dv/dt, d²v/dt² of the eased fraction v (0 outside the keys)
};

WarpedTime warpTime(const TimeWarp& warp, double t);

// The warp's dt'/dt and d²t'/dt² at `warped`, given the curve's velocity and acceleration there (per curve time).
void warpRates(const TimeWarp& warp, const WarpedTime& warped, Vec3 velocity, Vec3 acceleration, double* first,
               double* second);

// Arc length of segment `arc` from s0 to s1 (5-point Gauss–Legendre over [s0, s1]).
double arcLengthBetween(const ArcSegment& arc, double s0, double s1);

}  // namespace kf
