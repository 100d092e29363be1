// Many tracks in WASM memory sampled in one call into float 4x4 matrices, for a three.js InstancedMesh.
// See wasm/README.md ("The batch ABI") for the layout underneath.
import { BatchError, BatchErrorCode } from './BatchError';
import { BATCH_LOOP, BATCH_SIMD, type BatchExports } from './batchExports';
import { TrackError, TrackErrorCode } from './TrackError';
import type { Track } from './types';
import { WasmArrayView } from './WasmArrayView';
import { WasmScratch } from './WasmScratch';

/** How a batch samples. */
export interface BatchOptions {
  /** The SIMD path (four tracks per instruction); default: where the loaded core has it. */
  simd?: boolean;
  /** Wrap each track's time into [first key, last key) so it repeats; default false: hold the end poses. */
  loop?: boolean;
  /** Slots to make room for up front, so adding that many never moves the matrices. */
  capacity?: number;
}

/** A call taking a track's wire arguments: keys pointer, key count, position, orientation, tangents, Euler order codes. */
export type WireTrackCall<T> = (
  keys: number, keyCount: number, position: number, orientation: number, tangents: number, eulerOrder: number,
  timing: number, ease: number, easeScope: number,
) => T;

/** How the bridge puts a track into WASM memory for one call, and explains the core's refusal of it. */
export interface TrackWire {
  /** Calls `call` with `track`'s wire arguments while its keys are in WASM memory; returns what it returns. */
  with<T>(track: Track, call: WireTrackCall<T>): T;
  /** The TrackError for the core's refusal `code` of `track` (the key from kf_last_error_key). */
  refusal(code: TrackErrorCode, track: Track): TrackError;
}

const MATRIX_FLOATS = 16;
const BYTES_PER_FLOAT = 4;
/** Statuses from here up are BatchErrorCodes, below TrackErrorCodes. */
const FIRST_BATCH_CODE = 100;

/** Frees the WASM side of batches the app dropped without dispose(). */
const finalizer = new FinalizationRegistry<{ exports: BatchExports; handle: number }>(({ exports, handle }) => exports.kf_batch_destroy(handle));

/** The error for a nonzero status of a batch call (a track refusal only where the call compiled `track`). */
function failure(status: number, wire: TrackWire, track?: Track): Error {
  if (status >= FIRST_BATCH_CODE) return new BatchError(status);
  if (track !== undefined && status !== TrackErrorCode.OutOfMemory) return wire.refusal(status, track);
  return new TrackError(status);
}

/** Throws unless `slot` is a whole number in [0, size). */
function checkSlot(slot: number, size: number): void {
  if (!Number.isInteger(slot) || slot < 0 || slot >= size) throw new BatchError(BatchErrorCode.NoSuchSlot, `${slot} of ${size}`);
}

/**
 * Tracks compiled once into WASM memory (slots 0 .. size-1, dense), sampled all at once: slot i at
 * `time + offsets[i]` into `matrices[16 i .. 16 i + 15]`. Sampling allocates nothing and makes one call.
 */
export class BatchSampler {
  private handle: number;
  private count = 0;
  private matricesPointer = 0;
  private offsetsPointer = 0;
  private flags = 0;
  private readonly matrixView: WasmArrayView<Float32Array>;
  private readonly offsetView: WasmArrayView<Float64Array>;
  private readonly curveView: WasmArrayView<Float32Array>;
  private readonly curve: WasmScratch;

  constructor(private readonly exports: BatchExports, private readonly wire: TrackWire, options: BatchOptions = {}) {
    const handle = exports.kf_batch_create();
    if (handle === 0) throw new TrackError(TrackErrorCode.OutOfMemory);
    this.handle = handle;
    finalizer.register(this, { exports, handle }, this);
    this.matrixView = new WasmArrayView(exports.memory, Float32Array);
    this.offsetView = new WasmArrayView(exports.memory, Float64Array);
    this.curveView = new WasmArrayView(exports.memory, Float32Array);
    this.curve = new WasmScratch(exports, BYTES_PER_FLOAT);
    try {
      this.setOptions({ simd: options.simd ?? exports.kf_simd_available() === 1, loop: options.loop ?? false });
      if (options.capacity !== undefined) this.reserve(options.capacity);
    } catch (error) {
      this.dispose();
      throw error;
    }
  }

  /** Number of slots. */
  get size(): number {
    return this.count;
  }

  /** True on the SIMD path. */
  get simd(): boolean {
    return (this.flags & BATCH_SIMD) !== 0;
  }

  /** True when tracks repeat (see BatchOptions.loop). */
  get loop(): boolean {
    return (this.flags & BATCH_LOOP) !== 0;
  }

  /**
   * Every slot's matrix, 16 floats each, column-major (three.js `Matrix4.elements`): a view of WASM memory,
   * the same object until the memory grows or the batch's size changes; read it again after such a call.
   */
  get matrices(): Float32Array {
    return this.matrixView.at(this.matricesPointer, MATRIX_FLOATS * this.count);
  }

