// The compile step's stages after validation, one file each. All take validated keys (keyCount >= 2
// where segments are built) and the keys' normalized rotations, and write into caller-owned arrays.
#pragma once
#include <cstdint>

#include "common/methods.h"
#include "common/quat.h"
#include "common/vec3.h"
#include "offline/key.h"
#include "runtime/track.h"

namespace kf {

// Hermite tangents of every key, by the tangent mode: leaving the key (`outgoing`) and arriving at it (`incoming`,
// the same except with 'tcb'); per unit time, or per unit s where tangentsPerSegmentParameter(mode) (the lecture's
// sample code: no duration factor). Each: keyCount entries.
inline bool tangentsPerSegmentParameter(TangentMode mode) { return mode == TangentMode::SampleCodeAxis; }
void hermiteTangents(const RawKey* keys, const Quat* rotations, int32_t keyCount, TangentMode mode, Vec3* outgoing,
                     Vec3* incoming);

// B-spline control points with the phantom ends: out[0] = P_{-1}, out[1 + i] = P_i, out[keyCount + 1] = P_n.
// With `interpolating`, P_i are solved so the curve passes through the keys. out: keyCount + 2 entries,
// scratch: keyCount entries.
void bsplineControlPoints(const RawKey* keys, int32_t keyCount, bool interpolating, Vec3* out, double* scratch);

// Scratch the position stage needs: one Vec3 per key plus two, one more Vec3 and one double per key.
struct PositionScratch {
  Vec3* points;
  Vec3* incoming;
  double* values;
};

// Every segment's position cubic in its local s.
void buildPositionCubics(const RawKey* keys, const Quat* rotations, int32_t keyCount, Methods methods,
                         PositionScratch scratch, Segment* segments);

// Every segment's orientation data (step rotation, Euler angles, hemisphere-fixed slerp ends or squad's arcs).
// Reads the segments' durations.
void buildRotationSpans(const Quat* rotations, int32_t keyCount, Methods methods, Segment* segments);

// Squad's arcs of every segment (offline/squad_points.cpp), from the keys' rotations and the segments' durations.
void buildSquadSpans(const Quat* rotations, int32_t keyCount, Segment* segments);

}  // namespace kf
