// The range of keys every method samples to finite poses (and derivatives), in double and in the batch's float
// records; web/core/trackLimits.ts has the same values. Why these numbers: wasm/README.md, "Limits".
#pragma once

namespace kf {

// Neighbouring keys at least this far apart in time (seconds): 1/16,667 of a frame at 60 Hz.
constexpr double kSmallestKeyGap = 1e-6;
// What t_i - t_{i-1} is compared with: the gap less the worst rounding of two decimal times within
// ±kLargestKeyTime (2^-34 each, as 1e6 < 2^20), so keys written 1e-6 s apart (1 and 1.000001) pass.
constexpr double kSmallestStoredGap = kSmallestKeyGap - 0x1p-33;
// |time| of any key at most this (seconds, ~11.6 days).
constexpr double kLargestKeyTime = 1e6;
// |coordinate| of any key position at most this.
constexpr double kLargestCoordinate = 1e6;

}  // namespace kf