  /** Every slot's time offset (slot i samples at time + offsets[i]): a view of WASM memory to write into. */
  get offsets(): Float64Array {
    return this.offsetView.at(this.offsetsPointer, this.count);
  }

  /** Switches the path or looping; BatchError SimdUnavailable asks SIMD of the scalar build. */
  setOptions(options: Pick<BatchOptions, 'simd' | 'loop'>): void {
    const simd = options.simd ?? this.simd;
    const loop = options.loop ?? this.loop;
    const flags = (simd ? BATCH_SIMD : 0) | (loop ? BATCH_LOOP : 0);
    this.check(this.exports.kf_batch_set_options(this.live(), flags));
    this.flags = flags;
  }

  /** Makes room for `capacity` slots (moves the matrices and offsets once, not while adding). */
  reserve(capacity: number): void {
    if (!Number.isInteger(capacity) || capacity < 0) throw new BatchError(BatchErrorCode.BadCount, `capacity ${capacity}`);
    this.check(this.exports.kf_batch_reserve(this.live(), capacity));
    this.refresh();
  }

  /** Compiles `track` into a new last slot sampling at time + `offset`; returns the slot. Throws TrackError on refusal. */
  add(track: Track, offset = 0): number {
    const handle = this.live();
    const result = this.wire.with(track, (...wire) => this.exports.kf_batch_add(handle, ...wire));
    if (result < 0) throw failure(-result, this.wire, track);
    this.refresh();
    this.offsets[result] = offset;
    return result;
  }

  /** Recompiles slot's track from `track` (an edit); on refusal the old track stays. */
  replace(slot: number, track: Track): void {
    const handle = this.live();
    checkSlot(slot, this.count);
    const status = this.wire.with(track, (...wire) => this.exports.kf_batch_replace(handle, slot, ...wire));
    if (status !== 0) throw failure(status, this.wire, track);
    this.refresh();
  }

  /** Removes slot's track; the last slot moves into `slot` (as a dense InstancedMesh wants). Returns the slot that moved, or -1. */
  remove(slot: number): number {
    checkSlot(slot, this.count);
    this.check(this.exports.kf_batch_remove(this.live(), slot));
    const moved = this.count - 1;
    this.refresh();
    return moved === slot ? -1 : moved;
  }

  /** Samples every slot at `time + offsets[slot]`; returns `matrices`. TrackError if some slot's time is not finite (the rest are written). */
  sample(time: number): Float32Array {
    const status = typeof time === 'number' ? this.exports.kf_batch_sample(this.live(), time) : TrackErrorCode.NonFiniteSampleTime;
    if (status !== 0) this.check(status);
    return this.matrices;
  }

  /** Writes `count` positions (x, y, z) of slot's track at even times over [t0, t1] into `out`, on the batch's path; returns `out`. */
  sampleCurve<T extends Float32Array | Float64Array>(slot: number, t0: number, t1: number, count: number, out: T): T {
    const handle = this.live();
    checkSlot(slot, this.count);
    if (!Number.isInteger(count) || count < 0 || count > this.curve.maxPoints) throw new BatchError(BatchErrorCode.BadCount, `${count} points`);
    if (out.length < 3 * count) throw new RangeError(`sampleCurve: out has room for ${Math.floor(out.length / 3)} of ${count} points`);
    if (typeof t0 !== 'number' || typeof t1 !== 'number') throw new TrackError(TrackErrorCode.NonFiniteSampleTime);
    const pointer = this.curve.ensure(count);
    this.check(this.exports.kf_batch_sample_curve(handle, slot, t0, t1, count, pointer));
    const points = this.curveView.at(pointer, 3 * count);
    if (out instanceof Float32Array) out.set(points);
    else for (let k = 0; k < 3 * count; k++) out[k] = points[k];
    return out;
  }

  /** Time of slot's first key. */
  startTime(slot: number): number {
    checkSlot(slot, this.count);
    return this.exports.kf_batch_start_time(this.live(), slot);
  }

  /** Time of slot's last key. */
  endTime(slot: number): number {
    checkSlot(slot, this.count);
    return this.exports.kf_batch_end_time(this.live(), slot);
  }

  /** Frees the WASM memory of every track; the batch is unusable afterwards. */
  dispose(): void {
    if (this.handle === 0) return;
    finalizer.unregister(this);
    this.exports.kf_batch_destroy(this.handle);
    this.curve.dispose();
    this.handle = 0;
    this.count = 0;
  }

  /** Throws the error of a nonzero status. */
  private check(status: number): void {
    if (status !== 0) throw failure(status, this.wire);
  }

  /** Re-reads size and array pointers after a call that may have moved them. */
  private refresh(): void {
    const { exports, handle } = this;
    this.count = exports.kf_batch_size(handle);
    this.matricesPointer = exports.kf_batch_matrices(handle);
    this.offsetsPointer = exports.kf_batch_offsets(handle);
  }

  /** The handle, or a throw once disposed. */
  private live(): number {
    if (this.handle === 0) throw new BatchError(BatchErrorCode.NoBatch);
    return this.handle;
  }
}
