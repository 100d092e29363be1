// Squad's per-segment data: the keys put in one hemisphere chain, each key's inner quadrangle point, and for
// each segment its two arcs, so sampling only evaluates three slerps.
#include "offline/compile_steps.h"

#include "common/squad.h"

namespace kf {
namespace {

// q or -q, whichever is on `reference`'s hemisphere (as slerp's shorter arc).
Quat onHemisphereOf(Quat reference, Quat q) { return dot(reference, q) < 0 ? -1.0 * q : q; }

}  // namespace

// Walks the keys once, chaining each onto the previous one's hemisphere and finding the inner point of the
// segment's end key from its two neighbours. The end keys' inner points are the keys themselves.
void buildSquadSpans(const Quat* rotations, int32_t n, Segment* segments) {
  Quat current = rotations[0], innerCurrent = rotations[0];
  for (int32_t i = 0; i < n - 1; ++i) {
    const Quat next = onHemisphereOf(current, rotations[i + 1]);
    Quat innerNext = next;
    if (i + 2 < n) {
      const Quat afterNext = onHemisphereOf(next, rotations[i + 2]);
      innerNext = squadInnerPoint(current, next, afterNext, segments[i].duration, segments[i + 1].duration);
    }
    segments[i].rotation.squad = makeSquadSpan(current, next, innerCurrent, innerNext);
    current = next;
    innerCurrent = innerNext;
  }
}

}  // namespace kf
