// The compile step: authored keys (offline/key.h) validated and precomputed into one runtime Track.
#pragma once
#include <cstdint>

#include "common/error.h"
#include "offline/key.h"
#include "offline/validate.h"
#include "runtime/track.h"

namespace kf {
// Validates and compiles authored keys. On refusal returns nullptr; `why` says why (kAccepted otherwise).
Track* compileTrack(const RawKey* keys, int32_t keyCount, MethodCodes codes, Refusal* why);

void destroyTrack(Track* track);

}  // namespace kf
