import { TrackError, TrackErrorCode } from './TrackError';

/** The allocator of keyframe-core.wasm (kf_alloc / kf_free), byte pointers. */
export interface WasmAllocator {
  kf_alloc(bytes: number): number;
  kf_free(pointer: number): void;
}

/** Three numbers a point (x, y, z). */
const VALUES_PER_POINT = 3;
/** Points allocated at least, so short curves do not reallocate as they grow. */
const MIN_POINTS = 256;

/**
 * A region of WASM memory for `count` points of `bytesPerValue`-byte numbers, grown by doubling and kept
 * between calls, so sampling a curve allocates only when it is longer than every curve before it.
 */
export class WasmScratch {
  /** The most points whose byte count fits kf_alloc's int32. */
  readonly maxPoints: number;
  private pointer = 0;
  private capacity = 0;

  constructor(private readonly exports: WasmAllocator, private readonly bytesPerValue: number) {
    this.maxPoints = Math.floor(0x7fffffff / (VALUES_PER_POINT * bytesPerValue));
  }

  /** A byte pointer to room for `count` points (count ≤ maxPoints); TrackError when the core is out of memory. */
  ensure(count: number): number {
    if (count <= this.capacity) return this.pointer;
    const capacity = Math.min(this.maxPoints, Math.max(count, 2 * this.capacity, MIN_POINTS));
    const pointer = this.exports.kf_alloc(VALUES_PER_POINT * this.bytesPerValue * capacity);
    if (pointer === 0) throw new TrackError(TrackErrorCode.OutOfMemory);
    // A misaligned pointer would make every typed-array index fractional: silently lost writes.
    if (pointer % this.bytesPerValue !== 0) throw new Error(`keyframe-core: kf_alloc returned a misaligned ${pointer}`);
    this.exports.kf_free(this.pointer);
    this.pointer = pointer;
    this.capacity = capacity;
    return pointer;
  }

  /** Frees the region; a later ensure allocates again. */
  dispose(): void {
    this.exports.kf_free(this.pointer);
    this.pointer = 0;
    this.capacity = 0;
  }
}
