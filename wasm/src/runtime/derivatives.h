// Analytic time derivatives of a compiled track's motion (for the motion plots): the velocity and acceleration
// of each segment's position cubic, and the angular velocity of its orientation method.
#pragma once
#include <cstdint>

#include "common/error.h"
#include "runtime/track.h"

namespace kf {

// At a key's own time, which segment a derivative is taken on: the one after the key, or the one before.
// The values are the wire codes of kf_track_sample_motion (web/core/motionExports.ts: MOTION_SIDES).
enum class Side : int32_t { Right = 0, Left = 1, Count };

// Why a motion query was refused beyond a kf::Error (the batch's own codes start at 101).
enum class MotionError : int32_t {
  UnknownSide = 201,  // a side code other than 0 (right) or 1 (left)
};

// Doubles kf_track_sample_motion writes: velocity, acceleration, angular velocity.
constexpr int32_t kMotionDoubles = 9;

// The motion at time t into out[0..8]: velocity (out[0..2], per unit time), acceleration (out[3..5], per unit
// time squared), world-frame angular velocity (out[6..8], radians per unit time). Where the pose is held
// (before the first key, after the last, with one key, or orientation 'none') the derivative is 0, as in the
// TS reference. Refuses a non-finite t.
Error sampleMotion(const Track& track, double t, Side side, double* out);

}  // namespace kf
