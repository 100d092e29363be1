// The batch part of the C ABI (wasm/README.md, "The batch ABI"), typed apart from the loader's CoreExports.
import type { CoreExports } from './wasmLoader';

/** The batch exports of keyframe-core.wasm; int32 statuses are 0, a TrackErrorCode or a BatchErrorCode. */
export interface BatchExports {
  readonly memory: WebAssembly.Memory;
  kf_alloc(bytes: number): number;
  kf_free(pointer: number): void;
  kf_simd_available(): number;
  kf_batch_create(): number;
  kf_batch_destroy(batch: number): void;
  kf_batch_set_options(batch: number, flags: number): number;
  kf_batch_reserve(batch: number, capacity: number): number;
  /** The new slot, or minus the status. */
  kf_batch_add(batch: number, keys: number, keyCount: number, position: number, orientation: number, tangents: number, eulerOrder: number, timing: number, ease: number, easeScope: number): number;
  kf_batch_replace(batch: number, slot: number, keys: number, keyCount: number, position: number, orientation: number, tangents: number, eulerOrder: number, timing: number, ease: number, easeScope: number): number;
  kf_batch_remove(batch: number, slot: number): number;
  kf_batch_size(batch: number): number;
  kf_batch_matrices(batch: number): number;
  kf_batch_offsets(batch: number): number;
  kf_batch_sample(batch: number, time: number): number;
  kf_batch_sample_curve(batch: number, slot: number, t0: number, t1: number, count: number, out3: number): number;
  kf_batch_start_time(batch: number, slot: number): number;
  kf_batch_end_time(batch: number, slot: number): number;
  kf_sincos(x: number, count: number, sine: number, cosine: number, simd: number): number;
}

/** kf_batch_set_options flags. */
export const BATCH_SIMD = 1;
export const BATCH_LOOP = 2;

/** The core's exports as BatchExports (both .wasm builds have them; the loader checked the ABI version). */
export function batchExports(exports: CoreExports): BatchExports {
  return exports as unknown as BatchExports;
}
