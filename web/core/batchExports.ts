// The batch part of the C ABI (wasm/README.md, "The batch ABI"), typed and checked apart from the loader's
// list, so a .wasm without it still loads for single tracks.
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
  kf_batch_add(batch: number, keys: number, keyCount: number, position: number, orientation: number, tangents: number, eulerOrder: number): number;
  kf_batch_replace(batch: number, slot: number, keys: number, keyCount: number, position: number, orientation: number, tangents: number, eulerOrder: number): number;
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

const BATCH_FUNCTIONS: readonly (keyof BatchExports)[] = [
  'kf_simd_available', 'kf_batch_create', 'kf_batch_destroy', 'kf_batch_set_options', 'kf_batch_reserve', 'kf_batch_add',
  'kf_batch_replace', 'kf_batch_remove', 'kf_batch_size', 'kf_batch_matrices', 'kf_batch_offsets', 'kf_batch_sample',
  'kf_batch_sample_curve', 'kf_batch_start_time', 'kf_batch_end_time', 'kf_sincos',
];

/** The core's exports as BatchExports; throws if the .wasm predates the batch. */
export function batchExports(exports: CoreExports): BatchExports {
  const all = exports as unknown as Record<string, unknown>;
  const missing = BATCH_FUNCTIONS.filter((name) => typeof all[name] !== 'function');
  if (missing.length > 0) throw new Error(`keyframe-core: the .wasm lacks ${missing.join(', ')}; rebuild it`);
  return exports as unknown as BatchExports;
}
