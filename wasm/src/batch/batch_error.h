// Why a batch call refused. Batch calls return an int32 status: 0, a kf::Error code (a refused track,
// a non-finite time, out of memory) or one of these; web/core/BatchError.ts has the same values.
#pragma once
#include <cstdint>

#include "common/error.h"

namespace kf {

enum class BatchError : int32_t {
  NoBatch = 101,          // a null batch pointer
  NoSuchSlot = 102,       // a slot index outside [0, size)
  BadCount = 103,         // a negative count or capacity, one too large to allocate, or a null array for it
  SimdUnavailable = 104,  // the SIMD path asked of a build without it
};

constexpr int32_t status(Error error) { return int32_t(error); }
constexpr int32_t status(BatchError error) { return int32_t(error); }

}  // namespace kf
