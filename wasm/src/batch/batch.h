// A batch: many baked tracks in WASM memory, sampled in one call into one array of float 4x4 matrices
// (one per slot, the instance index of a three.js InstancedMesh). Tracks are bucketed by kernel so a
// group of SIMD lanes never mixes code paths; slots stay dense (remove moves the last slot into the hole).
#pragma once
#include <cstdint>

#include "batch/baked_track.h"
#include "batch/batch_error.h"

namespace kf {

// One track of a bucket: the slot its matrix goes to, which of its records is current, and copies of the
// header fields a frame needs (so fetching a new record is one scattered read, not two in a row).
struct BatchEntry {
  BakedTrack* track;
  const PoseRecord* records;  // track->records
  int32_t slot;
  int32_t cursor;
  double startTime, duration, inverseDuration;  // as BakedTrack
  const TimeWarp* warp;                         // as BakedTrack
};
static_assert(sizeof(BatchEntry) == 48, "no padding to stream");

// The tracks of one kernel, densely, each with a copy of its current record. The sweep reads both arrays in
// order and goes to a track's own records only when its time leaves the current span (about once per key
// interval), so a frame's memory traffic is sequential however the tracks are scattered (ozz's sampling cache).
struct Bucket {
  BatchEntry* entries;
  PoseRecord* current;
  int32_t count, capacity;
};

// Where a slot's track is: its bucket (= kernel) and index there.
struct SlotRef {
  int32_t bucket, index;
};

struct Batch {
  Bucket buckets[kKernelCount];
  SlotRef* slots;
  float* matrices;  // 16 per slot, column-major (three.js Matrix4.elements order)
  double* offsets;  // per slot: it samples at the call's time + its offset
  int32_t size, capacity;
  bool simd;  // the SIMD path (only where KF_SIMD built it)
  bool loop;  // wrap each track's time into [first key, last key)
};

// An empty batch; nullptr when out of memory.
Batch* createBatch();
void destroyBatch(Batch* batch);

// Room for `capacity` slots without reallocating (the matrices and offsets arrays move when it grows).
int32_t reserveSlots(Batch& batch, int32_t capacity);

// Appends a track (ownership passes to the batch) as slot `size`, with offset 0.
int32_t addTrack(Batch& batch, BakedTrack* track, int32_t* slot);

// Puts `track` in place of slot's track, which is freed; the slot keeps its offset.
int32_t replaceTrack(Batch& batch, int32_t slot, BakedTrack* track);

// Frees slot's track; the last slot (its track, offset and matrix) moves into `slot`.
int32_t removeTrack(Batch& batch, int32_t slot);

}  // namespace kf
