// The batch's bookkeeping: slots, buckets, growth. No sampling here (batch_sweep.h).
#include "batch/batch.h"

#include <cstdlib>
#include <cstring>

namespace kf {
namespace {

constexpr int32_t kMaxSlots = 1 << 24;  // 16 floats a slot: the matrices stay far below 4 GB

constexpr size_t kArrayAlignment = alignof(PoseRecord);  // 32: every record's rows stay 16-byte aligned for SIMD loads

// An aligned array of `count` Ts holding the first `keep` of `old` (which is freed); nullptr if out of memory.
template <class T>
T* regrow(T* old, int32_t keep, int32_t count) {
  const size_t bytes = (sizeof(T) * size_t(count) + kArrayAlignment - 1) & ~(kArrayAlignment - 1);
  T* fresh = static_cast<T*>(std::aligned_alloc(kArrayAlignment, bytes));
  if (fresh == nullptr) return nullptr;
  if (keep > 0) std::memcpy(static_cast<void*>(fresh), old, sizeof(T) * size_t(keep));
  std::free(old);
  return fresh;
}

int32_t grownCapacity(int32_t capacity, int32_t needed) {
  const int32_t doubled = capacity < kMaxSlots / 2 ? 2 * capacity : kMaxSlots;
  return needed > doubled ? needed : (doubled > 16 ? doubled : 16);
}

bool reserveEntries(Bucket& bucket, int32_t needed) {
  if (needed <= bucket.capacity) return true;
  const int32_t capacity = grownCapacity(bucket.capacity, needed);
  BatchEntry* entries = regrow(bucket.entries, bucket.count, capacity);
  if (entries == nullptr) return false;
  bucket.entries = entries;
  PoseRecord* current = regrow(bucket.current, bucket.count, capacity);
  if (current == nullptr) return false;  // the entries just have spare room
  bucket.current = current;
  bucket.capacity = capacity;
  return true;
}

// Appends slot's track to its kernel's bucket (current record: the first); the caller made room.
void insertEntry(Batch& batch, int32_t slot, BakedTrack* track) {
  Bucket& bucket = batch.buckets[int32_t(track->kernel)];
  bucket.entries[bucket.count] = {track,           track->records,  slot,       0, track->startTime,
                                  track->duration, track->inverseDuration, track->warp};
  bucket.current[bucket.count] = track->records[0];
  batch.slots[slot] = {int32_t(track->kernel), bucket.count};
  ++bucket.count;
}

// Takes slot's entry out of its bucket (the bucket's last entry fills the hole); returns its track.
BakedTrack* extractEntry(Batch& batch, int32_t slot) {
  const SlotRef ref = batch.slots[slot];
  Bucket& bucket = batch.buckets[ref.bucket];
  BakedTrack* track = bucket.entries[ref.index].track;
  const int32_t last = --bucket.count;
  if (ref.index != last) {
    bucket.entries[ref.index] = bucket.entries[last];
    bucket.current[ref.index] = bucket.current[last];
    batch.slots[bucket.entries[last].slot].index = ref.index;
  }
  return track;
}

}  // namespace

Batch* createBatch() {
  auto* batch = static_cast<Batch*>(std::calloc(1, sizeof(Batch)));
  return batch;
}

void destroyBatch(Batch* batch) {
  if (batch == nullptr) return;
  for (Bucket& bucket : batch->buckets) {
    for (int32_t i = 0; i < bucket.count; ++i) destroyBakedTrack(bucket.entries[i].track);
    std::free(bucket.entries);
    std::free(bucket.current);
  }
  std::free(batch->slots);
  std::free(batch->matrices);
  std::free(batch->offsets);
  std::free(batch);
}

int32_t reserveSlots(Batch& batch, int32_t capacity) {
  if (capacity < 0 || capacity > kMaxSlots) return status(BatchError::BadCount);
  if (capacity <= batch.capacity) return status(Error::None);
  // On failure the capacity stays: arrays already regrown just have spare room (regrow keeps the old on failure).
  SlotRef* slots = regrow(batch.slots, batch.size, capacity);
  if (slots == nullptr) return status(Error::OutOfMemory);
  batch.slots = slots;
  float* matrices = regrow(batch.matrices, 16 * batch.size, 16 * capacity);
  if (matrices == nullptr) return status(Error::OutOfMemory);
  batch.matrices = matrices;
  double* offsets = regrow(batch.offsets, batch.size, capacity);
  if (offsets == nullptr) return status(Error::OutOfMemory);
  batch.offsets = offsets;
  batch.capacity = capacity;
  return status(Error::None);
}

int32_t addTrack(Batch& batch, BakedTrack* track, int32_t* slot) {
  if (batch.size == kMaxSlots) return status(BatchError::BadCount);
  int32_t result = status(Error::None);
  if (batch.size == batch.capacity) result = reserveSlots(batch, grownCapacity(batch.capacity, batch.size + 1));
  Bucket& bucket = batch.buckets[int32_t(track->kernel)];
  if (result == 0 && !reserveEntries(bucket, bucket.count + 1)) result = status(Error::OutOfMemory);
  if (result != 0) {
    destroyBakedTrack(track);
    return result;
  }
  *slot = batch.size++;
  batch.offsets[*slot] = 0;
  std::memset(batch.matrices + 16 * *slot, 0, 16 * sizeof(float));
  insertEntry(batch, *slot, track);
  return status(Error::None);
}

int32_t replaceTrack(Batch& batch, int32_t slot, BakedTrack* track) {
  if (slot < 0 || slot >= batch.size) {
    destroyBakedTrack(track);
    return status(BatchError::NoSuchSlot);
  }
  Bucket& bucket = batch.buckets[int32_t(track->kernel)];
  if (!reserveEntries(bucket, bucket.count + 1)) {
    destroyBakedTrack(track);
    return status(Error::OutOfMemory);
  }
  destroyBakedTrack(extractEntry(batch, slot));
  insertEntry(batch, slot, track);
  return status(Error::None);
}

int32_t removeTrack(Batch& batch, int32_t slot) {
  if (slot < 0 || slot >= batch.size) return status(BatchError::NoSuchSlot);
  destroyBakedTrack(extractEntry(batch, slot));
  const int32_t last = --batch.size;
  if (slot != last) {
    const SlotRef ref = batch.slots[last];
    batch.slots[slot] = ref;
    batch.buckets[ref.bucket].entries[ref.index].slot = slot;
    batch.offsets[slot] = batch.offsets[last];
    std::memcpy(batch.matrices + 16 * slot, batch.matrices + 16 * last, 16 * sizeof(float));
  }
  return status(Error::None);
}

}  // namespace kf
