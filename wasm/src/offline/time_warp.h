// The compile step's time warp (runtime/time_warp.h): the key breakpoints and, for constant speed, each segment's
// speed polynomial and arc-length table.
#pragma once

#include "runtime/time_warp.h"
#include "runtime/track.h"

namespace kf {

// The warp of a compiled track (its segments' cubics and its timing), or nullptr when the timing is the keys' own
// (then *outOfMemory stays false) or memory ran out (*outOfMemory = true).
TimeWarp* buildTimeWarp(const Track& track, bool* outOfMemory);

void destroyTimeWarp(const TimeWarp* warp);

}  // namespace kf
