// Why a track or a query was refused. The values are the wire codes of web/core/TrackError.ts.
#pragma once
#include <cstdint>

namespace kf {

enum class Error : int32_t {
  None = 0,
  NoKeys = 1,
  NonFiniteTime = 2,
  NonFinitePosition = 3,
  NonFiniteRotation = 4,
  ZeroRotation = 5,
  TimesNotIncreasing = 6,
  UnknownPositionMethod = 7,
  UnknownOrientationMethod = 8,
  UnknownTangentMode = 9,
  UnknownEulerOrder = 10,
  NonFiniteSampleTime = 11,
  OutOfMemory = 12,
  KeysTooClose = 13,        // a key closer to the previous one than the smallest gap (limits.h)
  TimeOutOfRange = 14,      // |time| above kLargestKeyTime
  PositionOutOfRange = 15,  // a |coordinate| above kLargestCoordinate
  NonFiniteTcb = 16,        // a tension, continuity or bias that is not a finite number
  TcbOutOfRange = 17,       // a tension, continuity or bias outside [-1, 1]
  UnknownTiming = 18,
  UnknownEase = 19,
  UnknownEaseScope = 20,
};

// A refusal says what is wrong and with which key (-1 when no key is to blame).
struct Refusal {
  Error error;
  int32_t key;
};

constexpr Refusal kAccepted{Error::None, -1};

}  // namespace kf
