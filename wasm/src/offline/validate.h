// The compile step's checks: what it refuses, and which key is to blame.
#pragma once
#include <cstdint>

#include "common/error.h"
#include "common/methods.h"
#include "offline/key.h"

namespace kf {

// The method and timing codes as they arrive over the C ABI (unknown names arrive as -1).
struct MethodCodes {
  int32_t position, orientation, tangents, eulerOrder, timing, ease, easeScope;
};

// Checks the codes in that order; on acceptance fills `methods`. Methods are checked before keys.
Refusal decodeMethods(MethodCodes codes, Methods* methods);

// Checks each key in index order: time (finite, within the limit), position (likewise), rotation, then that its time
// exceeds the previous key's by at least the smallest gap (limits.h).
Refusal validateKeys(const RawKey* keys, int32_t keyCount);

}  // namespace kf
