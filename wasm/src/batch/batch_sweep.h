// The batch's hot loops, one template for both lane types: per lane (scalar code, in double) the track's
// time, its record (the bucket's current copy, else the track's next one or a binary search) and local s;
// then the lane kernel on all lanes at once. A tail shorter than a lane group repeats its last track (the
// same slot gets the same matrix twice).
#pragma once
#include <cmath>
#include <cstdint>

#include "batch/batch.h"
#include "batch/lane_kernels.h"
#include "runtime/curve_times.h"
#include "runtime/segment_search.h"
#include "runtime/time_warp.h"

namespace kf {

// Which of the track's records `r` holds t: the cached one, the next (time moved forward), the first segment
// (where a loop wraps to), or found by bisection (reading the record count from the track only then). t is finite.
inline int32_t locateRecord(const PoseRecord* r, const BakedTrack& track, double t, int32_t cursor) {
  if (t >= r[cursor].lower) {
    if (t < r[cursor].upper) return cursor;
    if (t < r[cursor + 1].upper) return cursor + 1;  // r[cursor].upper is finite, so cursor + 1 exists
  } else if (t >= r[1].lower && t < r[1].upper) {  // every track has records 0 and 1
    return 1;
  }
  // r[0].lower is -inf; the end, r[recordCount], stands for +inf.
  return lastAtOrBefore(0, track.recordCount, t, [r](int32_t i) { return r[i].lower; });
}

// t moved by whole track durations into [first key, last key) (up to rounding, which the holds absorb).
inline double wrapTime(const BatchEntry& entry, double t) {
  return t - std::floor((t - entry.startTime) * entry.inverseDuration) * entry.duration;
}

// The record's local s at t and u = 1 - s, both from s in double: each float then carries its own ~2^-24
// relative error, so the Bernstein weights stay accurate at both ends of the segment.
inline void localTimes(const PoseRecord& record, double t, float* s, float* u) {
  const double local = (t - record.origin) * record.inverseDuration;
  *s = float(local);
  *u = float(1 - local);
}

// One group of W lanes: each lane's record, its local s and 1 - s, and where its result goes.
template <int32_t W>
struct LaneGroup {
  const PoseRecord* records[W];
  alignas(16) float s[W], u[W];
  float* out[W];

  void set(int32_t lane, const PoseRecord& record, double t, float* destination) {
    records[lane] = &record;
    localTimes(record, t, s + lane, u + lane);
    out[lane] = destination;
  }
};

// The item lane `lane` of the group starting at `first` takes: a tail shorter than a group repeats its last item.
inline int32_t laneItem(int32_t first, int32_t lane, int32_t count) {
  return first + lane < count ? first + lane : count - 1;
}

// How a sweep gets each slot's time.
struct SweepClock {
  double time;
  const double* offsets;  // per slot, added to time
  bool loop;
};

// Samples one bucket into `matrices`; false if some slot's time was not finite (it gets its first key's pose).
template <class L, Kernel K>
bool sweepBucket(Bucket& bucket, const SweepClock& clock, float* matrices) {
  constexpr int32_t W = L::kWidth;
  const int32_t count = bucket.count;
  bool finite = true;
  for (int32_t i = 0; i < count; i += W) {
    LaneGroup<W> group;
    for (int32_t lane = 0; lane < W; ++lane) {
      const int32_t index = laneItem(i, lane, count);
      BatchEntry& entry = bucket.entries[index];
      PoseRecord& record = bucket.current[index];
      double t = clock.time + clock.offsets[entry.slot];
      if (!(t - t == 0)) {
        finite = false;
        t = entry.startTime;
      }
      if (clock.loop) t = wrapTime(entry, t);
      if (entry.warp != nullptr) t = warpTime(*entry.warp, t).curveTime;
      if (!(t >= record.lower && t < record.upper)) {  // left the current span: fetch the track's record
        entry.cursor = locateRecord(entry.records, *entry.track, t, entry.cursor);
        record = entry.records[entry.cursor];
      }
      group.set(lane, record, t, matrices + 16 * entry.slot);
    }
    typename L::F m[16];
    evaluatePose<L, K>(group.records, L::lanes(group.s), L::lanes(group.u), m);
    L::storePose(m, group.out);
  }
  return finite;
}

// Samples every bucket; kf::Error::NonFiniteSampleTime if any slot's time was not finite.
template <class L>
int32_t sweepBatch(Batch& batch, double time) {
  const SweepClock clock{time, batch.offsets, batch.loop};
  Bucket* b = batch.buckets;
  bool finite = sweepBucket<L, Kernel::Step>(b[int32_t(Kernel::Step)], clock, batch.matrices);
  finite &= sweepBucket<L, Kernel::Euler>(b[int32_t(Kernel::Euler)], clock, batch.matrices);
  finite &= sweepBucket<L, Kernel::Slerp>(b[int32_t(Kernel::Slerp)], clock, batch.matrices);
  finite &= sweepBucket<L, Kernel::Squad>(b[int32_t(Kernel::Squad)], clock, batch.matrices);
  return status(finite ? Error::None : Error::NonFiniteSampleTime);
}

// `count` positions (x, y, z floats) of one track at the times of curveSampleTime (the single track's curve):
// lanes are points, each located from the previous point's record.
template <class L>
void sweepCurve(const BakedTrack& track, double t0, double t1, int32_t count, float* out3) {
  constexpr int32_t W = L::kWidth;
  int32_t cursor = 0;
  for (int32_t i = 0; i < count; i += W) {
    LaneGroup<W> group;
    for (int32_t lane = 0; lane < W; ++lane) {
      const int32_t k = laneItem(i, lane, count);
      const double time = curveSampleTime(t0, t1, k, count);
      const double t = track.warp != nullptr ? warpTime(*track.warp, time).curveTime : time;
      cursor = locateRecord(track.records, track, t, cursor);
      group.set(lane, track.records[cursor], t, out3 + 3 * k);
    }
    const Lane4<typename L::F> p = positionAt<L>(group.records, L::lanes(group.s), L::lanes(group.u));
    L::storePosition(p.x, p.y, p.z, group.out);
  }
}

}  // namespace kf
