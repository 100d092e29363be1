// A compiled kf::Track baked for the batch sampler: one 160-byte record per time span, in float except the
// times. The math stays in the compile step (offline/track_builder.cpp); baking only re-expresses each segment's data in the
// form the lane kernels read, so every lane of a kernel runs the same instructions.
#pragma once
#include <cstdint>

#include "offline/key.h"
#include "offline/track_builder.h"
#include "runtime/track.h"

namespace kf {

// Which lane kernel turns a record's rotation rows into a quaternion. A one-key track is a still pose: Step.
enum class Kernel : int32_t { Step, Euler, Slerp, Squad, Count };
constexpr int32_t kKernelCount = int32_t(Kernel::Count);

// Rows of PoseRecord::rows.
enum Row : int32_t {
  kPositionX, kPositionY, kPositionZ, kRotation0, kRotation1, kRotation2, kRotation3, kRotation4, kRowCount
};

// One span [lower, upper) of a track's time line: record 0 is before the first key, record k (1 <= k < n)
// segment k-1, record n at and after the last key. The two holds have s = 0 and constant data, so sampling
// outside the keys runs the same code as inside.
struct alignas(32) PoseRecord {
  double lower, upper;              // -inf / +inf at the ends
  double origin, inverseDuration;   // s = (t - origin) * inverseDuration: 0 for the holds, whose (0, 0) keep it finite
  // Position rows (x, y, z): the segment's cubic in s as Bezier control points b0..b3 (see setPosition).
  // Rotation rows by kernel:
  //   Step   q.xyzw | unused | unused
  //   Euler  e0.xyz 0 | (e1 - e0).xyz 0 | the order's kEulerSigns sx sy sz sw (see eulerQuat in lane_kernels.h)
  //   Slerp  a.xyzw | c.xyzw | theta 0 0 0     q(s) = cos(s theta) a + sin(s theta) c, c the unit of b - (a.b) a
  //   Squad  q0 | c | theta theta' 0 0 | s0 | c'    the keys' arc q0 -> q1 and the inner points' arc s0 -> s1 in
  //          slerp's form (unused rows of the other kernels are 0); see squadQuat in lane_kernels.h
  float rows[kRowCount][4];
};
static_assert(sizeof(PoseRecord) == 160, "squad's two arcs: 32 bytes of times and 8 rows of 4 floats");

// One allocation: this header, then the records (32-byte aligned); the time warp (owned) is a block of its own.
struct BakedTrack {
  int32_t recordCount;  // keyCount + 1
  Kernel kernel;
  double startTime, duration, inverseDuration;  // for looping; duration 0 (one key) never wraps
  const PoseRecord* records;
  const TimeWarp* warp;  // the compiled track's, nullptr when the timing is the keys' own
};

// Bakes a compiled track; `keys` are the keys it was compiled from (for the Step hold after the last key,
// whose rotation no segment carries). nullptr when out of memory.
BakedTrack* bakeTrack(const Track& track, const RawKey* keys);

void destroyBakedTrack(BakedTrack* baked);

// Compiles (validating: `why` says why it refused) and bakes keys; nullptr on refusal or out of memory.
BakedTrack* compileBakedTrack(const RawKey* keys, int32_t keyCount, MethodCodes codes, Refusal* why);

}  // namespace kf
